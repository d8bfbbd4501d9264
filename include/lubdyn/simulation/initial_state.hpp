#pragma once
// Initial configurations (docs/model.md §7): random sequential placement without overlap, or a
// CSV file of positions.
#include <cstdint>
#include <string>
#include <vector>

namespace lubdyn::simulation {

struct Placement {
  std::vector<double> positions;  // x, y, z per particle, in [0, L)³
  double placement_radius;        // radius used for the overlap test (1 or reduced)
  std::int64_t attempts;
};

/// Random sequential addition of `count` spheres in a cubic periodic box at strain 0.
/// Each sphere is drawn uniformly and redrawn until it overlaps no earlier one, using
/// `placement_radius` (≤ 1) for the test. Throws if max_attempts is exhausted.
Placement random_sequential_placement(int count, double box_length, double placement_radius,
                                      std::uint64_t seed, std::int64_t max_attempts = 200000000);

/// The same for spheres of the given radii (particle_radii.hpp), placed in that order: a sphere
/// is redrawn while it comes closer than placement_scale × (a_i + a_j) to an earlier one.
/// Equal unit radii give the placement above bit for bit.
Placement random_sequential_placement(const std::vector<double>& radii, double box_length, double placement_scale,
                                      std::uint64_t seed, std::int64_t max_attempts = 200000000);

/// Push overlapping spheres apart until every gap is at least `target_gap` (≥ 0): in each
/// sweep, every pair closer than that moves apart symmetrically along its normal by half the
/// shortfall (displacements summed per particle). Used after placement at a reduced radius,
/// when the radius is restored. Returns the number of sweeps; throws after max_sweeps.
int remove_overlaps(std::vector<double>& positions, double box_length, double target_gap,
                    int max_sweeps = 100000);
/// The same for spheres of the given radii: pair (i, j) is pushed to (a_i + a_j)(1 + target_gap/2),
/// the unit spheres' target gap scaled with the pair's mean radius.
int remove_overlaps(std::vector<double>& positions, const std::vector<double>& radii, double box_length,
                    double target_gap, int max_sweeps = 100000);

/// Placement radius for volume fraction φ. docs/model.md §7 asks for 0.8 at φ ≥ 0.45; full-radius
/// random sequential addition jams near φ ≈ 0.38, so lubdyn uses 0.8 from φ = 0.35 up.
double placement_radius_for(double volume_fraction);

/// An initial state read from a file: positions (3N) and radii (N; empty: all 1).
struct InitialState {
  std::vector<double> positions;
  std::vector<double> radii;
};
/// A CSV file: one "x,y,z" or "x,y,z,r" row per particle (all rows alike; r > 0, in units
/// of the reference radius), an optional header row, '#' comments. Throws
/// std::runtime_error naming the file and line on any problem.
InitialState read_initial_state_csv(const std::string& path);
/// Its positions alone.
std::vector<double> read_positions_csv(const std::string& path);

}  // namespace lubdyn::simulation
