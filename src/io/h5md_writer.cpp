// H5MD 1.1 writer on the HDF5 C API (h5md.nongnu.org). Every time-dependent element is a
// group {step, time, value} with an unlimited first dimension, chunked one frame per chunk
// and deflate-compressed. The Lees–Edwards cell is written as a triclinic edge matrix per
// frame plus the offset γL as its own observable (as ESPResSo does).
#include <hdf5.h>

#include <array>
#include <stdexcept>
#include <vector>

#include "lubdyn/io/trajectory_writer.hpp"
#include "lubdyn/version.hpp"

namespace lubdyn::io {
namespace {

void check(herr_t status, const char* what) {
  if (status < 0) throw std::runtime_error(std::string("HDF5: ") + what + " failed");
}
hid_t check_id(hid_t id, const char* what) {
  if (id < 0) throw std::runtime_error(std::string("HDF5: ") + what + " failed");
  return id;
}

void write_string_attribute(hid_t object, const char* name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, std::max<std::size_t>(1, value.size()));
  H5Tset_strpad(type, H5T_STR_NULLTERM);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = check_id(H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT), name);
  check(H5Awrite(attr, type, value.c_str()), name);
  H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
}

template <typename T>
void write_array_attribute(hid_t object, const char* name, hid_t type, const std::vector<T>& v) {
  const hsize_t n = v.size();
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t attr = check_id(H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT), name);
  check(H5Awrite(attr, type, v.data()), name);
  H5Aclose(attr);
  H5Sclose(space);
}

hid_t create_group(hid_t parent, const char* name) {
  return check_id(H5Gcreate2(parent, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), name);
}

/// A dataset of shape (frames, inner...) that grows by one frame per append.
class Series {
 public:
  Series() = default;
  Series(hid_t parent, const char* name, hid_t type, std::vector<hsize_t> inner) : type_(type) {
    dims_ = {0};
    dims_.insert(dims_.end(), inner.begin(), inner.end());
    std::vector<hsize_t> max = dims_, chunk = dims_;
    max[0] = H5S_UNLIMITED;
    chunk[0] = inner.empty() ? 1024 : 1;  // scalars: many per chunk
    const hid_t space = H5Screate_simple(static_cast<int>(dims_.size()), dims_.data(), max.data());
    const hid_t plist = H5Pcreate(H5P_DATASET_CREATE);
    check(H5Pset_chunk(plist, static_cast<int>(chunk.size()), chunk.data()), "set_chunk");
    if (!inner.empty()) {
      H5Pset_shuffle(plist);
      H5Pset_deflate(plist, 1);
    }
    dataset_ = check_id(H5Dcreate2(parent, name, type, space, H5P_DEFAULT, plist, H5P_DEFAULT), name);
    H5Pclose(plist);
    H5Sclose(space);
  }
  void append(const void* data) {
    ++dims_[0];
    check(H5Dset_extent(dataset_, dims_.data()), "set_extent");
    const hid_t file_space = H5Dget_space(dataset_);
    std::vector<hsize_t> start(dims_.size(), 0), count = dims_;
    start[0] = dims_[0] - 1;
    count[0] = 1;
    check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr),
          "select");
    const hid_t memory_space = H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr);
    check(H5Dwrite(dataset_, type_, memory_space, file_space, H5P_DEFAULT, data), "write");
    H5Sclose(memory_space);
    H5Sclose(file_space);
  }
  void close() {
    if (dataset_ >= 0) H5Dclose(dataset_);
    dataset_ = -1;
  }

 private:
  hid_t dataset_ = -1;
  hid_t type_ = -1;
  std::vector<hsize_t> dims_;
};

/// An H5MD time-dependent element: group with step, time and value.
class TimeSeries {
 public:
  TimeSeries() = default;
  TimeSeries(hid_t parent, const char* name, hid_t type, std::vector<hsize_t> inner) {
    group_ = create_group(parent, name);
    step_ = Series(group_, "step", H5T_NATIVE_INT64, {});
    time_ = Series(group_, "time", H5T_NATIVE_DOUBLE, {});
    value_ = Series(group_, "value", type, std::move(inner));
  }
  void append(std::int64_t step, double time, const void* value) {
    step_.append(&step);
    time_.append(&time);
    value_.append(value);
  }
  void close() {
    step_.close();
    time_.close();
    value_.close();
    if (group_ >= 0) H5Gclose(group_);
    group_ = -1;
  }

 private:
  hid_t group_ = -1;
  Series step_, time_, value_;
};

class H5mdWriter final : public TrajectoryWriter {
 public:
  H5mdWriter(const std::string& path, const TrajectoryLayout& layout) : layout_(layout) {
    file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file_ < 0) throw std::runtime_error(path + ": cannot create HDF5 file");
    const hsize_t n = static_cast<hsize_t>(layout.particles);

    const hid_t h5md = create_group(file_, "h5md");
    write_array_attribute<int>(h5md, "version", H5T_NATIVE_INT, {1, 1});
    const hid_t author = create_group(h5md, "author");
    write_string_attribute(author, "name", "lubdyn user");
    H5Gclose(author);
    const hid_t creator = create_group(h5md, "creator");
    write_string_attribute(creator, "name", "lubdyn");
    write_string_attribute(creator, "version", kVersion);
    H5Gclose(creator);
    H5Gclose(h5md);

    const hid_t particles = create_group(file_, "particles");
    const hid_t all = create_group(particles, "all");
    const hid_t box = create_group(all, "box");
    write_array_attribute<int>(box, "dimension", H5T_NATIVE_INT, {3});
    const bool periodic = layout.box_length > 0.0;
    {
      const hid_t type = H5Tcopy(H5T_C_S1);
      H5Tset_size(type, 9);
      const char boundary[3][9] = {"periodic", "periodic", "periodic"};
      const char none[3][9] = {"none", "none", "none"};
      const hsize_t three = 3;
      const hid_t space = H5Screate_simple(1, &three, nullptr);
      const hid_t attr = H5Acreate2(box, "boundary", type, space, H5P_DEFAULT, H5P_DEFAULT);
      check(H5Awrite(attr, type, periodic ? boundary : none), "boundary");
      H5Aclose(attr);
      H5Sclose(space);
      H5Tclose(type);
    }
    if (periodic) edges_ = TimeSeries(box, "edges", H5T_NATIVE_DOUBLE, {3, 3});
    H5Gclose(box);
    position_ = TimeSeries(all, "position", H5T_NATIVE_DOUBLE, {n, 3});
    if (layout.velocities) {
      velocity_ = TimeSeries(all, "velocity", H5T_NATIVE_DOUBLE, {n, 3});
      angular_velocity_ = TimeSeries(all, "angular_velocity", H5T_NATIVE_DOUBLE, {n, 3});
    }
    H5Gclose(all);
    H5Gclose(particles);

    const hid_t observables = create_group(file_, "observables");
    contacts_ = TimeSeries(observables, "contacts_per_particle", H5T_NATIVE_DOUBLE, {});
    gap_floor_ = TimeSeries(observables, "gap_floor_uses", H5T_NATIVE_INT64, {});
    if (periodic) offset_ = TimeSeries(observables, "lees_edwards_offset", H5T_NATIVE_DOUBLE, {});
    H5Gclose(observables);

    const hid_t parameters = create_group(file_, "parameters");
    write_string_attribute(parameters, "config_json", layout.parameters.dump());
    H5Gclose(parameters);
    flush();
  }
  ~H5mdWriter() override {
    for (TimeSeries* s : {&edges_, &position_, &velocity_, &angular_velocity_, &contacts_, &gap_floor_, &offset_})
      s->close();
    if (file_ >= 0) H5Fclose(file_);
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
    }
    contacts_.append(f.step, f.strain, &f.contacts_per_particle);
    gap_floor_.append(f.step, f.strain, &f.gap_floor_uses);
    if (layout_.box_length > 0.0) {
      // Sheared cell: edge vectors as rows (L,0,0), (γL,L,0), (0,0,L); offset γL.
      const double l = layout_.box_length;
      const std::array<double, 9> edges = {l, 0, 0, f.strain * l, l, 0, 0, 0, l};
      edges_.append(f.step, f.strain, edges.data());
      const double offset = f.strain * l;
      offset_.append(f.step, f.strain, &offset);
    }
    ++frames_;
    flush();
  }
  void flush() override { check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush"); }
  std::int64_t frames() const override { return frames_; }

 private:
  TrajectoryLayout layout_;
  hid_t file_ = -1;
  TimeSeries edges_, position_, velocity_, angular_velocity_, contacts_, gap_floor_, offset_;
  std::int64_t frames_ = 0;
};

}  // namespace

std::unique_ptr<TrajectoryWriter> create_h5md_writer(const std::string& path,
                                                     const TrajectoryLayout& layout) {
  return std::make_unique<H5mdWriter>(path, layout);
}

}  // namespace lubdyn::io
