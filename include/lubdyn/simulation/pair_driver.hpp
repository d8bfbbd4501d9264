#pragma once
// `lubdyn pair`: two spheres in unbounded simple shear (paper §3, docs/model.md §8 last item).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lubdyn/io/run_config.hpp"

namespace lubdyn::simulation {

/// One output row of pair.csv (columns: docs/model.md §8).
struct PairRow {
  double strain;
  double x, y, z;        // r_β − r_α
  double h;              // gap |r| − a_α − a_β
  double theta_deg;      // angle between r_αβ and −x
  double dUt;            // |ΔU_t|
  double rel_speed;      // |U_β − U_α|
  double omega_r;        // Ω_α,z + Ω_β,z − 2Ω∞_z
  double kt_xi;          // k_t |ξ|
  double mu_fn;          // μ |F_n|
  std::string regime;    // none | static | dynamic
  // The pair's stresslet beyond the two spheres' Einstein terms (units of 6πηγ̇a³,
  // docs/model.md §11): σ_xy by part, and N1, N2, −tr/3 of the whole.
  double sxy_hydrodynamic, sxy_contact_normal, sxy_contact_tangential;
  double s_n1, s_n2, s_pressure;
};

struct PairResult {
  std::vector<PairRow> rows;
  nlohmann::json summary;
};

struct PairOptions {
  std::string output_dir;  // empty: write nothing
};

/// Run the collision; with an output_dir writes pair.csv and summary.json (last).
PairResult run_pair(const io::PairConfig& config, const PairOptions& options);

}  // namespace lubdyn::simulation
