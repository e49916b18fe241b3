// A problem extended for one run: "a video call for ana, who may be in hall
// h03" is the use case's problem with its declared parameters bound
// (`--param patient=ana`: the problem's object patient01 becomes ana in its
// initial facts and goals, usecase/use_case.h ProblemParameter), plus
// objects, initial facts and goals, given on the command line (`optio run
// --param --object --init --goal`) or by the library, without editing the
// YAML file. The extension is applied to the
// UseCase before validation, so it is checked exactly like the file: an
// unknown object or predicate, a wrong type, a goal no action reaches.
//
// Diagnostics locate each given text as `--param:N:C`, `--object:N:C`,
// `--init:N:C` or `--goal:N:C` (the Nth such argument, column C within it); a
// parameter left out is located at `--param` with the parameter as element.
// A `--goal` comparison such as "(>= (battery_level) 20)" is a numeric goal.
// Codes: usecase.bad-parameter-argument, usecase.unknown-parameter,
// usecase.wrong-parameter-type, usecase.missing-parameter,
// usecase.bad-object-argument, usecase.bad-fact, usecase.bad-expression,
// usecase.unknown-problem.
#pragma once

#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "usecase/use_case.h"

namespace optio::usecase {

struct ProblemExtension {
    std::string problem;                  // the problem to extend; "" = the first one
    std::vector<std::string> parameters;  // "patient=ana": a declared parameter and its value
    std::vector<std::string> objects;     // "ana:patient"
    std::vector<std::string> init;        // "(in_hall ana h03)"
    std::vector<std::string> goals;       // "(videocall_done ana)"
    // A mission: every declared parameter is bound, to its given value or its
    // default, and one with neither is refused. Without it (compiling the
    // drawing) the problem keeps its objects unless parameters are given.
    bool bind_parameters = false;
    [[nodiscard]] bool empty() const {
        return parameters.empty() && objects.empty() && init.empty() && goals.empty() && !bind_parameters;
    }
};

// Binds the chosen problem's parameters, then adds the objects to the use
// case and the facts to the problem.
[[nodiscard]] DiagnosticList extend_problem(UseCase& use_case, const ProblemExtension& extension);

}  // namespace optio::usecase
