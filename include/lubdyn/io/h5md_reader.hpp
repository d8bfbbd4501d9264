#pragma once
// Reading H5MD trajectories, lubdyn's or anyone's: only /particles/all/position/{time,value}
// (unwrapped positions, frames × N × 3) is required. Frames are read one at a time.
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace lubdyn::io {

class TrajectoryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ContactFrame {
  std::vector<std::int64_t> pairs;         // 2 per contact
  std::vector<double> surface_velocities;  // 3 per contact
  std::vector<double> gaps;
};

class H5mdReader {
 public:
  /// Throws TrajectoryError naming the file and the missing or malformed element.
  explicit H5mdReader(const std::string& path);
  ~H5mdReader();
  H5mdReader(const H5mdReader&) = delete;
  H5mdReader& operator=(const H5mdReader&) = delete;

  const std::string& path() const { return path_; }
  std::int64_t frames() const { return frames_; }
  int particles() const { return particles_; }
  const std::vector<double>& times() const { return times_; }

  /// Cubic box side, if the file has /particles/all/box/edges (fixed or per frame).
  std::optional<double> box_length() const { return box_length_; }
  /// Lees–Edwards strain of frame k: from the triclinic edges of that frame when they are a
  /// time series, otherwise the frame's time (reduced units: time = strain).
  double strain(std::int64_t k) const;

  void positions(std::int64_t k, std::vector<double>& out) const;
  bool has_velocities() const { return has_velocity_; }
  void velocities(std::int64_t k, std::vector<double>& out) const;
  bool has_angular_velocities() const { return has_angular_; }
  void angular_velocities(std::int64_t k, std::vector<double>& out) const;
  bool has_contacts() const { return has_contacts_; }
  /// /particles/all/radius and /particles/all/species (N each; empty when the file has none).
  const std::vector<double>& radii() const { return radii_; }
  const std::vector<int>& species() const { return species_; }
  ContactFrame contacts(std::int64_t k) const;
  /// A scalar /observables/NAME/value series, if present.
  std::optional<std::vector<double>> observable(const std::string& name) const;
  /// A 3×3 /observables/NAME/value series (frames × 9, row-major), if present.
  std::optional<std::vector<double>> observable_tensor(const std::string& name) const;
  /// /parameters@config_json (lubdyn files), if present.
  std::optional<std::string> config_json() const;
  /// contact.roughness of that config: nullopt without a config or without the key (a file
  /// not written by lubdyn); TrajectoryError when the config is there but is not JSON.
  std::optional<double> config_roughness() const;

 private:
  void read_frame(const char* dataset, std::int64_t k, std::vector<double>& out) const;

  std::string path_;
  std::int64_t file_ = -1;
  std::int64_t frames_ = 0;
  int particles_ = 0;
  std::vector<double> times_;
  std::optional<double> box_length_;
  std::vector<double> frame_strains_;  // from time-dependent edges
  bool has_velocity_ = false, has_angular_ = false, has_contacts_ = false;
  std::vector<double> radii_;
  std::vector<int> species_;
};

}  // namespace lubdyn::io
