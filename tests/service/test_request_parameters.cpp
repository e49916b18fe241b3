// A mission names the values of the problem's declared parameters
// ({"patient": "ana", "hall": "hall_tv"}): the request is read from JSON,
// checked against the use case, run for that patient in that hall, and kept
// in the store; a wrong type or an unknown parameter is refused at
// $.parameters.<name>, and the service goes on.
#include <algorithm>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "one_robot.h"

namespace optio::service::testing {
namespace {

class RequestParameters : public OneRobotService {
protected:
    RequestParameters() : OneRobotService("parameters", "usecases:\n  videocall: {estimate: 20m}\n") {}
    static MissionRequest call(std::map<std::string, std::string> parameters) {
        MissionRequest request;
        request.use_case = "videocall";
        request.parameters = std::move(parameters);
        request.earliest_start = at(16, 0);
        return request;
    }
    std::vector<std::string> commands() const {
        std::vector<std::string> out;
        for (const auto& executed : robot_->sim->history()) {
            std::string text = executed.command.name;
            for (const auto& arg : executed.command.args) text += " " + arg;
            out.push_back(text);
        }
        return out;
    }
};

TEST_F(RequestParameters, ReadFromJsonAndWrittenBack) {
    const auto request = request_from_json(nlohmann::json::parse(
        R"({"usecase": "videocall", "parameters": {"patient": "ana", "hall": "hall_tv"}})"));
    ASSERT_TRUE(request.ok()) << format_diagnostics(request.diagnostics());
    EXPECT_EQ(request->parameters.at("patient"), "ana");
    EXPECT_EQ(request->parameters.at("hall"), "hall_tv");
    EXPECT_EQ(to_json(*request)["parameters"], nlohmann::json({{"patient", "ana"}, {"hall", "hall_tv"}}));
    const auto list =
        request_from_json(nlohmann::json::parse(R"({"usecase": "videocall", "parameters": ["ana"]})"));
    ASSERT_FALSE(list.ok());
    EXPECT_EQ(list.diagnostics().items().front().span.file, "$.parameters");
    const auto number =
        request_from_json(nlohmann::json::parse(R"({"usecase": "videocall", "parameters": {"patient": 3}})"));
    ASSERT_FALSE(number.ok());
    EXPECT_EQ(number.diagnostics().items().front().span.file, "$.parameters.patient");
}

TEST_F(RequestParameters, ACallForAnaRunsForAnaInTheGivenHall) {
    auto accepted = service_->request(call({{"patient", "ana"}, {"hall", "hall_tv"}}));
    ASSERT_TRUE(accepted.ok()) << format_diagnostics(accepted.diagnostics());
    service_->run_until(at(17, 0));
    const auto mission = service_->mission(accepted->id);
    ASSERT_TRUE(mission);
    EXPECT_EQ(mission->state, MissionState::done) << mission->outcome;
    EXPECT_EQ(mission->request.parameters.at("patient"), "ana") << "kept with the mission";
    const auto sent = commands();
    EXPECT_NE(std::find(sent.begin(), sent.end(), "move hall_tv"), sent.end());
    EXPECT_NE(std::find(sent.begin(), sent.end(), "start_videocall ana"), sent.end());
    EXPECT_EQ(std::find(sent.begin(), sent.end(), "start_videocall patient01"), sent.end());
}

TEST_F(RequestParameters, AWrongTypeIsRefusedAtTheParameter) {
    const auto error = refused(call({{"patient", "hall_call"}}));
    EXPECT_EQ(error.code, "usecase.wrong-parameter-type") << error.message;
    EXPECT_EQ(error.span.file, "$.parameters.patient");
}

TEST_F(RequestParameters, AnUnknownParameterIsRefusedAndTheServiceGoesOn) {
    const auto error = refused(call({{"room", "hall_tv"}}));
    EXPECT_EQ(error.code, "usecase.unknown-parameter") << error.message;
    EXPECT_EQ(error.span.file, "$.parameters.room");
    auto accepted = service_->request(call({{"patient", "bob"}}));
    ASSERT_TRUE(accepted.ok()) << format_diagnostics(accepted.diagnostics());
    service_->run_until(at(17, 0));
    EXPECT_EQ(service_->mission(accepted->id)->state, MissionState::done);
}

TEST_F(RequestParameters, APatientWithoutDefaultMustBeGiven) {
    // The project's videocall, edited as a user would: the patient has no default.
    const auto file = home_ / "usecases" / "videocall.yaml";
    std::string text;
    {
        std::ifstream in(file);
        text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    const std::string line = "        default: patient01\n";
    const auto where = text.find(line);
    ASSERT_NE(where, std::string::npos);
    text.erase(where, line.size());
    std::ofstream(file) << text;
    const auto error = refused(call({{"hall", "hall_tv"}}));
    EXPECT_EQ(error.code, "usecase.missing-parameter") << error.message;
    EXPECT_EQ(error.span.file, "$.parameters.patient");
    EXPECT_TRUE(service_->request(call({{"patient", "ana"}})).ok());
}

}  // namespace
}  // namespace optio::service::testing
