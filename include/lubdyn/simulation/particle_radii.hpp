#pragma once
// Sphere radii of a polydisperse suspension (docs/model.md §12), in units of the reference
// radius: bidisperse (small 1, large `ratio`, a given share of the solid volume in the large
// spheres) or continuous with number-mean radius 1 (lognormal, uniform) and a given
// polydispersity (standard deviation / mean of the radius).
#include <cstdint>
#include <string>
#include <vector>

namespace lubdyn::simulation {

enum class RadiiDistribution { monodisperse, bidisperse, lognormal, uniform };

struct RadiiSpec {
  RadiiDistribution distribution = RadiiDistribution::monodisperse;
  double ratio = 1.4;               // bidisperse: large / small radius
  double large_volume_share = 0.5;  // bidisperse: share of the solid volume in the large spheres
  double polydispersity = 0.0;      // lognormal, uniform: standard deviation / mean of the radius
};

/// Radii filling volume fraction φ of a cubic box of side L, largest first (random placement
/// then puts the hardest spheres down first). Bidisperse: N_small = round(φL³(1 − share)/v₁)
/// and N_large = round(φL³ share/(v₁ ratio³)), v₁ = 4π/3. Continuous: N = round(φL³/(v₁⟨a³⟩))
/// radii drawn with `seed` (⟨a³⟩ = (1 + p²)³ lognormal, 1 + 3p² uniform). Throws
/// std::invalid_argument for a ratio ≤ 0, a share outside [0, 1], p < 0, a uniform p ≥ 1/√3
/// (radii down to 0), or fewer than 2 spheres.
std::vector<double> radii_for_volume_fraction(const RadiiSpec& spec, double volume_fraction, double box_length,
                                              std::uint64_t seed);

/// Σ (4π/3) a³ / L³.
double volume_fraction_of(const std::vector<double>& radii, double box_length);
/// φ of `count` spheres of these radii, or of unit radius when `radii` is empty (an initial
/// state without a column r).
double volume_fraction_of(const std::vector<double>& radii, int count, double box_length);

/// The minimum image must be unique over the neighbour list's reach, a_max (2 + h_c) + skin:
/// throws std::runtime_error starting with `source` (the file the radii came from) when the
/// box is too small for the largest radius. Nothing to check for no radii.
void check_box_holds_radii(const std::vector<double>& radii, double box_length, double lubrication_cutoff,
                           double skin, const std::string& source);

/// Species of a set with exactly two distinct radii (a bidisperse placement's, or an initial
/// state's): 1 for the larger, 0 for the smaller; empty for one radius or more than two.
std::vector<int> species_by_size(const std::vector<double>& radii);

}  // namespace lubdyn::simulation
