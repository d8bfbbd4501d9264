#include "lubdyn/simulation/run_driver.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <optional>

#include "lubdyn/io/checkpoint.hpp"
#include "lubdyn/io/output_files.hpp"
#include "lubdyn/io/run_checkpoint_meta.hpp"
#include "lubdyn/io/trajectory_writer.hpp"
#include "lubdyn/model/scoped_seconds.hpp"
#include "lubdyn/model/suspension_model.hpp"
#include "lubdyn/simulation/fault_injection.hpp"
#include "lubdyn/simulation/initial_state.hpp"
#include "lubdyn/simulation/integrator_factory.hpp"
#include "lubdyn/simulation/particle_radii.hpp"
#include "lubdyn/simulation/progress.hpp"
#include "lubdyn/simulation/run_summary.hpp"
#include "lubdyn/simulation/steady_state.hpp"
#include "lubdyn/version.hpp"

namespace lubdyn::simulation {
namespace {

namespace fs = std::filesystem;

std::atomic<int> stop_signal{0};
extern "C" void request_stop(int signal) { stop_signal.store(signal); }

/// Installs SIGTERM/SIGINT handlers for the lifetime of a run.
class SignalGuard {
 public:
  SignalGuard() {
    stop_signal.store(0);
    previous_term_ = std::signal(SIGTERM, request_stop);
    previous_int_ = std::signal(SIGINT, request_stop);
  }
  ~SignalGuard() {
    std::signal(SIGTERM, previous_term_);
    std::signal(SIGINT, previous_int_);
  }

 private:
  void (*previous_term_)(int);
  void (*previous_int_)(int);
};

/// The config keys that may differ between a checkpoint and its resumption.
nlohmann::json comparable(nlohmann::json config) {
  config.erase("output");
  if (config.contains("run")) config["run"].erase("strain");
  return config;
}

using Progress = io::RunProgress;

class RunDriver {
 public:
  RunDriver(const io::RunConfig& config, const RunOptions& options)
      : config_(config), options_(options), dir_(options.output_dir) {}

  nlohmann::json run() {
    const auto wall_start = std::chrono::steady_clock::now();
    cpu_start_ = process_cpu_seconds();
    if (options_.resume)
      prepare_from_checkpoint();
    else
      prepare_fresh();
    setup_seconds_ = seconds_since(wall_start);
    model_times_at_setup_ = model_->times();
    SignalGuard signals;
    loop(wall_start);
    const double wall = seconds_since(wall_start);
    const nlohmann::json breakdown = time_breakdown(wall);  // before the last checkpoint, as `wall`
    const double cpu = segment_cpu_seconds();
    write_checkpoint(wall, cpu);
    return finish(wall, cpu, breakdown);
  }

 private:
  static double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  }
  /// CPU time of this process, all threads: a run's cost in core-seconds, which the wall
  /// time overstates whenever other work shares the cores.
  static double process_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
  double segment_cpu_seconds() const { return process_cpu_seconds() - cpu_start_; }
  std::string path(const char* name) const { return (fs::path(dir_) / name).string(); }

  void build(int particles, const std::vector<double>& positions, double strain) {
    particles_ = particles;
    model_.emplace(geometry::ShearBox::lees_edwards(config_.particles.box_length), particles, config_.model, radii_);
    state_.emplace(model_->state_size(), context_);
    frame_velocities_.emplace(model_->state_size(), context_);
    std::copy(positions.begin(), positions.end(), state_->data());
    progress_.strain = strain;
    layout_.particles = particles;
    layout_.box_length = config_.particles.box_length;
    layout_.velocities = config_.output.velocities;
    layout_.contacts = config_.output.contacts;
    layout_.parameters = config_.resolved;
    layout_.radii = radii_;
    layout_.species = species_by_size(radii_);
  }

  void prepare_fresh() {
    // A fresh run into a used directory (--force): earlier completion markers, diagnostics
    // and checkpoints would describe another run, so they go before anything is written.
    for (const char* stale : {"summary.json", "failure.json", "checkpoint.h5", "checkpoint.h5.prev",
                              "checkpoint.h5.prev.tmp", "checkpoint.h5.tmp", "checkpoint_failed_state.h5",
                              "checkpoint_failed_state.h5.prev", "checkpoint_failed_state.h5.prev.tmp",
                              "checkpoint_failed_state.h5.tmp"}) {
      std::error_code ec;
      fs::remove(path(stale), ec);
    }
    std::vector<double> initial;
    int particles = config_.particles.count;
    volume_fraction_ = config_.particles.volume_fraction;
    const double box_length = config_.particles.box_length;
    const auto& law = config_.model.contact;
    if (!config_.particles.initial_state.empty()) {
      InitialState read = read_initial_state_csv(config_.particles.initial_state);
      initial = std::move(read.positions);
      radii_ = std::move(read.radii);
      particles = static_cast<int>(initial.size() / 3);
      volume_fraction_ = volume_fraction_of(radii_, particles, box_length);
      check_box_holds_radii(radii_, box_length, config_.model.lubrication_cutoff, config_.model.neighbour_skin,
                            config_.particles.initial_state);
    } else if (!config_.particles.radii.empty()) {
      // particles.radii (docs/model.md §12): largest first, each at 0.8 of its radius at φ ≥ 0.35
      // (§7), then overlaps pushed apart to the scaled gap ξ = 2(ε − δ) as below.
      radii_ = config_.particles.radii;
      placement_radius_ = placement_radius_for(volume_fraction_);
      initial = random_sequential_placement(radii_, box_length, placement_radius_, config_.particles.seed).positions;
      if (placement_radius_ < 1.0)
        overlap_sweeps_ = remove_overlaps(initial, radii_, box_length, 2.0 * (law.roughness - law.delta));
    } else {
      placement_radius_ = placement_radius_for(volume_fraction_);
      initial = random_sequential_placement(particles, box_length, placement_radius_, config_.particles.seed).positions;
      // Radius restored: overlaps pushed apart to the gap at which the Hertz force balances
      // the unit force, 2(ε − δ) (eq. 2.7).
      if (placement_radius_ < 1.0)
        overlap_sweeps_ = remove_overlaps(initial, box_length, 2.0 * (law.roughness - law.delta));
    }
    const double start = config_.run.initial_strain;
    build(particles, initial, start);
    start_strain_ = start;
    apply_shear_protocol();
    model_->initialize_contacts(start, state_->data());
    initial_min_gap_ = model_->minimum_gap(start, state_->data());
    if (initial_min_gap_ < -config_.max_overlap)
      throw OverlapError("initial state: particles overlap by " + std::to_string(-initial_min_gap_) +
                         ", more than lubrication.max_overlap = " + std::to_string(config_.max_overlap));
    integrator_ = make_integrator(config_.integrator, *model_, *state_, start, context_);
    detector_.emplace(start, config_.run.steady_state_window, config_.run.steady_state_tolerance);
    if (!config_.run.auto_warmup && config_.run.warmup_strain <= 0.0) begin_production(start);
    progress_.next_checkpoint = start + config_.run.checkpoint_interval;
    writer_ = io::create_h5md_writer(path("trajectory.h5"), layout_);
  }

  void prepare_from_checkpoint() {
    const io::Checkpoint c = io::read_checkpoint(path("checkpoint.h5"));
    const io::RunCheckpointMeta m = io::read_checkpoint_meta(c.meta, path("checkpoint.h5"));
    if (comparable(m.config) != comparable(config_.resolved))
      throw io::CheckpointError(path("checkpoint.h5") + ": written with a different config (only run.strain "
                                                        "and output.* may change on --resume)");
    radii_ = c.radii;
    build(m.start.particles, c.positions, m.progress.strain);
    model_->restore(c.model);
    integrator_ = make_integrator(config_.integrator, *model_, *state_, progress_.strain, context_);
    integrator_->restore(c.integrator);
    volume_fraction_ = m.start.volume_fraction;
    placement_radius_ = m.start.placement_radius;
    overlap_sweeps_ = m.start.overlap_removal_sweeps;
    initial_min_gap_ = m.start.initial_min_gap;
    start_strain_ = m.start.start_strain;
    progress_ = m.progress;
    if (progress_.reversals_done < 0 ||
        progress_.reversals_done > static_cast<std::int64_t>(config_.run.shear_reversals.size()))
      throw io::CheckpointError(path("checkpoint.h5") + ": records more shear reversals than run.shear_reversals lists");
    apply_shear_protocol();
    detector_ = SteadyStateDetector::from_json(m.steady_state);
    writer_ = io::reopen_h5md_writer(path("trajectory.h5"), layout_, progress_.frames);
    std::error_code ec;
    fs::remove(path("summary.json"), ec);  // the run is unfinished again until it ends
  }

  double end_strain() const { return progress_.production ? progress_.production_start + config_.run.strain : INFINITY; }
  std::int64_t frame_count() const { return std::llround(config_.run.strain / config_.run.sample_interval); }
  double frame_time(std::int64_t k) const {
    return k >= frame_count() ? end_strain() : progress_.production_start + static_cast<double>(k) * config_.run.sample_interval;
  }
  double tolerance() const { return 1e-9 * std::max(1.0, std::abs(progress_.strain)); }
  double contacts_per_particle() const { return 2.0 * static_cast<double>(model_->contacts().size()) / particles_; }

  void begin_production(double at) {
    progress_.production = true;
    progress_.production_start = at;
    progress_.next_frame = 0;
  }

  /// The strain the next step must not pass: the next frame or end of warm-up, or the next
  /// reversal if that comes first (steps never straddle one).
  double next_target() const {
    double target = start_strain_ + config_.run.warmup_strain;
    if (progress_.production) target = frame_time(progress_.next_frame);
    else if (config_.run.auto_warmup) target = reachable_target(config_.integrator, progress_.strain, progress_.strain + 1.0);
    if (reversal_pending()) target = std::min(target, next_reversal());
    return target;
  }

  bool reversal_pending() const {
    return progress_.reversals_done < static_cast<std::int64_t>(config_.run.shear_reversals.size());
  }
  double next_reversal() const { return config_.run.shear_reversals[static_cast<std::size_t>(progress_.reversals_done)]; }
  /// The model's shear after the reversals made so far (docs/model.md §13).
  void apply_shear_protocol() {
    model_->set_shear(geometry::shear_segment_after(config_.run.shear_reversals,
                                                    static_cast<std::size_t>(progress_.reversals_done), start_strain_));
  }
  /// At a reversal strain: turn the flow, and restart the integrator's history (the velocities
  /// jump). After that strain's frame, whose stress is the mean over the steps before it.
  void reverse_if_due() {
    if (!reversal_pending() || progress_.strain < next_reversal() - tolerance()) return;
    ++progress_.reversals_done;
    apply_shear_protocol();
    integrator_->restart_history(progress_.strain, *state_);
  }
  double shear_rate() const { return model_->shear().rate; }

  void loop(std::chrono::steady_clock::time_point wall_start) {
    ProgressReporter reporter(options_.quiet, total_strain_estimate(), progress_.strain - start_strain_);
    for (;;) {
      if (progress_.production && progress_.next_frame <= frame_count() &&
          std::abs(progress_.strain - frame_time(progress_.next_frame)) <= tolerance()) {
        guarded(wall_start, [&] { write_frame(); });
        ++progress_.next_frame;
      }
      reverse_if_due();
      if (progress_.production && progress_.strain >= end_strain() - tolerance()) break;
      const double before = progress_.strain;
      const double nc_before = contacts_per_particle();
      inject_fault(progress_.steps, state_->data());
      guarded(wall_start, [&] { progress_.strain = integrator_->step(*model_, before, *state_, next_target()); });
      ++progress_.steps;

      const double gap = model_->min_gap();
      if (gap < -config_.max_overlap) {
        const auto [i, j] = model_->min_gap_pair();
        fail(wall_start, "overlap",
             "overlap of depth " + std::to_string(-gap) + " between particles " + std::to_string(i) + " and " +
                 std::to_string(j) + " exceeds lubrication.max_overlap = " + std::to_string(config_.max_overlap) +
                 " at strain " + std::to_string(progress_.strain),
             {i, j});
      }
      // The stress of the step's start state, over the step (as N_c below), in the frame of
      // forward shear so that means across a reversal keep their meaning.
      const model::StressComponents stress = in_forward_shear_frame(model_->step_stress(), shear_rate());
      add_stress(progress_.stress_since_frame, stress, progress_.strain - before);
      progress_.strain_since_frame += progress_.strain - before;
      if (progress_.production) {
        add_stress(progress_.stress_production, stress, progress_.strain - before);
        progress_.contacts_integral += nc_before * (progress_.strain - before);
        progress_.min_gap_production = std::min(progress_.min_gap_production, gap);
      } else {
        detector_->add(before, progress_.strain, nc_before);
        if (config_.run.auto_warmup) {
          if (detector_->steady_at()) {
            begin_production(progress_.strain);
            reporter.set_total(progress_.strain - start_strain_ + config_.run.strain);
          } else if (progress_.strain - start_strain_ > config_.run.max_warmup_strain) {
            throw std::runtime_error("steady state not reached within run.max_warmup_strain = " +
                                     std::to_string(config_.run.max_warmup_strain) +
                                     " (window means of N_c: " + nlohmann::json(detector_->window_means()).dump() + ")");
          }
        } else if (progress_.strain >= start_strain_ + config_.run.warmup_strain - tolerance()) {
          begin_production(start_strain_ + config_.run.warmup_strain);
        }
      }
      if (progress_.strain >= progress_.next_checkpoint - tolerance()) {
        // Advance first: the checkpoint must record the next one, or a run resumed from it
        // writes (and forgets its solver history at) an extra checkpoint after its first
        // step, which the uninterrupted run does not.
        while (progress_.next_checkpoint <= progress_.strain + tolerance())
          progress_.next_checkpoint += config_.run.checkpoint_interval;
        write_checkpoint(seconds_since(wall_start), segment_cpu_seconds());
      }
      if (const int signal = stop_signal.load()) {
        write_checkpoint(seconds_since(wall_start), segment_cpu_seconds());
        throw Interrupted(signal, "stopped by signal " + std::to_string(signal) + " at strain " +
                                      std::to_string(progress_.strain) + " after writing " + path("checkpoint.h5") +
                                      " (continue with --resume)");
      }
      reporter.update(progress_.strain - start_strain_, phase_text());
    }
    timed_output([&] { writer_->flush(); });
    reporter.finish(progress_.strain - start_strain_, "done");
  }

  /// 0 while an auto warm-up has not ended (length unknown).
  /// Run `work` (which solves for velocities), turning numerical faults into a stop.
  template <typename Work>
  void guarded(std::chrono::steady_clock::time_point wall_start, Work&& work) {
    try {
      work();
    } catch (const model::NumericalFault& e) {
      fail(wall_start, "numerical", e.what(), e.particles());
    } catch (const mobility::SolveError& e) {
      fail(wall_start, "solver", e.what(), {});
    }
  }

  /// Stop on a numerical fault: DIR/failure.json names the step, strain and particles; the
  /// state reached goes to DIR/checkpoint_failed_state.h5; DIR/checkpoint.h5 (the last good
  /// one) is left as it was.
  [[noreturn]] void fail(std::chrono::steady_clock::time_point wall_start, const std::string& kind,
                         const std::string& what, const std::vector<int>& particles) {
    nlohmann::json diagnostic = {{"kind", kind}, {"error", what}, {"strain", progress_.strain},
                                 {"step", progress_.steps}, {"particles", particles}};
    nlohmann::json pairs = nlohmann::json::array();
    for (const auto& c : model_->contacts())
      for (int p : particles)
        if (c.second.i == p || c.second.j == p) pairs.push_back({c.second.i, c.second.j});
    diagnostic["contacts_of_those_particles"] = pairs;
    std::string note = " (diagnostic in " + path("failure.json");
    try {
      io::write_json_atomically(path("failure.json"), diagnostic);
      write_checkpoint(seconds_since(wall_start), segment_cpu_seconds(), "checkpoint_failed_state.h5");
      note += ", state reached in " + path("checkpoint_failed_state.h5");
    } catch (const std::exception& e) {
      note += std::string("; the failed state could not be saved: ") + e.what();
    }
    note += fs::exists(path("checkpoint.h5")) ? "; last good checkpoint kept)" : ")";
    if (kind == "overlap") throw OverlapError(what + note);
    throw NumericalStop(what + note);
  }

  double total_strain_estimate() const {
    if (config_.run.auto_warmup)
      return progress_.production ? progress_.production_start - start_strain_ + config_.run.strain : 0.0;
    return config_.run.warmup_strain + config_.run.strain;
  }

  std::string phase_text() const {
    char text[96];
    std::snprintf(text, sizeof text, "%s  Nc %.3f", progress_.production ? "production" : "warm-up",
                  contacts_per_particle());
    return text;
  }

  void write_frame() {
    model_->velocities(progress_.strain, state_->data(), frame_velocities_->data());
    // A run that ends here and is extended with --resume continues from a checkpoint written
    // after this solve, with a fresh solver: forget the solver's history here too, so that
    // the uninterrupted run takes the same next step.
    model_->forget_solver_history();
    std::vector<double> angular(3 * static_cast<std::size_t>(particles_));
    double uy_sum = 0, uy_square = 0, w_sum = 0, w_square = 0;
    for (int p = 0; p < particles_; ++p) {
      const Vec3 w = model_->angular_velocity(p);
      for (int a = 0; a < 3; ++a) angular[3 * p + a] = w[a];
      const double uy = frame_velocities_->data()[3 * p + 1];
      const double wz = w.z() - model_->shear().rotation().z();
      uy_sum += uy;
      uy_square += uy * uy;
      w_sum += wz;
      w_square += wz * wz;
    }
    io::FrameData frame;
    frame.step = progress_.steps;
    frame.strain = progress_.strain;
    frame.image_strain = model_->shear().image_strain(progress_.strain);
    frame.shear_direction = shear_rate();
    frame.positions = state_->span();
    if (config_.output.velocities) {
      frame.velocities = frame_velocities_->span();
      frame.angular_velocities = angular;
    }
    frame.contacts_per_particle = contacts_per_particle();
    frame.gap_floor_uses = model_->counters().gap_floor_uses;
    frame.sigma2_uy = uy_square / particles_ - (uy_sum / particles_) * (uy_sum / particles_);
    frame.sigma2_omega = w_square / particles_ - (w_sum / particles_) * (w_sum / particles_);
    // Frame 0: the start state's stress with this frame's solve; later ones: the mean over the
    // steps since the previous frame.
    frame.stress = progress_.next_frame == 0
                       ? stress_frame(in_forward_shear_frame(model_->particle_stress(progress_.strain, state_->data()), shear_rate()))
                                             : stress_frame(progress_.stress_since_frame, progress_.strain_since_frame);
    std::fill(progress_.stress_since_frame.begin(), progress_.stress_since_frame.end(), 0.0);
    progress_.strain_since_frame = 0.0;
    std::vector<std::int64_t> pairs;
    std::vector<double> springs, slips, gaps;
    if (config_.output.contacts) {
      for (const auto& c : model_->contact_list(progress_.strain, state_->data())) {
        pairs.insert(pairs.end(), {c.i, c.j});
        springs.insert(springs.end(), {c.spring.x(), c.spring.y(), c.spring.z()});
        slips.insert(slips.end(), {c.surface_velocity.x(), c.surface_velocity.y(), c.surface_velocity.z()});
        gaps.push_back(c.gap);
      }
      frame.contact_pairs = pairs;
      frame.contact_springs = springs;
      frame.contact_surface_velocities = slips;
      frame.contact_gaps = gaps;
    }
    timed_output([&] { writer_->write_frame(frame); });
    progress_.frames = writer_->frames();
  }

  void write_checkpoint(double wall, double cpu, const char* name = "checkpoint.h5") {
    timed_output([&] { writer_->flush(); });
    io::Checkpoint c;
    c.meta = io::checkpoint_meta_json({config_.resolved, run_start(), progress_, detector_->to_json()}, wall, cpu,
                                          kVersion);
    c.positions.assign(state_->data(), state_->data() + state_->size());
    c.radii = radii_;
    c.model = model_->snapshot();
    c.integrator = integrator_->snapshot();
    timed_output([&] { io::write_checkpoint(path(name), c); });
    // What the checkpoint does not hold must not steer the next solves either.
    model_->forget_solver_history();
  }

  template <typename Work>
  void timed_output(Work&& work) {
    const model::ScopedSeconds timed(output_seconds_);
    work();
  }

  io::RunStart run_start() const {
    return {particles_, start_strain_, volume_fraction_, placement_radius_, overlap_sweeps_, initial_min_gap_};
  }


  nlohmann::json time_breakdown(double wall) const {
    return segment_time_breakdown(model_->times(), model_times_at_setup_, setup_seconds_, output_seconds_, wall);
  }

  nlohmann::json finish(double wall, double cpu, const nlohmann::json& breakdown) {
    const nlohmann::json summary = run_summary({config_, run_start(), progress_, *detector_, *integrator_, *model_,
                                                writer_->frames(), options_.threads, progress_.wall_before + wall,
                                                progress_.cpu_before + cpu, breakdown});
    io::write_json_atomically(path("summary.json"), summary);
    return summary;
  }

  const io::RunConfig& config_;
  RunOptions options_;
  double cpu_start_ = 0.0;  // process CPU seconds when this segment began
  std::string dir_;
  integrators::SundialsContext context_;
  std::optional<model::SuspensionModel> model_;
  std::optional<integrators::StateVector> state_, frame_velocities_;
  std::unique_ptr<integrators::Integrator> integrator_;
  std::unique_ptr<io::TrajectoryWriter> writer_;
  io::TrajectoryLayout layout_;
  std::optional<SteadyStateDetector> detector_;
  Progress progress_;
  int particles_ = 0;
  double volume_fraction_ = 0.0, placement_radius_ = 1.0, initial_min_gap_ = 0.0, start_strain_ = 0.0;
  std::vector<double> radii_;  // by particle (empty: all 1)
  int overlap_sweeps_ = 0;
  double setup_seconds_ = 0.0, output_seconds_ = 0.0;  // time_breakdown
  model::ModelTimes model_times_at_setup_;
};

}  // namespace

nlohmann::json run_simulation(const io::RunConfig& config, const RunOptions& options) {
  RunDriver driver(config, options);
  return driver.run();
}

}  // namespace lubdyn::simulation
