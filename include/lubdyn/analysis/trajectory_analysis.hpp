#pragma once
// The observables of the paper's §4 from one H5MD trajectory (MODEL.md §8): MSD and D_yy,
// D_zz; S(q_y); ḡ(r, θ); N_c; Ω_z − Ω∞_z histogram and σ_Ω²; σ_U² and C_yy(τ); mean |ΔU_t|
// near contact over (h, θ). Whatever the file cannot give stays empty (reported as null).
#include <optional>
#include <string>
#include <vector>

#include "lubdyn/analysis/diffusion.hpp"
#include "lubdyn/geometry/vec3.hpp"
#include "lubdyn/io/h5md_reader.hpp"

namespace lubdyn::analysis {

struct AnalysisOptions {
  double skip_strain = 0.0;      // leave out the frames of the first skip_strain (a transient)
  double pair_r_max = 5.0;       // ḡ(r, θ): r from 0 to this
  int pair_r_bins = 60;
  int pair_theta_bins = 36;      // θ ∈ [0°, 180°] about `axis`
  Vec3 axis = Vec3(0, 1, 0);     // polar axis of ḡ (default: the gradient direction y)
  double omega_range = 2.0;      // histogram of Ω_z − Ω∞_z over [−range, range]
  int omega_bins = 80;
  int slip_h_bins = 20;          // |ΔU_t| map: h ∈ [h_min, 2ε] (or the largest contact gap)
  int slip_theta_bins = 18;      // in-plane angle of r_αβ, folded to [0°, 180°)
};

struct Histogram2D {
  std::vector<double> x_edges, y_edges;
  std::vector<double> values;  // x-major: values[ix * ny + iy]
  std::vector<double> counts;
};

struct RunAnalysis {
  std::string path;
  int particles = 0;
  std::int64_t frames = 0;         // frames analysed
  std::int64_t skipped_frames = 0;  // frames left out at the start (AnalysisOptions::skip_strain)
  double frame_spacing = 0.0;
  double duration = 0.0;
  MsdCurve msd_y, msd_z;
  DiffusivityFit fit_y, fit_z;
  std::vector<double> block_d_yy, block_d_zz;  // D from each quarter of the trajectory
  std::optional<double> box_length;
  std::vector<double> q, wavelength, structure_factor;  // q_y = 2πk/L, λ = 2π/q
  std::optional<double> s_max, s_max_wavelength;         // S at λ ≈ 2
  std::optional<Histogram2D> pair_correlation;            // ḡ(r, θ)
  std::optional<double> contacts_per_particle;
  std::optional<double> sigma2_uy, sigma2_omega;
  std::vector<double> omega_edges, omega_density;         // histogram of Ω_z − Ω∞_z
  std::optional<MsdCurve> velocity_autocorrelation;       // C_yy(τ)
  std::optional<Histogram2D> slip_map;                    // mean |ΔU_t| over (h, θ)
};

/// Analyse one trajectory, frame by frame. Frames must be equally spaced in time.
RunAnalysis analyze_trajectory(const io::H5mdReader& reader, const AnalysisOptions& options);

}  // namespace lubdyn::analysis
