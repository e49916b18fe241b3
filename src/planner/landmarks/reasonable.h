// Internal to the landmark generator: reasonable orderings (see landmarks.h).
#pragma once

#include "planner/landmarks.h"
#include "planner/mutexes.h"

namespace optio::planner {

// Adds reasonable_parents to the graph's fact landmarks; needs the mutexes of the task.
void add_reasonable_orderings(const GroundTask& task, const MutexTable& mutexes, LandmarkGraph& graph);

}  // namespace optio::planner
