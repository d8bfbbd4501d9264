#include "lubdyn/simulation/initial_state.hpp"

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include "lubdyn/geometry/neighbour_list.hpp"
#include "lubdyn/geometry/shear_box.hpp"

namespace lubdyn::simulation {

double placement_radius_for(double volume_fraction) { return volume_fraction >= 0.35 ? 0.8 : 1.0; }

Placement random_sequential_placement(int count, double box_length, double placement_radius,
                                      std::uint64_t seed, std::int64_t max_attempts) {
  const geometry::ShearBox box = geometry::ShearBox::lees_edwards(box_length);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, box_length);
  const double contact2 = 4.0 * placement_radius * placement_radius;

  // A coarse grid of cells of side ≥ 2·radius makes each overlap test O(1).
  const int cells = std::max(1, static_cast<int>(std::floor(box_length / (2.0 * placement_radius))));
  const double cell_size = box_length / cells;
  std::vector<std::vector<int>> grid(static_cast<std::size_t>(cells) * cells * cells);
  auto cell_of = [&](double c) { return std::min(cells - 1, static_cast<int>(c / cell_size)); };
  auto wrap_index = [&](int c) { return ((c % cells) + cells) % cells; };

  Placement result{{}, placement_radius, 0};
  result.positions.reserve(3 * static_cast<std::size_t>(count));
  for (int placed = 0; placed < count;) {
    if (++result.attempts > max_attempts)
      throw std::runtime_error("random placement: gave up after " + std::to_string(max_attempts) +
                               " attempts with " + std::to_string(placed) + " of " +
                               std::to_string(count) + " spheres placed");
    const Vec3 r(uniform(rng), uniform(rng), uniform(rng));
    const int cx = cell_of(r.x()), cy = cell_of(r.y()), cz = cell_of(r.z());
    bool overlaps = false;
    for (int dz = -1; dz <= 1 && !overlaps; ++dz)
      for (int dy = -1; dy <= 1 && !overlaps; ++dy)
        for (int dx = -1; dx <= 1 && !overlaps; ++dx) {
          const auto& members =
              grid[(static_cast<std::size_t>(wrap_index(cz + dz)) * cells + wrap_index(cy + dy)) * cells +
                   wrap_index(cx + dx)];
          for (int j : members) {
            const Vec3 rj(result.positions[3 * j], result.positions[3 * j + 1],
                          result.positions[3 * j + 2]);
            if (box.minimum_image(rj - r, 0.0).squaredNorm() < contact2) {
              overlaps = true;
              break;
            }
          }
        }
    if (overlaps) continue;
    grid[(static_cast<std::size_t>(cz) * cells + cy) * cells + cx].push_back(placed);
    result.positions.insert(result.positions.end(), {r.x(), r.y(), r.z()});
    ++placed;
  }
  return result;
}

std::vector<double> read_positions_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open file");
  std::vector<double> positions;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line[0] == '#') continue;
    if (line_number == 1 && line.find_first_of("xXyYzZ") != std::string::npos &&
        line.find_first_of("0123456789") == std::string::npos)
      continue;  // header
    std::stringstream s(line);
    std::string cell;
    int column = 0;
    double values[3];
    while (std::getline(s, cell, ',')) {
      if (column >= 3) break;
      try {
        std::size_t used = 0;
        values[column] = std::stod(cell, &used);
        if (!std::isfinite(values[column])) throw std::invalid_argument("not finite");
      } catch (const std::exception&) {
        throw std::runtime_error(path + ":" + std::to_string(line_number) + ": '" + cell +
                                 "' is not a finite number");
      }
      ++column;
    }
    if (column != 3)
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": expected x,y,z");
    positions.insert(positions.end(), values, values + 3);
  }
  if (positions.size() < 6) throw std::runtime_error(path + ": fewer than 2 particles");
  return positions;
}

}  // namespace lubdyn::simulation
