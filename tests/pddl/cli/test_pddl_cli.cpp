// `optio pddl check | fmt | validate` as a user runs them: real process, real
// files, exit codes from the documented bands, JSON that parses.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "run_command.h"

namespace fs = std::filesystem;

namespace {

struct Outcome {
    int exit_code = -1;
    std::string out;
    std::string err;
};

std::string quote(const std::string& s) {
    return optio::testing::shell_quote(s);
}

Outcome run_optio(const std::string& args) {
    const fs::path err_file =
        fs::temp_directory_path() / ("optio-cli-" + std::to_string(::getpid()) + ".err");
    const auto child = optio::testing::run_command(optio::testing::optio_command() + " " + args + " 2>" +
                                                   quote(err_file.string()));
    Outcome run{child.exit_code, child.output, {}};
    std::ifstream in(err_file);
    std::ostringstream text;
    text << in.rdbuf();
    run.err = text.str();
    fs::remove(err_file);
    return run;
}

std::string good(const std::string& name) {
    return quote(std::string(OPTIO_SOURCE_DIR) + "/tests/pddl/good/" + name);
}
std::string bad(const std::string& name) {
    return quote(std::string(OPTIO_SOURCE_DIR) + "/tests/pddl/bad/" + name);
}
std::string bench(const std::string& name) {
    return quote(std::string(OPTIO_SOURCE_DIR) + "/tests/corpus/" + name);  // tests/corpus/README.md
}

}  // namespace

TEST(PddlCli, CheckCleanDomainAndProblemExitsZero) {
    const Outcome run =
        run_optio("pddl check " + good("domain_ok_adl.pddl") + " " + good("problem_ok_adl.pddl"));
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find("domain 'social-robot' ok"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("problem 'announce-menu' ok"), std::string::npos) << run.out;
}

TEST(PddlCli, CheckWithWarningsOnlyExitsOne) {
    const Outcome run = run_optio("pddl check " + bench("miconic/domain.pddl"));
    EXPECT_EQ(run.exit_code, 1) << run.err;
    EXPECT_NE(run.err.find("[pddl.requirement-not-declared]"), std::string::npos) << run.err;
}

TEST(PddlCli, CheckWithErrorsExitsTwoAndShowsTheCaret) {
    const Outcome run = run_optio("pddl check " + bad("domain_error_undeclared_predicate.pddl"));
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find("domain_error_undeclared_predicate.pddl:12:25: error: undeclared predicate 'att'"),
              std::string::npos)
        << run.err;
    EXPECT_NE(run.err.find("^^^"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("did you mean 'at'?"), std::string::npos) << run.err;
}

TEST(PddlCli, CheckJsonIsMachineReadable) {
    const Outcome run = run_optio("pddl check --json " + good("domain_ok_base.pddl") + " " +
                                  bad("problem_error_undeclared_object.pddl"));
    EXPECT_EQ(run.exit_code, 2);
    const auto json = nlohmann::json::parse(run.out);
    EXPECT_FALSE(json["ok"].get<bool>());
    EXPECT_EQ(json["exit_code"], 2);
    ASSERT_EQ(json["files"].size(), 2u);
    EXPECT_TRUE(json["files"][0]["ok"].get<bool>());
    ASSERT_EQ(json["diagnostics"].size(), 1u);
    const auto& d = json["diagnostics"][0];
    EXPECT_EQ(d["code"], "pddl.undeclared-object");
    EXPECT_EQ(d["line"], 4);
    EXPECT_EQ(d["column"], 61);
    EXPECT_EQ(d["notes"][0], "did you mean 'kitchen'?");
}

TEST(PddlCli, MissingFileIsAnInputError) {
    const Outcome run = run_optio("pddl check /nonexistent/domain.pddl");
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find("pddl.file-not-readable"), std::string::npos) << run.err;
}

TEST(PddlCli, FmtPrintsCanonicalTextAndRewritesInPlace) {
    const Outcome printed = run_optio("pddl fmt " + good("domain_ok_adl.pddl"));
    EXPECT_EQ(printed.exit_code, 0) << printed.err;
    EXPECT_EQ(printed.out.rfind("(define (domain social-robot)\n", 0), 0u) << printed.out;
    const fs::path copy = fs::temp_directory_path() / ("optio-fmt-" + std::to_string(::getpid()) + ".pddl");
    fs::copy_file(std::string(OPTIO_SOURCE_DIR) + "/tests/pddl/good/domain_ok_adl.pddl", copy,
                  fs::copy_options::overwrite_existing);
    const Outcome in_place = run_optio("pddl fmt --in-place " + quote(copy.string()));
    EXPECT_EQ(in_place.exit_code, 0) << in_place.err;
    std::ifstream in(copy);
    std::ostringstream text;
    text << in.rdbuf();
    EXPECT_EQ(text.str(), printed.out);
    // Formatting the formatted file changes nothing.
    EXPECT_EQ(run_optio("pddl fmt " + quote(copy.string())).out, printed.out);
    fs::remove(copy);
}

TEST(PddlCli, FmtOfAProblemNeedsItsDomain) {
    const Outcome without = run_optio("pddl fmt " + good("problem_ok_adl.pddl"));
    EXPECT_EQ(without.exit_code, 2);
    EXPECT_NE(without.err.find("--domain"), std::string::npos) << without.err;
    const Outcome with =
        run_optio("pddl fmt " + good("problem_ok_adl.pddl") + " --domain " + good("domain_ok_adl.pddl"));
    EXPECT_EQ(with.exit_code, 0) << with.err;
    EXPECT_EQ(with.out.rfind("(define (problem announce-menu)\n", 0), 0u) << with.out;
}

TEST(PddlCli, ValidateAcceptsAGoodPlanAndRejectsABadOne) {
    const std::string task = bench("blocksworld/domain.pddl") + " " + bench("blocksworld/instance-1.pddl");
    const Outcome valid =
        run_optio("pddl validate " + task + " " + bench("blocksworld/plans/instance-1.plan"));
    EXPECT_EQ(valid.exit_code, 0) << valid.err;
    EXPECT_NE(valid.out.find("plan valid: 6 steps, cost 6"), std::string::npos) << valid.out;

    const fs::path plan = fs::temp_directory_path() / ("optio-plan-" + std::to_string(::getpid()) + ".plan");
    std::ofstream(plan) << "(pick-up b)\n(stack a b)\n";
    const Outcome invalid = run_optio("pddl validate --json " + task + " " + quote(plan.string()));
    fs::remove(plan);
    EXPECT_EQ(invalid.exit_code, 2);
    const auto json = nlohmann::json::parse(invalid.out);
    EXPECT_FALSE(json["valid"].get<bool>());
    EXPECT_EQ(json["failed_step"], 1);
    EXPECT_EQ(json["reason"], "(holding a)");
    EXPECT_EQ(json["diagnostics"][0]["code"], "plan.precondition-unsatisfied");
    EXPECT_EQ(json["diagnostics"][0]["line"], 2);
}

TEST(PddlCli, UsageErrorsAreInTheInputBand) {
    EXPECT_EQ(run_optio("pddl").exit_code, 2);
    EXPECT_EQ(run_optio("pddl validate only-one-argument").exit_code, 2);
}
