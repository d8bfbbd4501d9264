#include "lubdyn/analysis/trajectory_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <map>
#include <numeric>
#include <numbers>
#include <span>
#include <stdexcept>

#include "lubdyn/geometry/neighbour_list.hpp"
#include "lubdyn/geometry/shear_box.hpp"
#include "lubdyn/physics/stress.hpp"

namespace lubdyn::analysis {
namespace {

constexpr double kPi = std::numbers::pi;

Histogram2D make_grid(double x_lo, double x_hi, int nx, double y_lo, double y_hi, int ny) {
  Histogram2D h;
  for (int i = 0; i <= nx; ++i) h.x_edges.push_back(x_lo + (x_hi - x_lo) * i / nx);
  for (int j = 0; j <= ny; ++j) h.y_edges.push_back(y_lo + (y_hi - y_lo) * j / ny);
  h.values.assign(static_cast<std::size_t>(nx * ny), 0.0);
  h.counts.assign(static_cast<std::size_t>(nx * ny), 0.0);
  return h;
}

int bin_of(double v, double lo, double hi, int n) {
  if (!(v >= lo) || !(v < hi)) return -1;
  return std::min(n - 1, static_cast<int>((v - lo) / (hi - lo) * n));
}

bool in_layer_window(double lambda, const AnalysisOptions& o) {
  return analysis::in_layer_window(lambda, o.layer_lambda_min, o.layer_lambda_max);
}

std::size_t frames_per_block(double frame_spacing, double block_strain) {
  return static_cast<std::size_t>(std::max(1.0, std::round(block_strain / frame_spacing)));
}

LayerOrderSeries block_layer_order(const std::vector<double>& peak, const std::vector<double>& lambda,
                                   double frame_spacing, double block_strain) {
  LayerOrderSeries s;
  if (peak.empty() || !(frame_spacing > 0.0)) return s;
  const std::size_t per_block = frames_per_block(frame_spacing, block_strain);
  for (std::size_t from = 0; from < peak.size(); from += per_block) {
    const std::size_t to = std::min(peak.size(), from + per_block);
    double sum = 0.0;
    std::map<double, int> votes;
    for (std::size_t k = from; k < to; ++k) {
      sum += peak[k];
      ++votes[lambda[k]];
    }
    s.strain.push_back(static_cast<double>(from) * frame_spacing);
    s.peak.push_back(sum / static_cast<double>(to - from));
    s.wavelength.push_back(std::max_element(votes.begin(), votes.end(), [](const auto& a, const auto& b) {
                             return a.second < b.second;
                           })->first);
  }
  return s;
}

}  // namespace

RunAnalysis analyze_trajectory(const io::H5mdReader& reader, const AnalysisOptions& o) {
  RunAnalysis r;
  r.path = reader.path();
  r.particles = reader.particles();
  const auto& all_times = reader.times();
  // Frames before times[0] + skip_strain are left out (a transient the run did not warm up through).
  std::int64_t first = 0;
  while (first < reader.frames() && all_times[static_cast<std::size_t>(first)] < all_times.front() + o.skip_strain - 1e-9)
    ++first;
  r.skipped_frames = first;
  // ... and those after times[first] + length_strain (an analysis window inside a long run).
  std::int64_t end = first;
  while (end < reader.frames() && (!o.length_strain || all_times[static_cast<std::size_t>(end)] <=
                                                         all_times[static_cast<std::size_t>(first)] + *o.length_strain + 1e-9))
    ++end;
  r.dropped_frames = reader.frames() - end;
  r.frames = end - first;
  if (r.frames < 8)
    throw io::TrajectoryError(reader.path() + ": at least 8 frames are needed, found " + std::to_string(r.frames) +
                              (first > 0 ? " after skipping " + std::to_string(first) : std::string()) +
                              (r.dropped_frames > 0 ? " and leaving out the last " + std::to_string(r.dropped_frames)
                                                    : std::string()));
  const std::span<const double> times(all_times.data() + first, static_cast<std::size_t>(r.frames));
  r.frame_spacing = (times.back() - times.front()) / static_cast<double>(r.frames - 1);
  for (std::size_t k = 1; k < times.size(); ++k)
    if (std::abs(times[k] - times[k - 1] - r.frame_spacing) > 1e-6 * r.frame_spacing)
      throw io::TrajectoryError(reader.path() + ": frames are not equally spaced in time (frame " +
                                std::to_string(static_cast<std::int64_t>(k) + first) + ")");
  r.duration = times.back() - times.front();
  r.box_length = reader.box_length();
  r.layer_lambda_min = o.layer_lambda_min;
  r.layer_lambda_max = o.layer_lambda_max;

  const int n = r.particles;
  const double density = r.box_length ? n / std::pow(*r.box_length, 3) : 0.0;
  CoordinateSeries ys{n, {}}, zs{n, {}}, uys{n, {}};
  ys.values.reserve(static_cast<std::size_t>(r.frames * n));
  zs.values.reserve(static_cast<std::size_t>(r.frames * n));

  // Structure factor S(q_y), q_y = 2πk/L for k = 1 … L (λ from L down to 1).
  const int k_max = r.box_length ? static_cast<int>(std::floor(*r.box_length)) : 0;
  std::vector<double> s_sum(static_cast<std::size_t>(std::max(k_max, 0)), 0.0);

  // ḡ(r, θ) accumulator.
  const bool pairs = r.box_length && 2.0 * o.pair_r_max < *r.box_length;
  Histogram2D g = make_grid(0.0, o.pair_r_max, o.pair_r_bins, 0.0, 180.0, o.pair_theta_bins);
  const Vec3 axis = o.axis.normalized();

  // Velocity statistics.
  const bool velocities = reader.has_velocities();
  const bool spins = reader.has_angular_velocities();
  double var_uy_sum = 0.0, var_w_sum = 0.0;
  std::vector<double> omega_counts(static_cast<std::size_t>(o.omega_bins), 0.0);
  double omega_total = 0.0;

  // |ΔU_t| map.
  const bool contacts = reader.has_contacts();
  // Contacts reach h = ε(a_α + a_β) (docs/model.md §12): 2ε a_max, 2ε for unit spheres.
  const double largest_radius =
      reader.radii().empty() ? 1.0 : *std::max_element(reader.radii().begin(), reader.radii().end());
  const double h_hi = 2.0 * reader.config_roughness().value_or(0.05) * largest_radius;
  Histogram2D slip = make_grid(-h_hi, h_hi, o.slip_h_bins, 0.0, 180.0, o.slip_theta_bins);

  std::vector<double> x, v, w;
  const geometry::ShearBox box = r.box_length ? geometry::ShearBox::lees_edwards(*r.box_length)
                                              : geometry::ShearBox::unbounded();
  for (std::int64_t k = first; k < end; ++k) {
    reader.positions(k, x);
    for (int i = 0; i < n; ++i) {
      ys.values.push_back(x[3 * i + 1]);
      zs.values.push_back(x[3 * i + 2]);
    }
    const double strain = reader.strain(k);
    double frame_peak = -1.0, frame_lambda = 0.0;
    for (int kk = 1; kk <= k_max; ++kk) {
      const double q = 2.0 * kPi * kk / *r.box_length;
      std::complex<double> sum = 0.0;
      for (int i = 0; i < n; ++i) sum += std::polar(1.0, q * x[3 * i + 1]);
      const double s_k = std::norm(sum) / n;
      s_sum[static_cast<std::size_t>(kk - 1)] += s_k;
      const double lambda = *r.box_length / kk;
      if (in_layer_window(lambda, o) && s_k > frame_peak) {
        frame_peak = s_k;
        frame_lambda = lambda;
      }
    }
    if (frame_peak >= 0.0) {
      r.frame_layer_order.push_back(frame_peak);
      r.frame_layer_wavelength.push_back(frame_lambda);
    }
    if (pairs) {
      for (const auto& p : geometry::cell_search_pairs(box, x, strain, o.pair_r_max)) {
        const Vec3 d = box.minimum_image(position_of(x.data(), p.j) - position_of(x.data(), p.i), strain);
        const double dist = d.norm();
        const double theta = std::acos(std::clamp(d.dot(axis) / dist, -1.0, 1.0)) * 180.0 / kPi;
        // Both orientations of the pair: θ and 180° − θ.
        for (double t : {theta, 180.0 - theta}) {
          const int ir = bin_of(dist, 0.0, o.pair_r_max, o.pair_r_bins), it = bin_of(t, 0.0, 180.0 + 1e-12, o.pair_theta_bins);
          if (ir >= 0 && it >= 0) g.counts[static_cast<std::size_t>(ir * o.pair_theta_bins + it)] += 1.0;
        }
      }
    }
    if (velocities) {
      reader.velocities(k, v);
      double mean = 0, square = 0;
      for (int i = 0; i < n; ++i) {
        const double uy = v[3 * i + 1];
        uys.values.push_back(uy);
        mean += uy / n;
        square += uy * uy / n;
      }
      var_uy_sum += square - mean * mean;
    }
    if (spins) {
      reader.angular_velocities(k, w);
      double mean = 0, square = 0;
      for (int i = 0; i < n; ++i) {
        const double wz = w[3 * i + 2] - geometry::imposed_rotation().z();
        mean += wz / n;
        square += wz * wz / n;
        const int b = bin_of(wz, -o.omega_range, o.omega_range, o.omega_bins);
        if (b >= 0) omega_counts[static_cast<std::size_t>(b)] += 1.0;
        omega_total += 1.0;
      }
      var_w_sum += square - mean * mean;
    }
    if (contacts) {
      const io::ContactFrame c = reader.contacts(k);
      for (std::size_t m = 0; m < c.gaps.size(); ++m) {
        const auto i = c.pairs[2 * m], j = c.pairs[2 * m + 1];
        const Vec3 d = box.minimum_image(position_of(x.data(), j) - position_of(x.data(), i), strain);
        double theta = std::atan2(d.y(), d.x()) * 180.0 / kPi;
        if (theta < 0) theta += 180.0;  // r_αβ and r_βα are the same contact
        const double slip_speed = Vec3(c.surface_velocities[3 * m], c.surface_velocities[3 * m + 1],
                                       c.surface_velocities[3 * m + 2]).norm();
        const int ih = bin_of(c.gaps[m], -h_hi, h_hi, o.slip_h_bins), it = bin_of(theta, 0.0, 180.0, o.slip_theta_bins);
        if (ih >= 0 && it >= 0) {
          slip.values[static_cast<std::size_t>(ih * o.slip_theta_bins + it)] += slip_speed;
          slip.counts[static_cast<std::size_t>(ih * o.slip_theta_bins + it)] += 1.0;
        }
      }
    }
  }

  r.last_positions = x;  // the last frame read (snapshot.csv)
  r.radii = reader.radii();
  r.last_strain = reader.strain(end - 1);
  r.msd_y = mean_squared_displacement(ys, r.frame_spacing);
  r.msd_z = mean_squared_displacement(zs, r.frame_spacing);
  r.fit_y = fit_diffusivity(r.msd_y);
  r.fit_z = fit_diffusivity(r.msd_z);
  // Four consecutive blocks: the error estimate when only one run is given.
  const auto block_fits = [&](const CoordinateSeries& y, const CoordinateSeries& z, std::vector<double>& dyy,
                              std::vector<double>& dzz) {
    const std::size_t block = static_cast<std::size_t>(r.frames / 4);
    if (block < 16) return;
    const auto m = static_cast<std::size_t>(y.particles);
    for (std::size_t b = 0; b < 4; ++b) {
      auto slice = [&](const CoordinateSeries& full) {
        CoordinateSeries part{y.particles, {}};
        part.values.assign(full.values.begin() + static_cast<std::ptrdiff_t>(b * block * m),
                           full.values.begin() + static_cast<std::ptrdiff_t>((b + 1) * block * m));
        return part;
      };
      dyy.push_back(fit_diffusivity(mean_squared_displacement(slice(y), r.frame_spacing)).diffusivity);
      dzz.push_back(fit_diffusivity(mean_squared_displacement(slice(z), r.frame_spacing)).diffusivity);
    }
  };
  block_fits(ys, zs, r.block_d_yy, r.block_d_zz);
  // Per species: the same over each species' particles (their own mean over particles).
  const auto& species = reader.species();
  if (!species.empty()) {
    const int kinds = *std::max_element(species.begin(), species.end()) + 1;
    for (int s = 0; s < kinds; ++s) {
      std::vector<int> members;
      for (int i = 0; i < n; ++i)
        if (species[static_cast<std::size_t>(i)] == s) members.push_back(i);
      if (members.empty()) continue;
      SpeciesDiffusion d;
      d.species = s;
      d.count = static_cast<int>(members.size());
      for (int i : members) d.mean_radius += reader.radii().empty() ? 1.0 : reader.radii()[static_cast<std::size_t>(i)];
      d.mean_radius /= d.count;
      CoordinateSeries sy{d.count, {}}, sz{d.count, {}};
      for (std::int64_t f = 0; f < r.frames; ++f)
        for (int i : members) {
          sy.values.push_back(ys.values[static_cast<std::size_t>(f * n + i)]);
          sz.values.push_back(zs.values[static_cast<std::size_t>(f * n + i)]);
        }
      d.fit_y = fit_diffusivity(mean_squared_displacement(sy, r.frame_spacing));
      d.fit_z = fit_diffusivity(mean_squared_displacement(sz, r.frame_spacing));
      block_fits(sy, sz, d.block_d_yy, d.block_d_zz);
      r.species.push_back(std::move(d));
    }
  }

  if (k_max > 0) {
    for (int kk = 1; kk <= k_max; ++kk) {
      const double q = 2.0 * kPi * kk / *r.box_length;
      r.q.push_back(q);
      r.wavelength.push_back(*r.box_length / kk);
      r.structure_factor.push_back(s_sum[static_cast<std::size_t>(kk - 1)] / static_cast<double>(r.frames));
      // docs/model.md §8: S_max is the peak over the layer window, not S at λ = 2 exactly.
      if (in_layer_window(r.wavelength.back(), o) && (!r.s_max || r.structure_factor.back() > *r.s_max)) {
        r.s_max = r.structure_factor.back();
        r.s_max_wavelength = r.wavelength.back();
      }
    }
    r.layer_order = block_layer_order(r.frame_layer_order, r.frame_layer_wavelength, r.frame_spacing,
                                      o.layer_block_strain);
  }
  if (pairs) {
    // ḡ = counts / (frames · N · ρ · V_bin), V_bin = (2π/3)(r₂³ − r₁³)(cos θ₁ − cos θ₂): the
    // ideal gas gives 1 in every bin.
    for (int ir = 0; ir < o.pair_r_bins; ++ir)
      for (int it = 0; it < o.pair_theta_bins; ++it) {
        const double r1 = g.x_edges[ir], r2 = g.x_edges[ir + 1];
        const double t1 = g.y_edges[it] * kPi / 180.0, t2 = g.y_edges[it + 1] * kPi / 180.0;
        const double volume = 2.0 * kPi / 3.0 * (r2 * r2 * r2 - r1 * r1 * r1) * (std::cos(t1) - std::cos(t2));
        const auto b = static_cast<std::size_t>(ir * o.pair_theta_bins + it);
        g.values[b] = g.counts[b] / (static_cast<double>(r.frames) * n * density * volume);
      }
    r.pair_correlation = g;
  }
  if (const auto stress = reader.observable_tensor("stress")) {
    std::vector<std::array<double, 4>> per_frame;
    const auto direction = reader.observable("shear_direction");
    for (std::int64_t k = std::max<std::int64_t>(first, 1); k < end && 9 * (k + 1) <= static_cast<std::int64_t>(stress->size()); ++k) {
      Mat3 s;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) s(i, j) = (*stress)[static_cast<std::size_t>(9 * k + 3 * i + j)];
      const physics::Rheology rh = physics::rheology_of(s);
      per_frame.push_back({rh.relative_viscosity, rh.first_normal_stress, rh.second_normal_stress, rh.particle_pressure});
      r.frame_rheology_strain.push_back(all_times[static_cast<std::size_t>(k)]);
      const auto frame = static_cast<std::size_t>(k);
      r.frame_shear_direction.push_back(direction && frame < direction->size() ? (*direction)[frame] : 1.0);
    }
    r.frame_rheology = per_frame;
    auto mean_of_range = [&](std::size_t from, std::size_t to) {
      std::array<double, 4> m{};
      for (std::size_t k = from; k < to; ++k)
        for (int q = 0; q < 4; ++q) m[q] += per_frame[k][q] / static_cast<double>(to - from);
      return m;
    };
    if (!per_frame.empty()) {
      r.rheology = mean_of_range(0, per_frame.size());
      const std::size_t per_block = per_frame.size() / 4;
      if (per_block >= 4)
        for (std::size_t b = 0; b < 4; ++b) r.rheology_blocks.push_back(mean_of_range(b * per_block, (b + 1) * per_block));
    }
  }
  if (const auto nc = reader.observable("contacts_per_particle")) {
    // Sampled with the frames (one value per frame) unless a foreign file says otherwise.
    const bool one_per_frame = nc->size() == static_cast<std::size_t>(reader.frames());
    const std::size_t from = one_per_frame ? static_cast<std::size_t>(first) : 0;
    const std::size_t until = one_per_frame ? static_cast<std::size_t>(end) : nc->size();
    double sum = 0;
    for (std::size_t k = from; k < until; ++k) sum += (*nc)[k];
    if (until > from) r.contacts_per_particle = sum / static_cast<double>(until - from);
    // Next to the layer order, over the same blocks of frames: whether contacts follow layers.
    if (one_per_frame && !r.layer_order.strain.empty()) {
      const std::size_t per_block = frames_per_block(r.frame_spacing, o.layer_block_strain);
      for (std::size_t b = from; b < until; b += per_block) {
        const std::size_t to = std::min(until, b + per_block);
        const auto begin = nc->begin() + static_cast<std::ptrdiff_t>(b);
        const auto end = nc->begin() + static_cast<std::ptrdiff_t>(to);
        r.layer_order.contacts_per_particle.push_back(std::accumulate(begin, end, 0.0) / static_cast<double>(to - b));
      }
    }
  }
  if (velocities) {
    r.sigma2_uy = var_uy_sum / static_cast<double>(r.frames);
    r.velocity_autocorrelation = autocorrelation(uys, r.frame_spacing);
  }
  if (spins) {
    r.sigma2_omega = var_w_sum / static_cast<double>(r.frames);
    const double width = 2.0 * o.omega_range / o.omega_bins;
    for (int b = 0; b <= o.omega_bins; ++b) r.omega_edges.push_back(-o.omega_range + b * width);
    for (double c : omega_counts) r.omega_density.push_back(c / (omega_total * width));
  }
  if (contacts) {
    for (std::size_t b = 0; b < slip.values.size(); ++b)
      slip.values[b] = slip.counts[b] > 0 ? slip.values[b] / slip.counts[b] : NAN;
    r.slip_map = slip;
  }
  return r;
}

}  // namespace lubdyn::analysis
