// The simulated robot's repertoire from a robot profile's LowActions
// catalogue: executor::sim_repertoire (executor/sim_world.h), shared with the studio.
#pragma once

#include "executor/sim_world.h"

namespace optio::cli {

using executor::sim_repertoire;

}  // namespace optio::cli
