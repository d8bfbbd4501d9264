#pragma once
// The validated configuration of `lubdyn run` and `lubdyn pair` (keys: ../configs/README.md).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lubdyn/model/suspension_model.hpp"
#include "lubdyn/simulation/particle_radii.hpp"

namespace lubdyn::io {

enum class IntegratorKind { ab4, cvode };

struct IntegratorConfig {
  IntegratorKind kind = IntegratorKind::ab4;
  double dt = 2e-4;            // ab4
  double rtol = 1e-8;          // cvode, relative to the particle radius
  double atol = 1e-8;          // cvode
  int max_order = 12;          // cvode (Adams: 1–12)
  double max_step = 0.0;       // cvode, 0 = unlimited
};

struct ParticlesConfig {
  int count = 0;                 // N (given or derived from φ)
  double volume_fraction = 0.0;  // φ (given or derived from N)
  double box_length = 20.0;
  std::uint64_t seed = 1;
  std::string initial_state;     // CSV file with x,y,z[,r] rows; empty = random placement
  simulation::RadiiSpec radii_spec;  // particles.radii (docs/model.md §12)
  /// The radii of random placement, largest first (from radii_spec, φ, L and the seed); empty
  /// for the monodisperse model and for an initial state (its r column, read with it).
  std::vector<double> radii;
};

struct RunPhaseConfig {
  bool auto_warmup = false;            // warmup_strain = "auto"
  double steady_state_window = 5.0;    // strain per averaging window (auto warm-up)
  double steady_state_tolerance = 0.02;  // relative agreement of successive windows
  double max_warmup_strain = 200.0;    // auto warm-up gives up here (error)
  double warmup_strain = 0.0;
  double strain = 0.0;
  double sample_interval = 0.1;
  double checkpoint_interval = 5.0;
  double initial_strain = 0.0;
  // Accumulated strains at which the flow reverses (docs/model.md §13), ascending.
  std::vector<double> shear_reversals;
};

struct OutputConfig {
  std::string dir = "out/run";
  bool velocities = true;
  bool contacts = false;
};

struct CommonConfig {
  model::ModelParameters model;
  // The user's contact inputs (ContactLaw holds the derived stiffnesses).
  double delta_over_roughness = 0.05;
  double tangential_stiffness_factor = 2.0 / 7.0;
  double max_overlap = 0.05;
  IntegratorConfig integrator;
  OutputConfig output;
  nlohmann::json resolved;  // the config with all defaults, as written to the outputs
  nlohmann::json solver_choice;  // the solve used, and why when solver.kind = "auto" (summary.json)
  std::string file;
};

struct RunConfig : CommonConfig {
  ParticlesConfig particles;
  RunPhaseConfig run;
};

struct PairConfig : CommonConfig {
  std::array<double, 3> initial_separation{-4.0, 0.3, 0.0};
  std::array<double, 2> radii{1.0, 1.0};  // a_α, a_β in reference radii (docs/model.md §12)
  double max_strain = 200.0;
  double output_interval = 0.002;  // strain between pair.csv rows (contact events always written)
};

/// Read and validate; throws ConfigError listing every problem. Nothing is written.
RunConfig load_run_config(const std::string& path);
PairConfig load_pair_config(const std::string& path);
/// Validate a config already in memory (`file` is used in messages).
RunConfig parse_run_config(const nlohmann::json& root, const std::string& file);
PairConfig parse_pair_config(const nlohmann::json& root, const std::string& file);

/// N = round(φ L³ / (4π/3)) (docs/model.md §7).
int particle_count_for(double volume_fraction, double box_length);
double volume_fraction_for(int count, double box_length);

}  // namespace lubdyn::io
