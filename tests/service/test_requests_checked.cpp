// A request is checked against the use case before it is accepted, and each
// refusal names what is wrong and where; the service goes on serving.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "one_robot.h"

namespace optio::service::testing {
namespace {

class RequestsChecked : public OneRobotService {
protected:
    RequestsChecked() : OneRobotService("requests", "usecases:\n  announcer: {estimate: 10m}\n") {}
    static MissionRequest videocall() {
        MissionRequest request;
        request.use_case = "videocall";
        return request;
    }
};

TEST_F(RequestsChecked, UnknownUseCaseSuggestsTheClosest) {
    MissionRequest request;
    request.use_case = "anouncer";
    const auto error = refused(request);
    EXPECT_EQ(error.code, "service.unknown-use-case");
    EXPECT_EQ(error.span.file, "$.usecase");
    ASSERT_FALSE(error.notes.empty());
    EXPECT_EQ(error.notes.front(), "did you mean 'announcer'?");
}

TEST_F(RequestsChecked, UseCaseIdThatIsNoNameIsRefused) {
    MissionRequest request;
    request.use_case = "../robots/clarc/robot";
    EXPECT_EQ(refused(request).code, "service.unknown-use-case");
}

TEST_F(RequestsChecked, WrongParameterTypeIsLocatedInTheRequest) {
    auto request = videocall();
    request.objects = {"ana:patiant"};
    const auto error = refused(request);
    EXPECT_EQ(error.code, "usecase.unknown-type") << error.message;
    EXPECT_EQ(error.span.file, "$.objects[0]");
    EXPECT_EQ(error.span.column, 5U);
}

TEST_F(RequestsChecked, UnknownObjectInAFactIsLocated) {
    auto request = videocall();
    request.init = {"(current_patient patient01)", "(in_hall bob hall_tv)"};
    const auto error = refused(request);
    EXPECT_EQ(error.span.file, "$.init[1]") << error.code << ": " << error.message;
    EXPECT_NE(error.message.find("bob"), std::string::npos) << error.message;
}

TEST_F(RequestsChecked, UnreachableGoalIsRefused) {
    auto request = videocall();
    request.objects = {"ana:patient"};
    request.goals = {"(attended ana)"};  // nobody says where ana is, or that her call is booked
    const auto error = refused(request);
    EXPECT_EQ(error.span.file, "$.goals[0]") << error.code << ": " << error.message;
}

TEST_F(RequestsChecked, DeadlineBeforeTheMissionCanEndIsRefused) {
    MissionRequest request;
    request.use_case = "announcer";
    request.earliest_start = at(12, 45);
    request.deadline = at(12, 50);  // the announcer takes about 10 min
    const auto error = refused(request);
    EXPECT_EQ(error.code, "service.impossible-deadline");
    EXPECT_EQ(error.span.file, "$.deadline");
    EXPECT_NE(error.message.find("takes about 10 min"), std::string::npos) << error.message;
}

TEST_F(RequestsChecked, UnknownRobotIsRefused) {
    MissionRequest request;
    request.use_case = "announcer";
    request.robot = "clarc2";
    const auto error = refused(request);
    EXPECT_EQ(error.code, "service.unknown-robot");
    ASSERT_FALSE(error.notes.empty());
    EXPECT_EQ(error.notes.front(), "did you mean 'clarc1'?");
}

TEST_F(RequestsChecked, MalformedJsonFieldsAreNamed) {
    const auto priority =
        request_from_json(nlohmann::json::parse(R"({"usecase": "announcer", "priority": "high"})"));
    ASSERT_FALSE(priority.ok());
    EXPECT_EQ(priority.diagnostics().items().front().message, "$.priority: expected an integer");
    const auto time =
        request_from_json(nlohmann::json::parse(R"({"usecase": "announcer", "deadline": "noon"})"));
    ASSERT_FALSE(time.ok());
    EXPECT_EQ(time.diagnostics().items().front().span.file, "$.deadline");
    const auto key = request_from_json(nlohmann::json::parse(R"({"usecase": "announcer", "when": 3})"));
    ASSERT_FALSE(key.ok());
    EXPECT_EQ(key.diagnostics().items().front().code, "service.bad-request");
    const std::string goals_text = R"json({"usecase": "videocall", "goals": "(attended ana)"})json";
    const auto list = request_from_json(nlohmann::json::parse(goals_text));
    ASSERT_FALSE(list.ok());
    EXPECT_EQ(list.diagnostics().items().front().message, "$.goals: expected a list of strings");
    const auto none = request_from_json(nlohmann::json::parse(R"([1, 2])"));
    ASSERT_FALSE(none.ok());
}

TEST_F(RequestsChecked, TheServiceGoesOnAfterRefusals) {
    MissionRequest bad;
    bad.use_case = "nothing";
    (void)refused(bad);
    MissionRequest good;
    good.use_case = "announcer";
    good.earliest_start = at(12, 45);
    auto accepted = service_->request(good);
    ASSERT_TRUE(accepted.ok());
    service_->run_until(at(13, 30));
    EXPECT_EQ(service_->mission(accepted->id)->state, MissionState::done);
}

}  // namespace
}  // namespace optio::service::testing
