// A problem's declared parameters (`parameters:` of a problem): read and
// written back, and bound for one mission by usecase::extend_problem: the
// declared object is replaced by the value in the problem's facts, a new
// name becomes an object of the parameter's type, and a wrong type, an
// unknown name or a missing value without default is a located refusal.
// (The declaration's own errors are in the corpus: usecase_error_parameter_*.)
#include <algorithm>

#include <gtest/gtest.h>

#include "usecase/problem_extension.h"
#include "usecase/reader.h"
#include "usecase/validation.h"
#include "usecase/writer.h"

namespace optio::usecase {
namespace {

const std::string VIDEOCALL = std::string(OPTIO_SOURCE_DIR) + "/examples/usecases/videocall.yaml";

UseCase videocall() {
    auto read = read_use_case_file(VIDEOCALL);
    EXPECT_TRUE(read.ok()) << format_diagnostics(read.diagnostics());
    return read.ok() ? read.value() : UseCase{};
}

// The videocall with the patient parameter's default taken away: a mission must name the patient.
UseCase videocall_patient_required() {
    UseCase use_case = videocall();
    for (auto& parameter : use_case.problems.front().parameters)
        if (parameter.name == "patient") parameter.default_value.clear();
    return use_case;
}

std::vector<std::string> texts(const std::vector<Fact>& facts) {
    std::vector<std::string> out;
    for (const auto& fact : facts) out.push_back(fact.text());
    return out;
}

bool has(const std::vector<std::string>& list, const std::string& item) {
    return std::find(list.begin(), list.end(), item) != list.end();
}

ProblemExtension mission(std::vector<std::string> parameters) {
    ProblemExtension extension;
    extension.parameters = std::move(parameters);
    extension.bind_parameters = true;
    return extension;
}

TEST(ProblemParameters, TheVideocallDeclaresPatientAndHall) {
    const UseCase use_case = videocall();
    ASSERT_EQ(use_case.problems.size(), 1u);
    const auto& parameters = use_case.problems.front().parameters;
    ASSERT_EQ(parameters.size(), 2u);
    EXPECT_EQ(parameters[0].name, "patient");
    EXPECT_EQ(parameters[0].object, "patient01");
    EXPECT_EQ(parameters[0].default_value, "patient01");
    EXPECT_EQ(parameters[0].description, "Who the call is for");
    EXPECT_EQ(parameters[1].name, "hall");
    EXPECT_EQ(parameters[1].object, "hall_announce");
    EXPECT_TRUE(parameters[0].object_span.known());
}

TEST(ProblemParameters, TheWriterKeepsTheDeclaration) {
    const std::string written = write_use_case(videocall());
    EXPECT_NE(written.find("    parameters:\n      - name: patient\n        object: patient01\n"
                           "        default: patient01\n"),
              std::string::npos)
        << written;
    auto again = read_use_case(written, "written.yaml");
    ASSERT_TRUE(again.ok()) << format_diagnostics(again.diagnostics());
    EXPECT_EQ(again->problems.front().parameters.size(), 2u);
}

TEST(ProblemParameters, ValuesReplaceTheObjectsInInitialFactsAndGoals) {
    UseCase use_case = videocall();
    const auto diagnostics = extend_problem(use_case, mission({"patient=ana", "hall=hall_tv"}));
    ASSERT_FALSE(diagnostics.has_errors()) << format_diagnostics(diagnostics);
    const Problem& call = use_case.problems.front();
    const auto init = texts(call.init);
    EXPECT_TRUE(has(init, "(current_patient ana)"));
    EXPECT_TRUE(has(init, "(in_hall ana hall_tv)"));
    EXPECT_FALSE(has(init, "(in_hall patient01 hall_announce)"));
    EXPECT_TRUE(has(texts(call.goals), "(attended ana)"));
    EXPECT_FALSE(has(texts(call.goals), "(attended patient01)"));
    const ObjectDecl* ana = use_case.find_object("ana");
    ASSERT_NE(ana, nullptr) << "a new name becomes an object";
    EXPECT_EQ(ana->type, "patient");
    EXPECT_TRUE(validate(use_case).empty()) << format_diagnostics(validate(use_case));
}

TEST(ProblemParameters, ValuesAreReadInLowerCaseAsTheFile) {
    UseCase use_case = videocall();
    ASSERT_FALSE(extend_problem(use_case, mission({"patient=Ana"})).has_errors());
    EXPECT_TRUE(has(texts(use_case.problems.front().goals), "(attended ana)"));
}

TEST(ProblemParameters, DefaultsBindWhatIsNotGiven) {
    UseCase use_case = videocall();
    ASSERT_FALSE(extend_problem(use_case, mission({})).has_errors());
    EXPECT_TRUE(has(texts(use_case.problems.front().init), "(in_hall patient01 hall_announce)"));
}

TEST(ProblemParameters, AnExistingObjectOfTheWrongTypeIsRefusedAtItsValue) {
    UseCase use_case = videocall();
    const auto diagnostics = extend_problem(use_case, mission({"hall=hall_tv", "patient=charging_base"}));
    ASSERT_TRUE(diagnostics.has_errors());
    const Diagnostic& d = diagnostics.items().front();
    EXPECT_EQ(d.code, "usecase.wrong-parameter-type");
    EXPECT_EQ(d.span.file, "--param");
    EXPECT_EQ(d.span.line, 2u);
    EXPECT_EQ(d.span.column, 9u);  // "patient=" is 8 characters
    EXPECT_EQ(d.element, "patient");
    EXPECT_NE(d.message.find("takes a patient, and 'charging_base' is a point"), std::string::npos)
        << d.message;
}

TEST(ProblemParameters, AnUnknownParameterSuggestsTheClosest) {
    UseCase use_case = videocall();
    const auto diagnostics = extend_problem(use_case, mission({"patiant=ana"}));
    ASSERT_TRUE(diagnostics.has_errors());
    const Diagnostic& d = diagnostics.items().front();
    EXPECT_EQ(d.code, "usecase.unknown-parameter");
    EXPECT_EQ(d.span.to_string().rfind("--param:1:1", 0), 0u) << d.span.to_string();
    ASSERT_FALSE(d.notes.empty());
    EXPECT_EQ(d.notes.front(), "did you mean 'patient'?");
}

TEST(ProblemParameters, AMalformedArgumentIsRefused) {
    UseCase use_case = videocall();
    const auto diagnostics = extend_problem(use_case, mission({"patient"}));
    ASSERT_TRUE(diagnostics.has_errors());
    EXPECT_EQ(diagnostics.items().front().code, "usecase.bad-parameter-argument");
}

TEST(ProblemParameters, AMissingParameterWithoutDefaultIsRefused) {
    UseCase use_case = videocall_patient_required();
    const auto diagnostics = extend_problem(use_case, mission({"hall=hall_tv"}));
    ASSERT_TRUE(diagnostics.has_errors());
    const Diagnostic& d = diagnostics.items().front();
    EXPECT_EQ(d.code, "usecase.missing-parameter");
    EXPECT_EQ(d.span.file, "--param");
    EXPECT_EQ(d.element, "patient");
    EXPECT_NE(d.message.find("needs a value for parameter 'patient' (a patient)"), std::string::npos)
        << d.message;
    ASSERT_FALSE(d.notes.empty());
    EXPECT_EQ(d.notes.front().rfind("give it as --param patient=NAME", 0), 0u) << d.notes.front();
}

TEST(ProblemParameters, CompilingTheDrawingDoesNotNeedTheValues) {
    UseCase use_case = videocall_patient_required();
    ProblemExtension nothing;  // not a mission: the problem keeps its objects
    EXPECT_TRUE(extend_problem(use_case, nothing).empty());
    EXPECT_TRUE(has(texts(use_case.problems.front().goals), "(attended patient01)"));
}

}  // namespace
}  // namespace optio::usecase
