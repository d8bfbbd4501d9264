#pragma once
// Verlet neighbour list with a skin, built by a Lees–Edwards-aware cell search (O(N)).
//
// The list holds every pair whose minimum-image centre distance is below
// range + skin at build time. It stays valid (a superset of the pairs closer than `range`)
// until the rebuild criterion fires; see needs_rebuild() for why the criterion is safe under
// shear, where the affine motion alone moves neighbours by |d_y|·Δγ.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "lubdyn/geometry/shear_box.hpp"

namespace lubdyn::geometry {

struct NeighbourPair {
  int i;  // i < j
  int j;
  friend bool operator==(const NeighbourPair&, const NeighbourPair&) = default;
};

/// Stable 64-bit key of an unordered pair (i < j), for carrying per-pair state across rebuilds.
inline std::uint64_t pair_key(int i, int j) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) |
         static_cast<std::uint32_t>(j);
}

/// All pairs with minimum-image distance < cutoff by the O(N²) double loop (reference and
/// unbounded domains). `positions` holds x,y,z per particle.
std::vector<NeighbourPair> brute_force_pairs(const ShearBox& box, std::span<const double> positions,
                                             double strain, double cutoff);

/// Same set by a cell search that accounts for the Lees–Edwards shift of the rows above and
/// below the primary cell. Pairs are returned sorted by (i, j).
std::vector<NeighbourPair> cell_search_pairs(const ShearBox& box, std::span<const double> positions,
                                             double strain, double cutoff);

/// Each particle's pairs as indices into a pair list (compressed rows): particle p's are
/// pair[start[p] .. start[p + 1]), in the order in which a loop over the list meets them, or,
/// given `visit` (a permutation of the pair indices), a loop over the pairs in that order.
/// `end` keeps all of p's pairs, or only those p is the i (or the j) of.
struct PairsByParticle {
  std::vector<int> start;
  std::vector<std::size_t> pair;
  /// Particle p's pair indices, pair[start[p] .. start[p + 1]).
  std::span<const std::size_t> of(int p) const {
    const auto first = static_cast<std::size_t>(start[static_cast<std::size_t>(p)]);
    return std::span<const std::size_t>(pair).subspan(first, static_cast<std::size_t>(start[static_cast<std::size_t>(p) + 1]) - first);
  }
};
enum class PairEnd { both, i, j };
PairsByParticle pairs_by_particle(int particles, std::span<const NeighbourPair> pairs, PairEnd end = PairEnd::both,
                                  std::span<const std::size_t> visit = {});

/// The largest centre distance at which spheres of radii ≤ a_max feel each other's
/// lubrication: a_max (2 + h_c) (docs/model.md §12), exactly 2 + h_c for unit spheres. The
/// list adds its skin to it; the box must exceed twice that for a unique minimum image.
inline double lubrication_reach(double largest_radius, double lubrication_cutoff) {
  return largest_radius * (2.0 + lubrication_cutoff);
}

class NeighbourList {
 public:
  /// `range`: centre distance that must be covered (2 + lubrication cutoff); `skin` > 0.
  NeighbourList(double range, double skin) : range_(range), skin_(skin) {}

  double range() const { return range_; }
  double skin() const { return skin_; }
  double list_cutoff() const { return range_ + skin_; }

  /// True when some pair outside the list could now be closer than `range`.
  /// Criterion: 2·max_i|a_i| + (range + skin)·|γ − γ₀| ≥ skin, where a_i is the displacement
  /// of particle i since the build minus its affine part (y_i(γ₀)·(γ − γ₀), 0, 0). A pair that
  /// can come within `range` has |d_y| < range + skin, so its separation changed by at most
  /// |a_i| + |a_j| + |d_y|·|γ − γ₀|.
  bool needs_rebuild(std::span<const double> positions, double strain) const;

  void build(const ShearBox& box, std::span<const double> positions, double strain);

  /// Spheres of different radii (docs/model.md §12): `range` is then that of the largest pair,
  /// and each pair is kept only within its own share of it, range (a_i + a_j)/(2 a_max) + skin
  /// (the lubrication range (a_i + a_j)(1 + h_c/2) plus the skin, for range = a_max (2 + h_c)).
  /// The rebuild criterion above holds pair by pair. Empty: one range for all (the default).
  void set_radii(std::vector<double> radii);

  /// Reference configuration of the current list (for checkpoints) and its restoration:
  /// rebuilding from the same reference gives the same pairs, hence the same matrix pattern.
  const std::vector<double>& reference_positions() const { return reference_; }
  double reference_strain() const { return reference_strain_; }
  void restore(const ShearBox& box, std::span<const double> reference, double reference_strain,
               std::int64_t builds);

  const std::vector<NeighbourPair>& pairs() const { return pairs_; }
  bool built() const { return !reference_.empty(); }
  std::int64_t builds() const { return builds_; }

 private:
  double range_;
  double skin_;
  std::vector<NeighbourPair> pairs_;
  std::vector<double> reference_;
  std::vector<double> radii_;  // empty: one range for every pair
  double largest_radius_ = 1.0;
  double reference_strain_ = 0.0;
  std::int64_t builds_ = 0;
};

}  // namespace lubdyn::geometry
