#include "lubdyn/geometry/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lubdyn::geometry {
namespace {

int floor_div(int a, int b) { return (a >= 0) ? a / b : -((-a + b - 1) / b); }
int positive_mod(int a, int b) { return ((a % b) + b) % b; }

}  // namespace

PairsByParticle pairs_by_particle(int particles, std::span<const NeighbourPair> pairs, PairEnd end,
                                  std::span<const std::size_t> visit) {
  const bool by_i = end != PairEnd::j, by_j = end != PairEnd::i;
  PairsByParticle by;
  by.start.assign(static_cast<std::size_t>(particles) + 1, 0);
  for (const auto& pr : pairs) {
    if (by_i) ++by.start[static_cast<std::size_t>(pr.i) + 1];
    if (by_j) ++by.start[static_cast<std::size_t>(pr.j) + 1];
  }
  for (std::size_t p = 0; p < static_cast<std::size_t>(particles); ++p) by.start[p + 1] += by.start[p];
  by.pair.resize(static_cast<std::size_t>(by.start.back()));
  std::vector<int> fill(by.start.begin(), by.start.end() - 1);
  for (std::size_t q = 0; q < pairs.size(); ++q) {
    const std::size_t k = visit.empty() ? q : visit[q];
    if (by_i) by.pair[static_cast<std::size_t>(fill[static_cast<std::size_t>(pairs[k].i)]++)] = k;
    if (by_j) by.pair[static_cast<std::size_t>(fill[static_cast<std::size_t>(pairs[k].j)]++)] = k;
  }
  return by;
}

std::vector<NeighbourPair> brute_force_pairs(const ShearBox& box, std::span<const double> positions,
                                             double strain, double cutoff) {
  const int n = static_cast<int>(positions.size() / 3);
  std::vector<NeighbourPair> pairs;
  const double cutoff2 = cutoff * cutoff;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const Vec3 d = box.minimum_image(position_of(positions.data(), j) - position_of(positions.data(), i), strain);
      if (d.squaredNorm() < cutoff2) pairs.push_back({i, j});
    }
  return pairs;
}

std::vector<NeighbourPair> cell_search_pairs(const ShearBox& box, std::span<const double> positions,
                                             double strain, double cutoff) {
  if (!box.periodic()) return brute_force_pairs(box, positions, strain, cutoff);
  const double length = box.length();
  if (!(2.0 * cutoff < length))
    throw std::invalid_argument("neighbour search: box length must exceed twice the list cutoff");

  const int n = static_cast<int>(positions.size() / 3);
  const int cells_per_side = std::max(1, static_cast<int>(std::floor(length / cutoff)));
  const double cell_size = length / cells_per_side;
  const double offset = std::fmod(strain * length, length);  // Lees–Edwards x shift of the row above

  // Bin the wrapped positions.
  std::vector<Vec3> wrapped(n);
  std::vector<int> cell_of(n);
  auto cell_index = [&](int cx, int cy, int cz) {
    return (cz * cells_per_side + cy) * cells_per_side + cx;
  };
  auto clamp_cell = [&](double coordinate) {
    return std::min(cells_per_side - 1, static_cast<int>(coordinate / cell_size));
  };
  const int cell_count = cells_per_side * cells_per_side * cells_per_side;
  std::vector<int> head(cell_count, -1), next(n, -1);
  for (int i = 0; i < n; ++i) {
    wrapped[i] = box.wrap(position_of(positions.data(), i), strain);
    const int c = cell_index(clamp_cell(wrapped[i].x()), clamp_cell(wrapped[i].y()),
                             clamp_cell(wrapped[i].z()));
    cell_of[i] = c;
    next[i] = head[c];
    head[c] = i;
  }

  std::vector<NeighbourPair> pairs;
  std::vector<int> candidate_cells;
  const double cutoff2 = cutoff * cutoff;
  for (int i = 0; i < n; ++i) {
    const Vec3& w = wrapped[i];
    candidate_cells.clear();
    const int y_lo = static_cast<int>(std::floor((w.y() - cutoff) / cell_size));
    const int y_hi = static_cast<int>(std::floor((w.y() + cutoff) / cell_size));
    const int z_lo = static_cast<int>(std::floor((w.z() - cutoff) / cell_size));
    const int z_hi = static_cast<int>(std::floor((w.z() + cutoff) / cell_size));
    for (int cy = y_lo; cy <= y_hi; ++cy) {
      // Row k boxes up in y is shifted by k·γL in x: look where its images land near x_i.
      const int k = floor_div(cy, cells_per_side);
      const double shift = k * offset;
      const int x_lo = static_cast<int>(std::floor((w.x() - cutoff - shift) / cell_size));
      const int x_hi = static_cast<int>(std::floor((w.x() + cutoff - shift) / cell_size));
      for (int cz = z_lo; cz <= z_hi; ++cz)
        for (int cx = x_lo; cx <= x_hi; ++cx)
          candidate_cells.push_back(cell_index(positive_mod(cx, cells_per_side),
                                               positive_mod(cy, cells_per_side),
                                               positive_mod(cz, cells_per_side)));
    }
    std::sort(candidate_cells.begin(), candidate_cells.end());
    candidate_cells.erase(std::unique(candidate_cells.begin(), candidate_cells.end()),
                          candidate_cells.end());
    const Vec3 ri = position_of(positions.data(), i);
    for (int c : candidate_cells)
      for (int j = head[c]; j >= 0; j = next[j]) {
        if (j <= i) continue;
        const Vec3 d = box.minimum_image(position_of(positions.data(), j) - ri, strain);
        if (d.squaredNorm() < cutoff2) pairs.push_back({i, j});
      }
  }
  std::sort(pairs.begin(), pairs.end(), [](const NeighbourPair& a, const NeighbourPair& b) {
    return a.i != b.i ? a.i < b.i : a.j < b.j;
  });
  return pairs;
}

bool NeighbourList::needs_rebuild(std::span<const double> positions, double strain) const {
  if (reference_.size() != positions.size()) return true;
  const double dstrain = strain - reference_strain_;
  double max_a2 = 0.0;
  const std::size_t n = positions.size() / 3;
  for (std::size_t i = 0; i < n; ++i) {
    const double ax = positions[3 * i] - reference_[3 * i] - reference_[3 * i + 1] * dstrain;
    const double ay = positions[3 * i + 1] - reference_[3 * i + 1];
    const double az = positions[3 * i + 2] - reference_[3 * i + 2];
    max_a2 = std::max(max_a2, ax * ax + ay * ay + az * az);
  }
  return 2.0 * std::sqrt(max_a2) + list_cutoff() * std::abs(dstrain) >= skin_;
}

void NeighbourList::set_radii(std::vector<double> radii) {
  radii_ = std::move(radii);
  largest_radius_ = radii_.empty() ? 1.0 : *std::max_element(radii_.begin(), radii_.end());
}

void NeighbourList::build(const ShearBox& box, std::span<const double> positions, double strain) {
  pairs_ = cell_search_pairs(box, positions, strain, list_cutoff());
  if (!radii_.empty()) {
    const auto beyond_own_range = [&](const NeighbourPair& p) {
      const double own = range_ * (radii_[static_cast<std::size_t>(p.i)] + radii_[static_cast<std::size_t>(p.j)]) /
                             (2.0 * largest_radius_) + skin_;
      const Vec3 d = box.minimum_image(Vec3(positions[3 * p.j] - positions[3 * p.i],
                                            positions[3 * p.j + 1] - positions[3 * p.i + 1],
                                            positions[3 * p.j + 2] - positions[3 * p.i + 2]),
                                       strain);
      return !(d.norm() < own);
    };
    pairs_.erase(std::remove_if(pairs_.begin(), pairs_.end(), beyond_own_range), pairs_.end());
  }
  reference_.assign(positions.begin(), positions.end());
  reference_strain_ = strain;
  ++builds_;
}

void NeighbourList::restore(const ShearBox& box, std::span<const double> reference,
                            double reference_strain, std::int64_t builds) {
  build(box, reference, reference_strain);
  builds_ = builds;
}

}  // namespace lubdyn::geometry
