#include "lubdyn/simulation/particle_radii.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <stdexcept>

#include "lubdyn/geometry/neighbour_list.hpp"
#include "lubdyn/io/run_config.hpp"

namespace lubdyn::simulation {
namespace {

constexpr double kUnitVolume = 4.0 * std::numbers::pi / 3.0;

}  // namespace

std::vector<double> radii_for_volume_fraction(const RadiiSpec& spec, double volume_fraction, double box_length,
                                              std::uint64_t seed) {
  const double solid = volume_fraction * box_length * box_length * box_length;
  std::vector<double> radii;
  switch (spec.distribution) {
    case RadiiDistribution::monodisperse:
      radii.assign(static_cast<std::size_t>(std::llround(solid / kUnitVolume)), 1.0);
      break;
    case RadiiDistribution::bidisperse: {
      if (!(spec.ratio > 0.0)) throw std::invalid_argument("bidisperse radii: the size ratio must be positive");
      if (!(spec.large_volume_share >= 0.0 && spec.large_volume_share <= 1.0))
        throw std::invalid_argument("bidisperse radii: the large spheres' volume share must lie in [0, 1]");
      const auto large = static_cast<std::size_t>(
          std::llround(solid * spec.large_volume_share / (kUnitVolume * spec.ratio * spec.ratio * spec.ratio)));
      const auto small = static_cast<std::size_t>(std::llround(solid * (1.0 - spec.large_volume_share) / kUnitVolume));
      radii.assign(large, spec.ratio);
      radii.insert(radii.end(), small, 1.0);
      break;
    }
    case RadiiDistribution::lognormal:
    case RadiiDistribution::uniform: {
      const double p = spec.polydispersity;
      if (!(p >= 0.0)) throw std::invalid_argument("radii: the polydispersity must be ≥ 0");
      const bool lognormal = spec.distribution == RadiiDistribution::lognormal;
      // Uniform on [1 − w, 1 + w] has standard deviation w/√3.
      const double half_width = std::sqrt(3.0) * p;
      if (!lognormal && !(half_width < 1.0))
        throw std::invalid_argument("uniform radii: a polydispersity ≥ 1/√3 reaches radius 0");
      const double mean_cube = lognormal ? std::pow(1.0 + p * p, 3.0) : 1.0 + 3.0 * p * p;
      const auto count = static_cast<std::size_t>(std::llround(solid / (kUnitVolume * mean_cube)));
      std::mt19937_64 rng(seed ^ 0x5241444949ull);  // a stream of its own, not the placement's
      // Lognormal with mean 1 and standard deviation p: σ² = ln(1 + p²), μ = −σ²/2.
      const double sigma = std::sqrt(std::log1p(p * p));
      std::lognormal_distribution<double> log_normal(-0.5 * sigma * sigma, sigma);
      std::uniform_real_distribution<double> flat(1.0 - half_width, 1.0 + half_width);
      radii.resize(count);
      for (double& a : radii) a = lognormal ? log_normal(rng) : flat(rng);
      std::sort(radii.begin(), radii.end(), std::greater<>());
      break;
    }
  }
  if (radii.size() < 2) throw std::invalid_argument("radii: this volume fraction gives fewer than 2 spheres in the box");
  return radii;
}

double volume_fraction_of(const std::vector<double>& radii, int count, double box_length) {
  return radii.empty() ? io::volume_fraction_for(count, box_length) : volume_fraction_of(radii, box_length);
}

double volume_fraction_of(const std::vector<double>& radii, double box_length) {
  double solid = 0.0;
  for (double a : radii) solid += kUnitVolume * a * a * a;
  return solid / (box_length * box_length * box_length);
}

void check_box_holds_radii(const std::vector<double>& radii, double box_length, double lubrication_cutoff,
                           double skin, const std::string& source) {
  if (radii.empty()) return;
  const double largest = *std::max_element(radii.begin(), radii.end());
  const double reach = geometry::lubrication_reach(largest, lubrication_cutoff) + skin;
  if (!(box_length > 2.0 * reach))
    throw std::runtime_error(source + ": the largest radius " + std::to_string(largest) +
                             " needs particles.box_length > " + std::to_string(2.0 * reach) +
                             " (2 × (a_max (2 + lubrication.cutoff) + neighbour_list.skin))");
}

std::vector<int> species_by_size(const std::vector<double>& radii) {
  if (radii.empty()) return {};
  const auto [smallest, largest] = std::minmax_element(radii.begin(), radii.end());
  std::vector<int> species(radii.size());
  for (std::size_t k = 0; k < radii.size(); ++k) {
    if (radii[k] != *smallest && radii[k] != *largest) return {};
    species[k] = radii[k] == *largest ? 1 : 0;
  }
  if (*smallest == *largest) return {};
  return species;
}

}  // namespace lubdyn::simulation
