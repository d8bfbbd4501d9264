#pragma once
// The observables of the paper's §4 from one H5MD trajectory (docs/model.md §8): MSD and D_yy,
// D_zz; S(q_y); ḡ(r, θ); N_c; Ω_z − Ω∞_z histogram and σ_Ω²; σ_U² and C_yy(τ); mean |ΔU_t|
// near contact over (h, θ). Whatever the file cannot give stays empty (reported as null).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "lubdyn/analysis/diffusion.hpp"
#include "lubdyn/geometry/vec3.hpp"
#include "lubdyn/io/h5md_reader.hpp"

namespace lubdyn::analysis {

struct AnalysisOptions {
  double skip_strain = 0.0;      // leave out the frames of the first skip_strain (a transient)
  std::optional<double> length_strain;  // then use only the frames of the next length_strain
  double pair_r_max = 5.0;       // ḡ(r, θ): r from 0 to this
  int pair_r_bins = 60;
  int pair_theta_bins = 36;      // θ ∈ [0°, 180°] about `axis`
  Vec3 axis = Vec3(0, 1, 0);     // polar axis of ḡ (default: the gradient direction y)
  double omega_range = 2.0;      // histogram of Ω_z − Ω∞_z over [−range, range]
  int omega_bins = 80;
  int slip_h_bins = 20;          // |ΔU_t| map: h ∈ [h_min, 2ε] (or the largest contact gap)
  int slip_theta_bins = 18;      // in-plane angle of r_αβ, folded to [0°, 180°)
  double layer_lambda_min = 1.6;  // S_max: the peak of S(q_y) over λ in [min, max] (layers of
  double layer_lambda_max = 2.4;  // touching spheres: λ = 2, or nested, e.g. 11 layers in L = 20)
  double layer_block_strain = 5.0;  // the per-frame layer order averaged over blocks of this strain
};

/// Layer order against strain: per frame, S_k = |Σ exp(i q_k y)|²/N at the k of the layer
/// window where it is largest, averaged over blocks of frames (a compact time series).
struct LayerOrderSeries {
  std::vector<double> strain;      // block start, strain since the first analysed frame
  std::vector<double> peak;        // block mean of the frame's largest S_k in the window
  std::vector<double> wavelength;  // λ most often at the peak in the block
  std::vector<double> contacts_per_particle;  // block mean of N_c over the same frames (empty
                                              // when the file has no per-frame N_c)
};

struct Histogram2D {
  std::vector<double> x_edges, y_edges;
  std::vector<double> values;  // x-major: values[ix * ny + iy]
  std::vector<double> counts;
};

/// λ within the S_max window [lambda_min, lambda_max] (docs/model.md §8), with room for the
/// rounding of λ = L/k at the window's edges.
inline bool in_layer_window(double lambda, double lambda_min, double lambda_max) {
  return lambda >= lambda_min - 1e-12 && lambda <= lambda_max + 1e-12;
}

/// D_yy and D_zz of one species (docs/model.md §12): the MSD over its particles alone.
struct SpeciesDiffusion {
  int species = 0;
  int count = 0;
  double mean_radius = 0.0;  // 1 when the file has no radii
  DiffusivityFit fit_y, fit_z;
  std::vector<double> block_d_yy, block_d_zz;  // as RunAnalysis's
};

struct RunAnalysis {
  std::string path;
  int particles = 0;
  std::int64_t frames = 0;         // frames analysed
  std::int64_t skipped_frames = 0;  // frames left out at the start (AnalysisOptions::skip_strain)
  std::int64_t dropped_frames = 0;  // frames left out at the end (AnalysisOptions::length_strain)
  double frame_spacing = 0.0;
  double duration = 0.0;
  MsdCurve msd_y, msd_z;
  DiffusivityFit fit_y, fit_z;
  std::vector<double> block_d_yy, block_d_zz;  // D from each quarter of the trajectory
  std::vector<SpeciesDiffusion> species;       // per species, when the file has /particles/all/species
  std::optional<double> box_length;
  std::vector<double> q, wavelength, structure_factor;  // q_y = 2πk/L, λ = 2π/q
  std::optional<double> s_max, s_max_wavelength;         // peak of S(q_y) over the layer window, its λ
  double layer_lambda_min = 0.0, layer_lambda_max = 0.0;  // the window used (AnalysisOptions)
  LayerOrderSeries layer_order;                           // per-frame layer order, in blocks
  std::vector<double> frame_layer_order;                  // per frame: largest S_k in the window
  std::vector<double> frame_layer_wavelength;             // per frame: the λ of that S_k
  // η_r, N1, N2, Π (docs/model.md §11) from /observables/stress: the mean over the analysed
  // frames after frame 0 (an instantaneous value; the others are means over their interval),
  // and over 4 consecutive blocks of them (the error of a single run).
  std::optional<std::array<double, 4>> rheology;
  std::vector<std::array<double, 4>> rheology_blocks;
  // The same per frame (the frames those means are taken over), with each frame's strain and
  // shear direction (±1; 1 when the trajectory has no /observables/shear_direction).
  std::vector<std::array<double, 4>> frame_rheology;
  std::vector<double> frame_rheology_strain, frame_shear_direction;
  std::vector<double> last_positions;                     // the last frame, unwrapped (snapshot)
  std::vector<double> radii;                              // /particles/all/radius (empty: none)
  double last_strain = 0.0;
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
