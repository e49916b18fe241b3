// compiler.action-never-applies waits for a start: a use case whose problems
// have no start facts yet (a new use case's empty `main`) is not told that its
// actions can never apply; once a start is written, an action that cannot is.
#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "compiled.h"
#include "usecase/reader.h"

namespace optio::compiler {
namespace {

// The corpus case where `wave` can never apply, with its goals taken out.
usecase::UseCase never_applies_case() {
    auto read = usecase::read_use_case_file(std::string(OPTIO_SOURCE_DIR) +
                                            "/tests/compiler/usecases/usecase_error_never_applies.yaml");
    EXPECT_TRUE(read.ok());
    usecase::UseCase u = read.value();
    u.problems.at(0).goals.clear();
    return u;
}

void clear_start(usecase::Problem& problem) {
    problem.init.clear();
    problem.init_values.clear();
}

// How many compiler.action-never-applies compiling `u` gives.
std::size_t never_applies(const usecase::UseCase& u) {
    const auto result = compile(u, nullptr);
    const auto& all = result.diagnostics();
    return static_cast<std::size_t>(std::count_if(all.begin(), all.end(), [](const Diagnostic& d) {
        return d.code == "compiler.action-never-applies";
    }));
}

TEST(ActionNeverApplies, NotSaidBeforeAnyProblemHasAStart) {
    usecase::UseCase u = never_applies_case();
    clear_start(u.problems[0]);
    EXPECT_EQ(never_applies(u), 0u);
}

TEST(ActionNeverApplies, SaidOnceAStartExists) {
    EXPECT_EQ(never_applies(never_applies_case()), 1u);
}

TEST(ActionNeverApplies, AProblemWithoutStartDoesNotCount) {
    // A second problem still empty: the started one alone decides, and `wave` still never applies.
    usecase::UseCase u = never_applies_case();
    usecase::Problem draft = u.problems[0];
    draft.id = usecase::ProblemId("draft");
    clear_start(draft);
    u.problems.push_back(draft);
    EXPECT_EQ(never_applies(u), 1u);
}

}  // namespace
}  // namespace optio::compiler
