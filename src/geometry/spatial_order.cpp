#include "lubdyn/geometry/spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace lubdyn::geometry {

std::vector<int> slab_order(const ShearBox& box, std::span<const double> positions, double strain, double cell) {
  if (!(cell > 0.0)) throw std::invalid_argument("slab_order: the cell width must be positive");
  const int particles = static_cast<int>(positions.size() / 3);
  struct Key {
    double slab, column, x;
  };
  std::vector<Key> key(static_cast<std::size_t>(particles));
  for (int p = 0; p < particles; ++p) {
    const Vec3 r = box.wrap(Vec3(positions[3 * p], positions[3 * p + 1], positions[3 * p + 2]), strain);
    key[static_cast<std::size_t>(p)] = {std::floor(r.y() / cell), std::floor(r.z() / cell), r.x()};
  }
  std::vector<int> order(static_cast<std::size_t>(particles));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&key](int a, int b) {
    const Key& ka = key[static_cast<std::size_t>(a)];
    const Key& kb = key[static_cast<std::size_t>(b)];
    if (ka.slab != kb.slab) return ka.slab < kb.slab;
    if (ka.column != kb.column) return ka.column < kb.column;
    if (ka.x != kb.x) return ka.x < kb.x;
    return a < b;
  });
  return order;
}

}  // namespace lubdyn::geometry
