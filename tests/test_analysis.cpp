// `lubdyn analyze` on synthetic trajectories with known answers (written by plain HDF5 calls,
// so these are also files "not written by lubdyn").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <random>

#include "cli_helpers.hpp"
#include "lubdyn/analysis/analysis_report.hpp"
#include "lubdyn/analysis/trajectory_analysis.hpp"
#include "synthetic_h5md.hpp"

namespace lubdyn {
namespace {

using testing::SyntheticTrajectory;

/// Independent Gaussian random walks: Δy ~ N(0, 2 D_y Δ), Δz ~ N(0, 2 D_z Δ).
SyntheticTrajectory random_walks(int n, int frames, double dt, double dy, double dz, std::uint64_t seed) {
  SyntheticTrajectory t;
  t.particles = n;
  t.dt = dt;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, t.box);
  std::vector<double> x(3 * n);
  for (auto& v : x) v = u(rng);
  for (int f = 0; f < frames; ++f) {
    t.positions.insert(t.positions.end(), x.begin(), x.end());
    for (int i = 0; i < n; ++i) {
      x[3 * i + 1] += std::sqrt(2 * dy * dt) * g(rng);
      x[3 * i + 2] += std::sqrt(2 * dz * dt) * g(rng);
    }
  }
  return t;
}

analysis::RunAnalysis analyse(const SyntheticTrajectory& t, const std::string& name,
                              const analysis::AnalysisOptions& options = {}) {
  const auto dir = testing::scratch_directory("analysis-" + name);
  testing::write_synthetic_h5md((dir / "t.h5").string(), t);
  io::H5mdReader reader((dir / "t.h5").string());
  return analysis::analyze_trajectory(reader, options);
}

// D recovered from random walks. N = 400, T = 100 (1000 frames): the fit uses lags up to
// T/4, i.e. ~N·4 independent displacements at the longest lag; the relative standard error
// of D is then ~ √2/√(4N) ≈ 3.5%, so 10% is a 3σ bound. Positions only: velocity keys null.
TEST(Analysis, RandomWalkRecoversKnownDiffusivity) {
  const auto r = analyse(random_walks(400, 1000, 0.1, 0.05, 0.02, 1), "walk");
  EXPECT_NEAR(r.fit_y.diffusivity, 0.05, 0.1 * 0.05);
  EXPECT_NEAR(r.fit_z.diffusivity, 0.02, 0.1 * 0.02);
  EXPECT_TRUE(r.fit_y.diffusive);
  EXPECT_LE(r.fit_y.gamma0, 0.2 + 1e-12);  // diffusive from the first lags
  const auto j = analysis::combine_runs({r});
  EXPECT_TRUE(j.at("sigma2_Uy").is_null());
  EXPECT_TRUE(j.at("sigma2_Omega").is_null());
  EXPECT_TRUE(j.at("N_c").is_null());
  EXPECT_EQ(j.at("stderr_method"), "blocks");
  EXPECT_FALSE(j.at("D_yy_stderr").is_null());
}

// Ballistic then diffusive: velocity of Ornstein–Uhlenbeck type with correlation time τ = 1
// and variance σ² = 0.09, so MSD ≈ σ²γ² for γ ≪ τ and ≈ 2σ²τγ for γ ≫ τ: D = σ²τ = 0.09.
// γ₀ must lie past the ballistic regime (> τ) and well before the end of the fit range.
TEST(Analysis, BallisticThenDiffusiveFindsGamma0) {
  const int n = 200, frames = 2000;
  const double dt = 0.1, tau = 1.0, sigma2 = 0.09;
  SyntheticTrajectory t;
  t.particles = n;
  t.dt = dt;
  std::mt19937_64 rng(2);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> x(3 * n, 1.0), u(n);
  for (auto& v : u) v = std::sqrt(sigma2) * g(rng);
  const int sub = 20;  // integrate finer than the frame spacing
  const double h = dt / sub, a = std::exp(-h / tau), b = std::sqrt(sigma2 * (1 - a * a));
  for (int f = 0; f < frames; ++f) {
    t.positions.insert(t.positions.end(), x.begin(), x.end());
    for (int s = 0; s < sub; ++s)
      for (int i = 0; i < n; ++i) {
        x[3 * i + 1] += u[i] * h;
        u[i] = a * u[i] + b * g(rng);
      }
  }
  const auto r = analyse(t, "ou");
  EXPECT_GT(r.fit_y.gamma0, tau);
  EXPECT_LT(r.fit_y.gamma0, 20 * tau);
  EXPECT_NEAR(r.fit_y.diffusivity, sigma2 * tau, 0.15 * sigma2 * tau);
}

// S(q_y): particles on planes y = 2j (spacing 2 in a box of 20) give S = N at λ = 2 and
// S ≈ 0 elsewhere; uniform random points give S ≈ 1 at every q (exponentially distributed
// with mean 1 per frame: the mean over 200 frames is within 4/√200 of 1).
TEST(Analysis, StructureFactorOfLayersAndOfRandomPoints) {
  const int n = 300, frames = 200;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 20.0);
  std::uniform_int_distribution<int> plane(0, 9);
  SyntheticTrajectory layered, random;
  layered.particles = random.particles = n;
  for (int f = 0; f < frames; ++f)
    for (int i = 0; i < n; ++i) {
      layered.positions.insert(layered.positions.end(), {u(rng), 2.0 * plane(rng) + 0.5, u(rng)});
      random.positions.insert(random.positions.end(), {u(rng), u(rng), u(rng)});
    }
  const auto l = analyse(layered, "layers");
  ASSERT_TRUE(l.s_max);
  EXPECT_NEAR(*l.s_max_wavelength, 2.0, 1e-12);
  EXPECT_NEAR(*l.s_max, n, 1e-6 * n);
  const auto r = analyse(random, "uniform");
  for (double s : r.structure_factor) EXPECT_NEAR(s, 1.0, 4.0 / std::sqrt(frames));
}

// Layers whose spacing is not L/2: 11 equally spaced planes in L = 20 (λ = 20/11 = 1.82, as
// touching spheres nest). S is N at k = 11 exactly (every particle on a plane, phases 2πj);
// at k = 10 (λ = 2) the 11 planes' phases 2π·10j/11 sum to zero for equal occupancy, so S
// there is only the occupancy noise, O(1) per frame: below N/10 with a wide margin. S_max
// must be the peak over 1.6 ≤ λ ≤ 2.4 (docs/model.md §8), so it reads N at λ = 20/11; reading
// S at λ = 2 (what analyze did before) fails this test. The layers form half-way through:
// the per-frame layer order (largest S_k in the window) is then N, and O(1) before it. N_c is
// given as 2 + frame/1000, so its block means over frames 50b … 50b + 49 are 2 + (50b + 24.5)/1000.
TEST(Analysis, StructureFactorPeakOfElevenLayersIsFoundOffHalfTheBox) {
  const int n = 330, frames = 200;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 20.0);
  SyntheticTrajectory t;
  t.particles = n;
  t.dt = 0.1;
  for (int f = 0; f < frames; ++f)
    for (int i = 0; i < n; ++i) {
      const double y = f < frames / 2 ? u(rng) : (20.0 / 11.0) * (i % 11) + 0.3;
      t.positions.insert(t.positions.end(), {u(rng), y, u(rng)});
    }
  for (int f = 0; f < frames; ++f) t.contacts_per_particle.push_back(2.0 + f / 1000.0);
  const auto r = analyse(t, "eleven-layers");
  ASSERT_TRUE(r.s_max);
  EXPECT_NEAR(*r.s_max_wavelength, 20.0 / 11.0, 1e-12);
  // Half the frames layered (S = N), half random (S ≈ 1): the frame average is ≈ N/2.
  EXPECT_NEAR(*r.s_max, 0.5 * n, 0.02 * n);
  const auto& lambda = r.wavelength;
  const auto at_two = std::find_if(lambda.begin(), lambda.end(), [](double l) { return std::abs(l - 2.0) < 1e-12; });
  ASSERT_NE(at_two, lambda.end());
  EXPECT_LT(r.structure_factor[static_cast<std::size_t>(at_two - lambda.begin())], 0.1 * n);

  ASSERT_EQ(r.frame_layer_order.size(), static_cast<std::size_t>(frames));
  EXPECT_NEAR(r.frame_layer_order.back(), n, 1e-6 * n);
  EXPECT_NEAR(r.frame_layer_wavelength.back(), 20.0 / 11.0, 1e-12);
  // Blocks of 5 strain = 50 frames: two random blocks (peak of 4 exponential S_k, mean
  // ~2, below 10) then two layered ones (exactly N).
  ASSERT_EQ(r.layer_order.peak.size(), 4u);
  EXPECT_LT(r.layer_order.peak[0], 10.0);
  EXPECT_LT(r.layer_order.peak[1], 10.0);
  EXPECT_NEAR(r.layer_order.peak[2], n, 1e-6 * n);
  EXPECT_NEAR(r.layer_order.strain[2], 10.0, 1e-9);
  EXPECT_NEAR(r.layer_order.wavelength[3], 20.0 / 11.0, 1e-12);
  ASSERT_EQ(r.layer_order.contacts_per_particle.size(), 4u);
  for (std::size_t b = 0; b < 4; ++b)
    EXPECT_NEAR(r.layer_order.contacts_per_particle[b], 2.0 + (50.0 * b + 24.5) / 1000.0, 1e-12) << b;
  const auto j = analysis::combine_runs({r});
  EXPECT_EQ(j.at("runs")[0].at("layer_order").at("N_c").size(), 4u);
  // With the first 2 strain (20 frames) skipped the blocks start at frame 20, N_c's too: means
  // 2 + (20 + 50b + 24.5)/1000, and the last block holds the remaining 30 frames.
  analysis::AnalysisOptions skip;
  skip.skip_strain = 2.0;
  const auto s = analyse(t, "eleven-layers-skip", skip);
  ASSERT_EQ(s.layer_order.contacts_per_particle.size(), 4u);
  for (std::size_t b = 0; b < 3; ++b)
    EXPECT_NEAR(s.layer_order.contacts_per_particle[b], 2.0 + (20.0 + 50.0 * b + 24.5) / 1000.0, 1e-12) << b;
  EXPECT_NEAR(s.layer_order.contacts_per_particle[3], 2.0 + (170.0 + 14.5) / 1000.0, 1e-12);
  // --length 10 after the skip: frames 20…120 (strain 2…12), blocks at frames 20, 70 and the
  // single frame 120, every series cut there.
  skip.length_strain = 10.0;
  const auto w = analyse(t, "eleven-layers-window", skip);
  EXPECT_EQ(w.frames, 101);
  EXPECT_EQ(w.dropped_frames, 79);
  EXPECT_NEAR(w.last_strain, 12.0, 1e-9);
  ASSERT_EQ(w.layer_order.contacts_per_particle.size(), 3u);
  for (std::size_t b = 0; b < 2; ++b)
    EXPECT_NEAR(w.layer_order.contacts_per_particle[b], 2.0 + (20.0 + 50.0 * b + 24.5) / 1000.0, 1e-12) << b;
  EXPECT_NEAR(w.layer_order.contacts_per_particle[2], 2.120, 1e-12);
  ASSERT_TRUE(w.contacts_per_particle);
  EXPECT_NEAR(*w.contacts_per_particle, 2.070, 1e-12);  // mean of 2 + f/1000 over f = 20…120
  EXPECT_EQ(w.frame_layer_order.size(), 101u);
  // An N_c series that is not one value per frame cannot be put next to the frames' blocks.
  t.contacts_per_particle.resize(frames / 2);
  EXPECT_TRUE(analyse(t, "eleven-layers-short-nc").layer_order.contacts_per_particle.empty());
  EXPECT_NEAR(j.at("S_max_wavelength").get<double>(), 20.0 / 11.0, 1e-12);
  EXPECT_EQ(j.at("runs")[0].at("structure_factor").at("S").size(), lambda.size());
}

// snapshot.csv folds the last frame into the primary cell with the Lees–Edwards shift: a
// particle one image up in y at strain γ sits γL further in x, so (3 + γL, L + 1, −1) is the
// point (3, 1, L − 1) of the box. (Time is strain: 8 frames 0.1 apart end at γ = 0.7.)
TEST(Analysis, SnapshotFoldsTheLastFrameIntoTheShearedBox) {
  SyntheticTrajectory t;
  t.particles = 2;
  t.dt = 0.1;
  for (int f = 0; f < 8; ++f) t.positions.insert(t.positions.end(), {3.0 + 0.1 * f * 20.0, 21.0, -1.0, 5.0, 5.0, 5.0});
  const auto dir = testing::scratch_directory("analysis-snapshot");
  testing::write_synthetic_h5md((dir / "t.h5").string(), t);
  io::H5mdReader reader((dir / "t.h5").string());
  const auto r = analysis::analyze_trajectory(reader, {});
  analysis::write_report(dir.string(), {r}, analysis::combine_runs({r}));
  std::ifstream in(dir / "snapshot.csv");
  std::string header, first, second;
  std::getline(in, header);
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_EQ(header, "x,y,z");
  double x, y, z;
  ASSERT_EQ(std::sscanf(first.c_str(), "%lf,%lf,%lf", &x, &y, &z), 3) << first;
  EXPECT_NEAR(x, 3.0, 1e-9);
  EXPECT_NEAR(y, 1.0, 1e-9);
  EXPECT_NEAR(z, 19.0, 1e-9);
  EXPECT_EQ(second.substr(0, 2), "5,") << second;
}

// ḡ(r, θ) of an ideal gas is 1 in every bin: each bin holds a Poisson count, checked
// within 5 standard deviations (1/√count) per bin and 2% on average over r > 1.
TEST(Analysis, PairCorrelationOfIdealGasIsOne) {
  const int n = 500, frames = 40;
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0.0, 20.0);
  SyntheticTrajectory t;
  t.particles = n;
  for (int f = 0; f < frames * n * 3; ++f) t.positions.push_back(u(rng));
  const auto r = analyse(t, "gas");
  ASSERT_TRUE(r.pair_correlation);
  const auto& g = *r.pair_correlation;
  double sum = 0;
  int bins = 0;
  for (std::size_t b = 0; b < g.values.size(); ++b) {
    if (g.counts[b] < 50) continue;
    EXPECT_NEAR(g.values[b], 1.0, 5.0 / std::sqrt(g.counts[b])) << b;
    if (g.x_edges[b / (g.y_edges.size() - 1)] > 1.0) {
      sum += g.values[b];
      ++bins;
    }
  }
  ASSERT_GT(bins, 100);
  EXPECT_NEAR(sum / bins, 1.0, 0.02);
}

// C_yy of an AR(1) velocity u_{k+1} = a u_k + √(1 − a²) ξ is a^k. 300 particles × 1000 frames:
// each C(k) has a standard error ~1/√(3·10⁵) ≈ 0.002, so 0.01 is a 5σ bound.
TEST(Analysis, VelocityAutocorrelationOfAr1Series) {
  const int n = 300, frames = 1000;
  const double a = 0.8;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  SyntheticTrajectory t;
  t.particles = n;
  std::vector<double> u(n);
  for (auto& v : u) v = g(rng);
  for (int f = 0; f < frames; ++f) {
    for (int i = 0; i < n; ++i) {
      t.positions.insert(t.positions.end(), {1.0, 1.0 + 0.001 * f, 1.0});
      t.velocities.insert(t.velocities.end(), {0.0, u[i], 0.0});
      u[i] = a * u[i] + std::sqrt(1 - a * a) * g(rng);
    }
  }
  const auto r = analyse(t, "ar1");
  ASSERT_TRUE(r.velocity_autocorrelation);
  for (int k = 0; k <= 5; ++k) EXPECT_NEAR(r.velocity_autocorrelation->msd[k], std::pow(a, k), 0.01) << k;
  ASSERT_TRUE(r.sigma2_uy);
  EXPECT_NEAR(*r.sigma2_uy, 1.0, 0.02);
  EXPECT_FALSE(r.sigma2_omega);  // no angular velocities in the file
}

// C_yy's shape in analysis.json: an oscillating velocity (u = cos(2πγ + φ_i), random
// phases: C_yy(τ) = cos 2πτ) alternates between lobes beyond ±0.05 ten times in τ ≤ 5 and
// has its minimum −1 at a trough τ = k + 1/2; an AR(1) decay (C = 0.8^k) never goes below −0.05.
TEST(Analysis, AutocorrelationShapeTellsOscillationFromDecay) {
  const int n = 200, frames = 400;
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * std::numbers::pi);
  std::normal_distribution<double> g(0.0, 1.0);
  SyntheticTrajectory wave, decay;
  wave.particles = decay.particles = n;
  std::vector<double> phi(n), u(n);
  for (auto& p : phi) p = phase(rng);
  for (auto& v : u) v = g(rng);
  for (int f = 0; f < frames; ++f)
    for (int i = 0; i < n; ++i) {
      for (auto* t : {&wave, &decay}) t->positions.insert(t->positions.end(), {1.0, 1.0 + 0.001 * f, 1.0});
      wave.velocities.insert(wave.velocities.end(), {0.0, std::cos(2.0 * std::numbers::pi * 0.1 * f + phi[i]), 0.0});
      decay.velocities.insert(decay.velocities.end(), {0.0, u[i], 0.0});
      u[i] = 0.8 * u[i] + 0.6 * g(rng);
    }
  const auto w = analysis::combine_runs({analyse(wave, "wave")}).at("runs")[0].at("C_yy_shape");
  EXPECT_EQ(w.at("lobe_alternations"), 10);
  EXPECT_NEAR(w.at("min").get<double>(), -1.0, 0.05);
  const double at = w.at("lag_of_min").get<double>();  // one of the troughs τ = 0.5, 1.5, …
  EXPECT_NEAR(at - std::floor(at), 0.5, 1e-9) << at;
  const auto d = analysis::combine_runs({analyse(decay, "decay")}).at("runs")[0].at("C_yy_shape");
  EXPECT_EQ(d.at("lobe_alternations"), 0);
  EXPECT_GT(d.at("min").get<double>(), -0.05);
}

// Two runs: the mean and the standard error over runs, sd/√n = |D₁ − D₂|/2 for n = 2.
TEST(Analysis, StandardErrorOverTwoRuns) {
  const auto a = analyse(random_walks(200, 400, 0.1, 0.04, 0.04, 6), "run-a");
  const auto b = analyse(random_walks(200, 400, 0.1, 0.06, 0.06, 7), "run-b");
  const auto j = analysis::combine_runs({a, b});
  EXPECT_EQ(j.at("n_runs"), 2);
  EXPECT_EQ(j.at("stderr_method"), "runs");
  const double d1 = a.fit_y.diffusivity, d2 = b.fit_y.diffusivity;
  EXPECT_NEAR(j.at("D_yy").get<double>(), 0.5 * (d1 + d2), 1e-15);
  EXPECT_NEAR(j.at("D_yy_stderr").get<double>(), 0.5 * std::abs(d1 - d2), 1e-15);
}

// --skip and --length: a walk with D = 0.5 for the first 50 strain and 0.05 after it.
// Skipping the first 50 recovers 0.05 from the 500 later frames (N = 400, fit lags up to 12.5:
// relative standard error ~5%, so 15% is a 3σ bound), while the whole trajectory mixes in the
// fast part.
TEST(Analysis, SkipAndLengthChooseTheAnalysedWindow) {
  SyntheticTrajectory t = random_walks(400, 1001, 0.1, 0.05, 0.05, 9);
  // Rebuild the first 501 frames as a faster walk ending where the slow walk starts.
  std::mt19937_64 rng(10);
  std::normal_distribution<double> g(0.0, 1.0);
  const int n = t.particles;
  std::vector<double> x(t.positions.begin(), t.positions.begin() + 3 * n);
  std::vector<double> slow(t.positions.begin(), t.positions.begin() + 3 * n * 501);
  t.positions.erase(t.positions.begin(), t.positions.begin() + 3 * n * 500);  // keep slow frames 500…1000
  std::vector<double> fast;
  for (int f = 0; f < 500; ++f) {
    fast.insert(fast.end(), x.begin(), x.end());
    for (int i = 0; i < n; ++i) {
      x[3 * i + 1] += std::sqrt(2 * 0.5 * 0.1) * g(rng);
      x[3 * i + 2] += std::sqrt(2 * 0.5 * 0.1) * g(rng);
    }
  }
  // Shift the slow part so that it continues from the end of the fast one.
  for (std::size_t k = 0; k < t.positions.size(); ++k) t.positions[k] += x[k % (3 * n)] - slow[3 * n * 500 + k % (3 * n)];
  t.positions.insert(t.positions.begin(), fast.begin(), fast.end());
  ASSERT_EQ(t.positions.size(), static_cast<std::size_t>(3 * n * 1001));

  const auto dir = testing::scratch_directory("analysis-skip");
  testing::write_synthetic_h5md((dir / "t.h5").string(), t);
  io::H5mdReader reader((dir / "t.h5").string());
  analysis::AnalysisOptions skip;
  skip.skip_strain = 50.0;
  const auto r = analysis::analyze_trajectory(reader, skip);
  EXPECT_EQ(r.skipped_frames, 500);
  EXPECT_EQ(r.frames, 501);
  EXPECT_NEAR(r.duration, 50.0, 1e-9);
  EXPECT_NEAR(r.fit_y.diffusivity, 0.05, 0.15 * 0.05);
  EXPECT_NEAR(r.fit_z.diffusivity, 0.05, 0.15 * 0.05);
  EXPECT_GT(analysis::analyze_trajectory(reader, {}).fit_y.diffusivity, 0.1);  // without skipping
  // --length: strain 25…50 alone is the fast walk (D = 0.5; 251 frames, lags up to ~6: a few
  // per cent, so 15% again bounds it); a length past the end drops nothing.
  analysis::AnalysisOptions fast_window;
  fast_window.skip_strain = 25.0;
  fast_window.length_strain = 25.0;
  const auto f = analysis::analyze_trajectory(reader, fast_window);
  EXPECT_EQ(f.skipped_frames, 250);
  EXPECT_EQ(f.frames, 251);
  EXPECT_EQ(f.dropped_frames, 500);
  EXPECT_NEAR(f.fit_y.diffusivity, 0.5, 0.15 * 0.5);
  skip.length_strain = 1000.0;
  EXPECT_EQ(analysis::analyze_trajectory(reader, skip).fit_y.diffusivity, r.fit_y.diffusivity);
  analysis::AnalysisOptions too_short;
  too_short.length_strain = 0.5;  // 6 frames
  EXPECT_THROW(analysis::analyze_trajectory(reader, too_short), io::TrajectoryError);
  analysis::AnalysisOptions too_far;
  too_far.skip_strain = 99.5;
  EXPECT_THROW(analysis::analyze_trajectory(reader, too_far), io::TrajectoryError);
}

// The CLI on a file not written by lubdyn: analysis.json with D and nulls, nothing else needed.
TEST(AnalysisCli, ForeignPositionsOnlyFile) {
  const auto dir = testing::scratch_directory("analysis-cli");
  testing::write_synthetic_h5md((dir / "foreign.h5").string(), random_walks(300, 600, 0.1, 0.05, 0.05, 8));
  const auto r = testing::run_lubdyn("analyze --quiet --no-plots " + (dir / "foreign.h5").string() + " --out " +
                                         (dir / "out").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(dir / "out" / "analysis.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_NEAR(j.at("D_yy").get<double>(), 0.05, 0.15 * 0.05);
  for (const char* key : {"sigma2_Uy", "sigma2_Omega", "N_c"}) EXPECT_TRUE(j.at(key).is_null()) << key;
  for (const char* key : {"D_yy", "D_yy_stderr", "D_zz", "D_zz_stderr", "gamma0", "S_max", "n_runs"})
    EXPECT_TRUE(j.contains(key)) << key;
  // The trajectory is named relative to the analysis folder, not by this machine's path.
  EXPECT_EQ(j.at("runs").at(0).at("path").get<std::string>(), "../foreign.h5");
  const auto bad = testing::run_lubdyn("analyze --quiet " + (dir / "missing.h5").string(), dir);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("missing.h5: cannot open"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace lubdyn
