#pragma once
// Trajectory output behind one interface; the H5MD 1.1 writer is the implementation.
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace lubdyn::io {

struct FrameData {
  std::int64_t step = 0;
  double strain = 0.0;        // accumulated strain (the time)
  double image_strain = 0.0;  // Lees–Edwards strain γ: = strain unless the shear reversed
  double shear_direction = 1.0;  // sense of the shear over the steps before this frame (±1)
  std::span<const double> positions;           // unwrapped, 3N
  std::span<const double> velocities;          // 3N, or empty
  std::span<const double> angular_velocities;  // 3N, or empty
  double contacts_per_particle = 0.0;
  std::int64_t gap_floor_uses = 0;  // cumulative
  double sigma2_uy = 0.0;           // variance of U_y over particles
  double sigma2_omega = 0.0;        // variance of Ω_z − Ω∞_z over particles
  // σ_p (docs/model.md §11) row-major 3×3: the total, then Einstein, hydrodynamic, contact
  // normal and contact tangential parts; frame 0 the start state's, later frames the mean
  // over the steps since the previous frame (periodic boxes only); in the frame of forward
  // shear (physics::in_forward_shear_frame), so η_r = 1 + σ_xy after a reversal too.
  std::array<std::array<double, 9>, 5> stress{};
  // Contact list (written when TrajectoryLayout::contacts): pairs (i, j), spring ξ,
  // relative surface velocity ΔU_t at this frame, gap h.
  std::span<const std::int64_t> contact_pairs;  // 2 per contact
  std::span<const double> contact_springs;      // 3 per contact
  std::span<const double> contact_surface_velocities;  // 3 per contact
  std::span<const double> contact_gaps;         // 1 per contact
};

class TrajectoryWriter {
 public:
  virtual ~TrajectoryWriter() = default;
  virtual void write_frame(const FrameData& frame) = 0;
  /// Make everything written so far readable by another process.
  virtual void flush() = 0;
  virtual std::int64_t frames() const = 0;
};

struct TrajectoryLayout {
  int particles = 0;
  double box_length = 0.0;  // 0: unbounded
  bool velocities = true;
  bool contacts = false;
  nlohmann::json parameters;  // the resolved config, stored under /parameters
  std::vector<double> radii;  // /particles/all/radius (empty: all 1)
  std::vector<int> species;   // /particles/all/species (empty: not written)
};

/// Create (truncate) an H5MD 1.1 file: /h5md, /particles/all/{box, position, velocity,
/// angular_velocity, radius, species (when given)}, /observables, /parameters (and /contacts
/// when asked for). radius and species are fixed in time: plain datasets of N.
std::unique_ptr<TrajectoryWriter> create_h5md_writer(const std::string& path,
                                                     const TrajectoryLayout& layout);

/// Reopen a file written by create_h5md_writer and cut every series back to its first
/// `keep_frames` frames (resume from a checkpoint taken when that many were written).
std::unique_ptr<TrajectoryWriter> reopen_h5md_writer(const std::string& path,
                                                     const TrajectoryLayout& layout,
                                                     std::int64_t keep_frames);

}  // namespace lubdyn::io
