// Loading a Mission for `optio run` and the studio: from a use case file
// (compiled on the fly with the compiler) or from a bundle folder written by
// `optio compile` (domain.pddl, problem-*.pddl, *.rules, robot/, manifest.json).
// Codes: executor.no-such-input, executor.unknown-problem, executor.bundle-*.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "compiler/compiler.h"
#include "core/result.h"
#include "executor/mission.h"
#include "usecase/problem_extension.h"
#include "usecase/robot_profile.h"

namespace optio::executor {

struct LoadedMission {
    Mission mission;
    std::string robot_dir;                   // the robot profile folder used
    std::vector<std::string> problem_names;  // every problem of the use case
    DiagnosticList warnings;
};

// `problem` = "" picks the first problem. From a use case file, the
// problem's declared parameters are bound (given in `extension`, else their
// defaults; one with neither is refused) and `extension` adds objects,
// initial facts and goals to it (usecase/problem_extension.h); a compiled
// bundle refuses an extension (executor.extension-needs-use-case).
[[nodiscard]] Result<LoadedMission> load_mission(const std::string& path, const std::string& problem = {},
                                                 const std::string& robot_dir = {},
                                                 const usecase::ProblemExtension& extension = {});

[[nodiscard]] Result<Mission> mission_from_bundle(const compiler::Bundle& bundle,
                                                  const usecase::RobotProfile& robot,
                                                  const std::string& problem = {});

}  // namespace optio::executor
