#pragma once
// Factories of the individual back-ends (private to src/mobility).
#include "lubdyn/mobility/mobility_solver.hpp"

namespace lubdyn::mobility {
std::unique_ptr<MobilitySolver> make_cholmod_solver();
std::unique_ptr<MobilitySolver> make_klu_solver();
std::unique_ptr<MobilitySolver> make_cg_solver(double tolerance, int max_iterations);
std::unique_ptr<MobilitySolver> make_near_contact_cg_solver(double tolerance, int max_iterations,
                                                            double coupling_gap, int subdomain_size,
                                                            SchwarzSweep schwarz);
}  // namespace lubdyn::mobility
