// Google Benchmark suite: the pieces of one time step on the saved steady-state configuration
// of the paper's densest system (N = 859, φ = 0.45, ε = 2e-3, μ = 0.5, strain 63: the last
// frame of validation/bench/longrun_dt2e-4.json, well past the N_c plateau at ~15; see
// bench/data/README.md), so figures compare across commits.
//   build/bench/lubdyn_benchmarks                       # everything (a few minutes)
//   build/bench/lubdyn_benchmarks --benchmark_filter=Solve
// One thread: run with OMP_THREAD_LIMIT=1 OPENBLAS_NUM_THREADS=1 for one-core figures.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "lubdyn/model/suspension_model.hpp"
#include "lubdyn/simulation/initial_state.hpp"
#include "mobility/near_contact_preconditioner.hpp"

namespace lubdyn {
namespace {

constexpr double kBoxLength = 20.0;
constexpr double kStrain = 63.0;
constexpr double kStep = 2e-4;  // the paper's Δγ

const std::vector<double>& saved_state() {
  static const std::vector<double> positions = simulation::read_positions_csv(
      std::string(LUBDYN_BENCH_DATA) + "/state_N859_phi045_eps2e-3_mu05_strain63.csv");
  return positions;
}

model::ModelParameters parameters(mobility::SolverOptions solver) {
  model::ModelParameters p;
  p.contact = physics::ContactLaw::from_parameters(2e-3, 0.5, 0.05, 2.0 / 7.0);
  p.solver = solver;
  return p;
}

mobility::SolverOptions solver_from_index(int index) {
  mobility::SolverOptions s;
  switch (index) {
    case 0: s.kind = mobility::SolverKind::cholmod; break;
    case 1: s.kind = mobility::SolverKind::klu; break;
    case 2: s.kind = mobility::SolverKind::cg; break;  // block Jacobi, 1e-10
    case 3:
      s.kind = mobility::SolverKind::cg;
      s.cg_preconditioner = mobility::CgPreconditioner::near_contact;
      break;
    case 4: s.kind = mobility::SolverKind::cg; s.cg_tolerance = 1e-6; break;
    default:
      s.kind = mobility::SolverKind::cg;
      s.cg_preconditioner = mobility::CgPreconditioner::near_contact;
      s.cg_tolerance = 1e-6;
      break;
  }
  return s;
}

const char* solver_label(int index) {
  static const char* labels[] = {"cholmod", "klu", "cg_block_jacobi_1e-10", "cg_near_contact_1e-10",
                                 "cg_block_jacobi_1e-6", "cg_near_contact_1e-6"};
  return labels[index];
}

geometry::ShearBox box() { return geometry::ShearBox::lees_edwards(kBoxLength); }

int particles() { return static_cast<int>(saved_state().size() / 3); }

/// The model at the saved state with its contacts registered and A assembled (CHOLMOD
/// options: the benchmarks below use A and the right-hand side, not the model's solver).
model::SuspensionModel assembled_at_saved_state() {
  model::SuspensionModel m(box(), particles(), parameters({}));
  const auto& x = saved_state();
  m.initialize_contacts(kStrain, x.data());
  m.assemble(kStrain, x.data());
  return m;
}

void BM_NeighbourListBuild(benchmark::State& state) {
  geometry::NeighbourList list(2.5, 0.3);
  for (auto _ : state) {
    list.build(box(), saved_state(), kStrain);
    benchmark::DoNotOptimize(list.pairs().data());
  }
  state.counters["pairs"] = static_cast<double>(list.pairs().size());
}
BENCHMARK(BM_NeighbourListBuild)->Unit(benchmark::kMillisecond);

// Lubrication blocks, Hertz and spring forces into the fixed pattern (neighbour list built).
void BM_ResistanceAssembly(benchmark::State& state) {
  model::SuspensionModel m = assembled_at_saved_state();
  const auto& x = saved_state();
  for (auto _ : state) m.assemble(kStrain, x.data());
  state.counters["nonzeros"] = static_cast<double>(m.resistance().matrix().nonZeros());
}
BENCHMARK(BM_ResistanceAssembly)->Unit(benchmark::kMillisecond);

// One product y = A x with the assembled matrix (CG makes one per iteration).
void BM_ResistanceProduct(benchmark::State& state) {
  model::SuspensionModel m = assembled_at_saved_state();
  const auto& a = m.resistance();
  const Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(6 * a.particles(), -1.0, 1.0);
  Eigen::VectorXd y(v.size());
  for (auto _ : state) {
    a.multiply(v, y);
    benchmark::DoNotOptimize(y.data());
  }
  state.counters["nonzeros"] = static_cast<double>(a.matrix().nonZeros());
}
BENCHMARK(BM_ResistanceProduct)->Unit(benchmark::kMicrosecond);

// One application z = P⁻¹ r of the near-contact preconditioner (coupling gap 0.02), factored
// at the saved state: arguments the subdomain size (0: one factor) and 0 for the additive
// Schwarz sum, 1 for the symmetric multiplicative sweep. CG makes one per iteration, so
// (product + application) × iterations per solve is most of a solve's cost.
void BM_NearContactApply(benchmark::State& state) {
  model::SuspensionModel m = assembled_at_saved_state();
  const auto& a = m.resistance();
  mobility::NearContactPreconditioner p(
      0.02, static_cast<int>(state.range(0)),
      state.range(1) ? mobility::SchwarzSweep::multiplicative : mobility::SchwarzSweep::additive);
  p.update(a);
  const Eigen::VectorXd r = Eigen::VectorXd::LinSpaced(6 * a.particles(), -1.0, 1.0);
  Eigen::VectorXd z(r.size());
  for (auto _ : state) {
    p.apply(r, z);
    benchmark::DoNotOptimize(z.data());
  }
  state.counters["subdomains"] = p.subdomains();
}
BENCHMARK(BM_NearContactApply)->Args({0, 0})->Args({100, 0})->Args({100, 1})->Unit(benchmark::kMicrosecond);

// One mobility solve at the state one step after the saved one, warm started (for CG) from
// the solution at the saved state, as in a run.
void BM_MobilitySolve(benchmark::State& state) {
  const auto options = solver_from_index(static_cast<int>(state.range(0)));
  model::SuspensionModel m(box(), particles(), parameters(options));
  std::vector<double> x = saved_state(), v(x.size());
  m.initialize_contacts(kStrain, x.data());
  m.velocities(kStrain, x.data(), v.data());
  const Eigen::VectorXd disturbance = m.disturbance();
  for (std::size_t k = 0; k < x.size(); ++k) x[k] += kStep * v[k];
  m.assemble(kStrain + kStep, x.data());
  // The first guess in A's numbering, as the solvers take it (resistance_matrix.hpp).
  Eigen::VectorXd previous;
  m.resistance().to_rows(disturbance, previous);
  auto solver = mobility::make_mobility_solver(options);
  Eigen::VectorXd solution = previous;
  solver->solve(m.resistance(), m.right_hand_side(), solution);  // analysis outside the loop
  int iterations = 0;
  for (auto _ : state) {
    solution = previous;
    iterations = solver->solve(m.resistance(), m.right_hand_side(), solution).iterations;
  }
  state.SetLabel(solver_label(static_cast<int>(state.range(0))));
  state.counters["cg_iterations"] = iterations;
}
BENCHMARK(BM_MobilitySolve)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

// Full steps as AB4 takes them, from the saved state: one evaluation at the step start,
// advance, spring update. Reports CG iterations and preconditioner factorisations per step.
void run_full_steps(benchmark::State& state, const mobility::SolverOptions& options) {
  model::SuspensionModel m(box(), particles(), parameters(options));
  std::vector<double> x = saved_state(), v(x.size());
  double strain = kStrain;
  m.initialize_contacts(strain, x.data());
  for (auto _ : state) {
    m.begin_step(strain, x.data(), v.data());
    for (std::size_t k = 0; k < x.size(); ++k) x[k] += kStep * v[k];
    m.end_step(strain, strain + kStep, x.data());
    strain += kStep;
  }
  state.counters["cg_iterations_per_step"] = benchmark::Counter(
      static_cast<double>(m.counters().cg_iterations), benchmark::Counter::kAvgIterations);
  state.counters["factorizations_per_step"] = benchmark::Counter(
      static_cast<double>(m.counters().preconditioner_factorizations), benchmark::Counter::kAvgIterations);
}

// Full steps with the near-contact preconditioner: arguments coupling gap × 1e4 and
// −log10 of the CG tolerance.
void BM_FullStepNearContact(benchmark::State& state) {
  auto options = solver_from_index(3);
  options.coupling_gap = static_cast<double>(state.range(0)) * 1e-4;
  options.cg_tolerance = std::pow(10.0, -static_cast<double>(state.range(1)));
  run_full_steps(state, options);
}
BENCHMARK(BM_FullStepNearContact)
    ->ArgsProduct({{10, 30, 100, 200, 500}, {6, 10}})
    ->Unit(benchmark::kMillisecond);

// Full steps with the near-contact preconditioner split into subdomains: arguments the
// subdomain size in particles (0: one subdomain) and 0 for the additive Schwarz sum, 1 for the
// multiplicative sweep; coupling gap 0.02, tolerance 1e-6.
void BM_FullStepSubdomains(benchmark::State& state) {
  auto options = solver_from_index(5);
  options.subdomain_size = static_cast<int>(state.range(0));
  if (state.range(1)) options.schwarz = mobility::SchwarzSweep::multiplicative;
  run_full_steps(state, options);
}
BENCHMARK(BM_FullStepSubdomains)
    ->Args({0, 0})
    ->Args({100, 0})
    ->Args({100, 1})
    ->Args({250, 0})
    ->Args({250, 1})
    ->Args({500, 0})
    ->Unit(benchmark::kMillisecond);

// A full step per solver setting.
void BM_FullStep(benchmark::State& state) {
  run_full_steps(state, solver_from_index(static_cast<int>(state.range(0))));
  state.SetLabel(solver_label(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_FullStep)->Arg(0)->Arg(2)->Arg(3)->Arg(4)->Arg(5)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace lubdyn

BENCHMARK_MAIN();
