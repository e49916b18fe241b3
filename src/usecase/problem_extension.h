// A problem extended for one run: "a video call for ana, who may be in hall
// h03" is the use case's problem plus an object, initial facts and goals,
// given on the command line (`optio run --object --init --goal`) or by the
// library, without editing the YAML file. The extension is applied to the
// UseCase before validation, so it is checked exactly like the file: an
// unknown object or predicate, a wrong type, a goal no action reaches.
//
// Diagnostics locate each given text as `--object:N:C`, `--init:N:C` or
// `--goal:N:C` (the Nth such argument, column C within it); codes:
// usecase.bad-object-argument, usecase.bad-fact, usecase.unknown-problem.
#pragma once

#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "usecase/use_case.h"

namespace optio::usecase {

struct ProblemExtension {
    std::string problem;               // the problem to extend; "" = the first one
    std::vector<std::string> objects;  // "ana:patient"
    std::vector<std::string> init;     // "(in_hall ana h03)"
    std::vector<std::string> goals;    // "(videocall_done ana)"
    [[nodiscard]] bool empty() const { return objects.empty() && init.empty() && goals.empty(); }
};

// Adds the objects to the use case and the facts to the chosen problem.
[[nodiscard]] DiagnosticList extend_problem(UseCase& use_case, const ProblemExtension& extension);

}  // namespace optio::usecase
