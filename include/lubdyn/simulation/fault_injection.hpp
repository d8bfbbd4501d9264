#pragma once
// Test hook of `lubdyn run` (tests/test_reliability.cpp, tests/test_restart.cpp):
// LUBDYN_FAULT_INJECTION="WHAT@STEP" acts on the state just before step STEP:
//   nan      puts a NaN into particle 1's y coordinate;
//   overlap  moves particle 1 half into particle 0;
//   kill     raises SIGKILL (a kill mid-segment at a known step, which a signal sent from
//            outside cannot promise on a run of a fraction of a second).
// Unset (every normal run), it does nothing.
#include <cstdint>

namespace lubdyn::simulation {

void inject_fault(std::int64_t step, double* positions);

}  // namespace lubdyn::simulation
