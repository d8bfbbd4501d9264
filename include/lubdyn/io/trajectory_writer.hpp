#pragma once
// Trajectory output behind one interface; the H5MD 1.1 writer is the implementation.
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

namespace lubdyn::io {

struct FrameData {
  std::int64_t step = 0;
  double strain = 0.0;
  std::span<const double> positions;           // unwrapped, 3N
  std::span<const double> velocities;          // 3N, or empty
  std::span<const double> angular_velocities;  // 3N, or empty
  double contacts_per_particle = 0.0;
  std::int64_t gap_floor_uses = 0;  // cumulative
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
  nlohmann::json parameters;  // the resolved config, stored under /parameters
};

/// Create (truncate) an H5MD 1.1 file: /h5md, /particles/all/{box, position, velocity,
/// angular_velocity}, /observables, /parameters.
std::unique_ptr<TrajectoryWriter> create_h5md_writer(const std::string& path,
                                                     const TrajectoryLayout& layout);

}  // namespace lubdyn::io
