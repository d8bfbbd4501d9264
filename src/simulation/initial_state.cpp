#include "lubdyn/simulation/initial_state.hpp"

#include <algorithm>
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
  return random_sequential_placement(std::vector<double>(static_cast<std::size_t>(count), 1.0), box_length,
                                     placement_radius, seed, max_attempts);
}

Placement random_sequential_placement(const std::vector<double>& radii, double box_length, double placement_scale,
                                      std::uint64_t seed, std::int64_t max_attempts) {
  const geometry::ShearBox box = geometry::ShearBox::lees_edwards(box_length);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, box_length);
  const int count = static_cast<int>(radii.size());
  const double largest = radii.empty() ? 1.0 : *std::max_element(radii.begin(), radii.end());

  // A coarse grid of cells of side ≥ the largest contact distance makes each overlap test O(1).
  const int cells = std::max(1, static_cast<int>(std::floor(box_length / (2.0 * placement_scale * largest))));
  const double cell_size = box_length / cells;
  std::vector<std::vector<int>> grid(static_cast<std::size_t>(cells) * cells * cells);
  auto cell_of = [&](double c) { return std::min(cells - 1, static_cast<int>(c / cell_size)); };
  auto wrap_index = [&](int c) { return ((c % cells) + cells) % cells; };

  Placement result{{}, placement_scale, 0};
  result.positions.reserve(3 * static_cast<std::size_t>(count));
  for (int placed = 0; placed < count;) {
    if (++result.attempts > max_attempts)
      throw std::runtime_error("random placement: gave up after " + std::to_string(max_attempts) +
                               " attempts with " + std::to_string(placed) + " of " +
                               std::to_string(count) + " spheres placed");
    const Vec3 r(uniform(rng), uniform(rng), uniform(rng));
    const double a = radii[static_cast<std::size_t>(placed)];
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
            const double contact = placement_scale * (a + radii[static_cast<std::size_t>(j)]);
            if (box.minimum_image(rj - r, 0.0).squaredNorm() < contact * contact) {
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

int remove_overlaps(std::vector<double>& positions, double box_length, double target_gap,
                    int max_sweeps) {
  return remove_overlaps(positions, std::vector<double>(positions.size() / 3, 1.0), box_length, target_gap, max_sweeps);
}

int remove_overlaps(std::vector<double>& positions, const std::vector<double>& radii, double box_length,
                    double target_gap, int max_sweeps) {
  const geometry::ShearBox box = geometry::ShearBox::lees_edwards(box_length);
  // Pair (i, j) must reach (a_i + a_j)(1 + target_gap/2): the target gap is that of two unit
  // spheres, scaled with the pair's mean radius.
  const auto contact_of = [&](std::size_t i, std::size_t j) { return (radii[i] + radii[j]) * (1.0 + 0.5 * target_gap); };
  const double largest = *std::max_element(radii.begin(), radii.end());
  const double search = 2.0 * largest * (1.0 + 0.5 * target_gap);
  const std::size_t n = positions.size() / 3;
  std::vector<double> shift(positions.size());
  std::vector<int> violations(n);
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    const auto pairs = geometry::cell_search_pairs(box, positions, 0.0, search);
    std::fill(shift.begin(), shift.end(), 0.0);
    std::fill(violations.begin(), violations.end(), 0);
    bool any = false;
    for (const auto& pr : pairs) {
      const Vec3 d = box.minimum_image(
          Vec3(positions[3 * pr.j] - positions[3 * pr.i], positions[3 * pr.j + 1] - positions[3 * pr.i + 1],
               positions[3 * pr.j + 2] - positions[3 * pr.i + 2]),
          0.0);
      const double distance = d.norm();
      const double contact = contact_of(static_cast<std::size_t>(pr.i), static_cast<std::size_t>(pr.j));
      if (distance >= contact) continue;
      // Each violated pair is projected to a slightly larger distance so the sweeps end in a
      // finite number of steps instead of creeping towards the target.
      const double aim = contact + 1e-3;
      any = true;
      const Vec3 push = (0.5 * (aim - distance) / distance) * d;
      ++violations[pr.i];
      ++violations[pr.j];
      for (int a = 0; a < 3; ++a) {
        shift[3 * pr.i + a] -= push[a];
        shift[3 * pr.j + a] += push[a];
      }
    }
    if (!any) return sweep;
    // Jacobi projection with averaging over each particle's violated pairs: the plain sum
    // overshoots for particles with many overlaps and the sweeps oscillate.
    for (std::size_t i = 0; i < n; ++i) {
      if (!violations[i]) continue;
      for (int a = 0; a < 3; ++a) {
        double& x = positions[3 * i + a];
        x += shift[3 * i + a] / violations[i];
        x -= box_length * std::floor(x / box_length);  // stay in the primary cell (strain 0)
      }
    }
  }
  throw std::runtime_error("overlap removal did not converge in " + std::to_string(max_sweeps) + " sweeps");
}

InitialState read_initial_state_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open file");
  InitialState state;
  std::string line;
  int line_number = 0, columns = 0;  // 3 or 4, fixed by the first data row
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line[0] == '#') continue;
    if (line_number == 1 && line.find_first_of("xXyYzZ") != std::string::npos &&
        line.find_first_of("0123456789") == std::string::npos)
      continue;  // header
    std::stringstream s(line);
    std::string cell;
    int column = 0;
    double values[4];
    while (std::getline(s, cell, ',')) {
      if (column >= 4) throw std::runtime_error(path + ":" + std::to_string(line_number) + ": more than 4 columns");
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
    if (column != 3 && column != 4)
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": expected x,y,z or x,y,z,r");
    if (columns == 0) columns = column;
    if (column != columns)
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": " + std::to_string(column) +
                               " columns where the first row has " + std::to_string(columns));
    if (column == 4 && !(values[3] > 0.0))
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": radius r must be positive");
    state.positions.insert(state.positions.end(), values, values + 3);
    if (column == 4) state.radii.push_back(values[3]);
  }
  if (state.positions.size() < 6) throw std::runtime_error(path + ": fewer than 2 particles");
  return state;
}

std::vector<double> read_positions_csv(const std::string& path) { return read_initial_state_csv(path).positions; }

}  // namespace lubdyn::simulation
