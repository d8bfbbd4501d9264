// H5MD 1.1 writer on the HDF5 C API (h5md.nongnu.org). Every time-dependent element is a
// group {step, time, value} with an unlimited first dimension; per-frame arrays are chunked
// one frame per chunk and deflate-compressed, scalars and the contact tables many rows per
// chunk, uncompressed (Series). The Lees–Edwards cell is written as a triclinic edge matrix per
// frame plus the offset γL as its own observable (as ESPResSo does). After each frame the
// file is flushed and the attribute /h5md/lubdyn_committed_frames updated: a reader of a
// file whose writer was killed trusts that count (the frame in flight may be incomplete).
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "hdf5_util.hpp"
#include "lubdyn/io/trajectory_writer.hpp"
#include "lubdyn/version.hpp"

namespace lubdyn::io {
namespace {

// /observables/NAME of σ_p and its parts, in FrameData::stress's order.
constexpr std::array<const char*, 5> kStressSeries = {"stress", "stress_einstein", "stress_hydrodynamic",
                                                      "stress_contact_normal", "stress_contact_tangential"};

using hdf5::check;
using hdf5::check_id;
using hdf5::Handle;

/// Tags that keep the create and reopen constructors apart ({} would match both).
struct Create {};
struct Reopen {};

/// A dataset of shape (frames, inner...) that grows by one frame per append.
class Series {
 public:
  Series() = default;
  Series(Create, hid_t parent, const char* name, hid_t type, std::vector<hsize_t> inner) : type_(type) {
    dims_ = {0};
    dims_.insert(dims_.end(), inner.begin(), inner.end());
    std::vector<hsize_t> max = dims_, chunk = dims_;
    max[0] = H5S_UNLIMITED;
    hsize_t row = 1;
    for (auto d : inner) row *= d;
    // Per-frame arrays (N × 3) get one frame per chunk, compressed: each chunk is written once.
    // Scalars and short table rows (contacts) many rows per chunk, uncompressed: a chunk then
    // takes its rows in place, one frame after another. Compressed, it was recompressed and
    // moved at every frame, and a SIGKILL during that left the rows of earlier, committed frames
    // unreadable ("inflate() failed"), so that --resume failed (Restart.*Sigkill* tests, ~1 run
    // in 12).
    const bool frame_per_chunk = row > 16;
    chunk[0] = frame_per_chunk ? 1 : 1024;
    Handle space(H5Screate_simple(static_cast<int>(dims_.size()), dims_.data(), max.data()));
    Handle plist(H5Pcreate(H5P_DATASET_CREATE));
    check(H5Pset_chunk(plist, static_cast<int>(chunk.size()), chunk.data()), "set_chunk");
    if (frame_per_chunk) {
      H5Pset_shuffle(plist);
      H5Pset_deflate(plist, 1);
    }
    dataset_ = Handle(check_id(H5Dcreate2(parent, name, type, space, H5P_DEFAULT, plist, H5P_DEFAULT), name));
  }
  /// Open an existing series and cut it to `keep` rows.
  Series(Reopen, hid_t parent, const char* name, hid_t type, std::int64_t keep) : type_(type) {
    dataset_ = Handle(check_id(H5Dopen2(parent, name, H5P_DEFAULT), std::string("open ") + name));
    Handle space(H5Dget_space(dataset_));
    dims_.assign(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)), 0);
    H5Sget_simple_extent_dims(space, dims_.data(), nullptr);
    if (static_cast<std::int64_t>(dims_[0]) < keep)
      throw std::runtime_error(std::string("trajectory: series ") + name + " has fewer frames than the checkpoint");
    dims_[0] = static_cast<hsize_t>(keep);
    check(H5Dset_extent(dataset_, dims_.data()), "set_extent");
  }
  hsize_t rows() const { return dims_.empty() ? 0 : dims_[0]; }
  /// Append `count` rows (one frame is one row).
  void append(const void* data, hsize_t count = 1) {
    if (count == 0) return;
    dims_[0] += count;
    check(H5Dset_extent(dataset_, dims_.data()), "set_extent");
    Handle file_space(H5Dget_space(dataset_));
    std::vector<hsize_t> start(dims_.size(), 0), block = dims_;
    start[0] = dims_[0] - count;
    block[0] = count;
    check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, block.data(), nullptr), "select");
    Handle memory_space(H5Screate_simple(static_cast<int>(block.size()), block.data(), nullptr));
    check(H5Dwrite(dataset_, type_, memory_space, file_space, H5P_DEFAULT, data), "write");
  }

 private:
  Handle dataset_;
  hid_t type_ = -1;
  std::vector<hsize_t> dims_;
};

/// An H5MD time-dependent element: group with step, time and value.
class TimeSeries {
 public:
  TimeSeries() = default;
  TimeSeries(Create c, hid_t parent, const char* name, hid_t type, std::vector<hsize_t> inner)
      : group_(hdf5::create_group(parent, name)),
        step_(c, group_, "step", H5T_NATIVE_INT64, {}),
        time_(c, group_, "time", H5T_NATIVE_DOUBLE, {}),
        value_(c, group_, "value", type, std::move(inner)) {}
  TimeSeries(Reopen r, hid_t parent, const char* name, hid_t type, std::int64_t keep)
      : group_(hdf5::open_group(parent, name)),
        step_(r, group_, "step", H5T_NATIVE_INT64, keep),
        time_(r, group_, "time", H5T_NATIVE_DOUBLE, keep),
        value_(r, group_, "value", type, keep) {}
  void append(std::int64_t step, double time, const void* value) {
    step_.append(&step);
    time_.append(&time);
    value_.append(value);
  }

 private:
  Handle group_;
  Series step_, time_, value_;
};

class H5mdWriter final : public TrajectoryWriter {
 public:
  /// keep_frames < 0: create a new file; otherwise reopen and cut to keep_frames.
  H5mdWriter(const std::string& path, const TrajectoryLayout& layout, std::int64_t keep_frames)
      : layout_(layout) {
    hdf5::quiet_errors();
    if (keep_frames < 0)
      create(path);
    else
      reopen(path, keep_frames);
  }

  void write_frame(const FrameData& f) override {
    const auto expected = static_cast<std::size_t>(3 * layout_.particles);
    if (f.positions.size() != expected) throw std::invalid_argument("frame: wrong number of positions");
    position_.append(f.step, f.strain, f.positions.data());
    if (layout_.velocities) {
      if (f.velocities.size() != expected || f.angular_velocities.size() != expected)
        throw std::invalid_argument("frame: velocities missing");
      velocity_.append(f.step, f.strain, f.velocities.data());
      angular_velocity_.append(f.step, f.strain, f.angular_velocities.data());
      sigma2_uy_.append(f.step, f.strain, &f.sigma2_uy);
      sigma2_omega_.append(f.step, f.strain, &f.sigma2_omega);
    }
    contacts_.append(f.step, f.strain, &f.contacts_per_particle);
    gap_floor_.append(f.step, f.strain, &f.gap_floor_uses);
    if (periodic()) {
      // Sheared cell: edge vectors as rows (L,0,0), (tilt,L,0), (0,0,L), the tilt being the
      // image shift γL mod L in [0, L) (docs/model.md §5); the offset observable keeps γL.
      // γ is the Lees–Edwards strain, which runs back after a shear reversal (§13).
      const double l = layout_.box_length;
      const double tilt = l * (f.image_strain - std::floor(f.image_strain));
      const std::array<double, 9> edges = {l, 0, 0, tilt, l, 0, 0, 0, l};
      edges_.append(f.step, f.strain, edges.data());
      const double offset = f.image_strain * l;
      offset_.append(f.step, f.strain, &offset);
      shear_direction_.append(f.step, f.strain, &f.shear_direction);
      for (std::size_t k = 0; k < kStressSeries.size(); ++k) stress_[k].append(f.step, f.strain, f.stress[k].data());
    }
    if (layout_.contacts) {
      const std::int64_t first = static_cast<std::int64_t>(contact_pair_.rows());
      const std::int64_t count = static_cast<std::int64_t>(f.contact_gaps.size());
      contact_first_.append(f.step, f.strain, &first);
      contact_count_.append(f.step, f.strain, &count);
      contact_pair_.append(f.contact_pairs.data(), static_cast<hsize_t>(count));
      contact_spring_.append(f.contact_springs.data(), static_cast<hsize_t>(count));
      contact_velocity_.append(f.contact_surface_velocities.data(), static_cast<hsize_t>(count));
      contact_gap_.append(f.contact_gaps.data(), static_cast<hsize_t>(count));
    }
    ++frames_;
    flush();
  }
  void flush() override {
    check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush");
    Handle h5md(hdf5::open_group(file_, "h5md"));
    hdf5::write_array_attribute<std::int64_t>(h5md, "lubdyn_committed_frames", {frames_});
    check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush");
  }
  std::int64_t frames() const override { return frames_; }

 private:
  bool periodic() const { return layout_.box_length > 0.0; }

  void create(const std::string& path) {
    file_ = Handle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    if (file_ < 0) throw std::runtime_error(path + ": cannot create HDF5 file (no write access, or another process "
                                                   "has it open: HDF5 locks the files it writes)");
    const hsize_t n = static_cast<hsize_t>(layout_.particles);
    {
      Handle h5md(hdf5::create_group(file_, "h5md"));
      hdf5::write_array_attribute<int>(h5md, "version", {1, 1});
      Handle author(hdf5::create_group(h5md, "author"));
      hdf5::write_string_attribute(author, "name", "lubdyn user");
      Handle creator(hdf5::create_group(h5md, "creator"));
      hdf5::write_string_attribute(creator, "name", "lubdyn");
      hdf5::write_string_attribute(creator, "version", std::string(kVersion) + " (revision " + revision() + ")");
    }
    Handle particles(hdf5::create_group(file_, "particles"));
    Handle all(hdf5::create_group(particles, "all"));
    {
      Handle box(hdf5::create_group(all, "box"));
      hdf5::write_array_attribute<int>(box, "dimension", {3});
      Handle type(H5Tcopy(H5T_C_S1));
      H5Tset_size(type, 9);
      const char boundary[3][9] = {"periodic", "periodic", "periodic"};
      const char none[3][9] = {"none", "none", "none"};
      const hsize_t three = 3;
      Handle space(H5Screate_simple(1, &three, nullptr));
      Handle attr(H5Acreate2(box, "boundary", type, space, H5P_DEFAULT, H5P_DEFAULT));
      check(H5Awrite(attr, type, periodic() ? boundary : none), "boundary");
      if (periodic()) edges_ = TimeSeries(Create{}, box, "edges", H5T_NATIVE_DOUBLE, {3, 3});
    }
    position_ = TimeSeries(Create{}, all, "position", H5T_NATIVE_DOUBLE, {n, 3});
    // H5MD's time-independent elements: the radii (docs/model.md §12) and, for two sizes, the
    // species (0 small, 1 large).
    hdf5::write_dataset<double>(all, "radius",
                                layout_.radii.empty() ? std::vector<double>(n, 1.0) : layout_.radii, {n});
    if (!layout_.species.empty()) hdf5::write_dataset<int>(all, "species", layout_.species, {n});
    if (layout_.velocities) {
      velocity_ = TimeSeries(Create{}, all, "velocity", H5T_NATIVE_DOUBLE, {n, 3});
      angular_velocity_ = TimeSeries(Create{}, all, "angular_velocity", H5T_NATIVE_DOUBLE, {n, 3});
    }
    Handle observables(hdf5::create_group(file_, "observables"));
    contacts_ = TimeSeries(Create{}, observables, "contacts_per_particle", H5T_NATIVE_DOUBLE, {});
    gap_floor_ = TimeSeries(Create{}, observables, "gap_floor_uses", H5T_NATIVE_INT64, {});
    if (layout_.velocities) {
      sigma2_uy_ = TimeSeries(Create{}, observables, "sigma2_Uy", H5T_NATIVE_DOUBLE, {});
      sigma2_omega_ = TimeSeries(Create{}, observables, "sigma2_Omega", H5T_NATIVE_DOUBLE, {});
    }
    if (periodic()) {
      offset_ = TimeSeries(Create{}, observables, "lees_edwards_offset", H5T_NATIVE_DOUBLE, {});
      shear_direction_ = TimeSeries(Create{}, observables, "shear_direction", H5T_NATIVE_DOUBLE, {});
    }
    if (periodic())
      for (std::size_t k = 0; k < kStressSeries.size(); ++k)
        stress_[k] = TimeSeries(Create{}, observables, kStressSeries[k], H5T_NATIVE_DOUBLE, {3, 3});
    if (layout_.contacts) {
      Handle contacts(hdf5::create_group(file_, "contacts"));
      contact_first_ = TimeSeries(Create{}, contacts, "first", H5T_NATIVE_INT64, {});
      contact_count_ = TimeSeries(Create{}, contacts, "count", H5T_NATIVE_INT64, {});
      contact_pair_ = Series(Create{}, contacts, "pair", H5T_NATIVE_INT64, {2});
      contact_spring_ = Series(Create{}, contacts, "spring", H5T_NATIVE_DOUBLE, {3});
      contact_velocity_ = Series(Create{}, contacts, "surface_velocity", H5T_NATIVE_DOUBLE, {3});
      contact_gap_ = Series(Create{}, contacts, "gap", H5T_NATIVE_DOUBLE, {});
    }
    Handle parameters(hdf5::create_group(file_, "parameters"));
    hdf5::write_string_attribute(parameters, "config_json", layout_.parameters.dump());
    flush();
  }

  void reopen(const std::string& path, std::int64_t keep) {
    file_ = Handle(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
    if (file_ < 0) throw std::runtime_error(path + ": cannot reopen the trajectory to resume (damaged, or another process "
                                                   "has it open: HDF5 locks the files it writes)");
    Handle all(hdf5::open_group(file_, "particles/all"));
    if (periodic()) {
      Handle box(hdf5::open_group(all, "box"));
      edges_ = TimeSeries(Reopen{}, box, "edges", H5T_NATIVE_DOUBLE, keep);
    }
    position_ = TimeSeries(Reopen{}, all, "position", H5T_NATIVE_DOUBLE, keep);
    if (layout_.velocities) {
      velocity_ = TimeSeries(Reopen{}, all, "velocity", H5T_NATIVE_DOUBLE, keep);
      angular_velocity_ = TimeSeries(Reopen{}, all, "angular_velocity", H5T_NATIVE_DOUBLE, keep);
    }
    Handle observables(hdf5::open_group(file_, "observables"));
    contacts_ = TimeSeries(Reopen{}, observables, "contacts_per_particle", H5T_NATIVE_DOUBLE, keep);
    gap_floor_ = TimeSeries(Reopen{}, observables, "gap_floor_uses", H5T_NATIVE_INT64, keep);
    if (layout_.velocities) {
      sigma2_uy_ = TimeSeries(Reopen{}, observables, "sigma2_Uy", H5T_NATIVE_DOUBLE, keep);
      sigma2_omega_ = TimeSeries(Reopen{}, observables, "sigma2_Omega", H5T_NATIVE_DOUBLE, keep);
    }
    if (periodic()) {
      offset_ = TimeSeries(Reopen{}, observables, "lees_edwards_offset", H5T_NATIVE_DOUBLE, keep);
      shear_direction_ = TimeSeries(Reopen{}, observables, "shear_direction", H5T_NATIVE_DOUBLE, keep);
    }
    if (periodic())
      for (std::size_t k = 0; k < kStressSeries.size(); ++k)
        stress_[k] = TimeSeries(Reopen{}, observables, kStressSeries[k], H5T_NATIVE_DOUBLE, keep);
    if (layout_.contacts) {
      Handle contacts(hdf5::open_group(file_, "contacts"));
      contact_first_ = TimeSeries(Reopen{}, contacts, "first", H5T_NATIVE_INT64, keep);
      contact_count_ = TimeSeries(Reopen{}, contacts, "count", H5T_NATIVE_INT64, keep);
      // Contact rows end where the first dropped frame's rows began.
      std::int64_t rows = 0;
      if (keep > 0) {
        const auto first = hdf5::read_dataset<std::int64_t>(contacts, "first/value");
        const auto count = hdf5::read_dataset<std::int64_t>(contacts, "count/value");
        rows = first[static_cast<std::size_t>(keep - 1)] + count[static_cast<std::size_t>(keep - 1)];
      }
      contact_pair_ = Series(Reopen{}, contacts, "pair", H5T_NATIVE_INT64, rows);
      contact_spring_ = Series(Reopen{}, contacts, "spring", H5T_NATIVE_DOUBLE, rows);
      contact_velocity_ = Series(Reopen{}, contacts, "surface_velocity", H5T_NATIVE_DOUBLE, rows);
      contact_gap_ = Series(Reopen{}, contacts, "gap", H5T_NATIVE_DOUBLE, rows);
    }
    frames_ = keep;
    flush();
  }

  TrajectoryLayout layout_;
  Handle file_;
  TimeSeries edges_, position_, velocity_, angular_velocity_, contacts_, gap_floor_, offset_, shear_direction_,
      sigma2_uy_, sigma2_omega_, contact_first_, contact_count_;
  std::array<TimeSeries, 5> stress_;
  Series contact_pair_, contact_spring_, contact_velocity_, contact_gap_;
  std::int64_t frames_ = 0;
};

}  // namespace

std::unique_ptr<TrajectoryWriter> create_h5md_writer(const std::string& path,
                                                     const TrajectoryLayout& layout) {
  return std::make_unique<H5mdWriter>(path, layout, -1);
}

std::unique_ptr<TrajectoryWriter> reopen_h5md_writer(const std::string& path,
                                                     const TrajectoryLayout& layout,
                                                     std::int64_t keep_frames) {
  return std::make_unique<H5mdWriter>(path, layout, keep_frames);
}

}  // namespace lubdyn::io
