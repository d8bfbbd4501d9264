#include "lubdyn/io/h5md_reader.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

#include "hdf5_util.hpp"

namespace lubdyn::io {

using hdf5::Handle;

H5mdReader::H5mdReader(const std::string& path) : path_(path) {
  hdf5::quiet_errors();
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw TrajectoryError(path + ": cannot open as HDF5 (missing, truncated or not HDF5)");
  file_ = file;
  const auto fail = [&](const std::string& what) { return TrajectoryError(path + ": " + what); };
  if (!hdf5::exists(file, "/particles/all/position/value") || !hdf5::exists(file, "/particles/all/position/time"))
    throw fail("not an H5MD trajectory: /particles/all/position/{time,value} missing");
  {
    Handle set(H5Dopen2(file, "/particles/all/position/value", H5P_DEFAULT));
    Handle space(H5Dget_space(set));
    hsize_t dims[3] = {0, 0, 0};
    if (H5Sget_simple_extent_ndims(space) != 3) throw fail("/particles/all/position/value must be frames × N × 3");
    H5Sget_simple_extent_dims(space, dims, nullptr);
    if (dims[2] != 3) throw fail("/particles/all/position/value must be frames × N × 3");
    frames_ = static_cast<std::int64_t>(dims[0]);
    particles_ = static_cast<int>(dims[1]);
  }
  try {
    times_ = hdf5::read_dataset<double>(file, "/particles/all/position/time");
  } catch (const std::exception&) {
    throw fail("/particles/all/position/time is not readable as numbers");
  }
  if (static_cast<std::int64_t>(times_.size()) < frames_) throw fail("position/time is shorter than position/value");
  // lubdyn writes a committed-frame count; a killed writer may leave one frame incomplete.
  if (H5Aexists_by_name(file, "/h5md", "lubdyn_committed_frames", H5P_DEFAULT) > 0) {
    Handle h5md(hdf5::open_group(file, "/h5md"));
    Handle attr(H5Aopen(h5md, "lubdyn_committed_frames", H5P_DEFAULT));
    std::int64_t committed = frames_;
    H5Aread(attr, H5T_NATIVE_INT64, &committed);
    frames_ = std::min(frames_, committed);
  }
  if (frames_ < 1) throw fail("the trajectory has no frames");
  times_.resize(static_cast<std::size_t>(frames_));

  if (hdf5::exists(file, "/particles/all/box/edges")) {
    const bool series = hdf5::exists(file, "/particles/all/box/edges/value");
    std::vector<hsize_t> shape;
    const auto edges = hdf5::read_dataset<double>(file, series ? "/particles/all/box/edges/value" : "/particles/all/box/edges", &shape);
    if (!series) {
      if (edges.size() == 3) box_length_ = edges[0];
      else if (edges.size() == 9) box_length_ = edges[0];
      else throw fail("/particles/all/box/edges has an unsupported shape");
    } else {
      if (shape.size() != 3 || shape[1] != 3 || shape[2] != 3 || static_cast<std::int64_t>(shape[0]) < frames_)
        throw fail("/particles/all/box/edges/value must be frames × 3 × 3");
      box_length_ = edges[0];
      for (std::int64_t k = 0; k < frames_; ++k)
        frame_strains_.push_back(edges[static_cast<std::size_t>(9 * k + 3)] / edges[static_cast<std::size_t>(9 * k + 4)]);
    }
  }
  has_velocity_ = hdf5::exists(file, "/particles/all/velocity/value");
  has_angular_ = hdf5::exists(file, "/particles/all/angular_velocity/value");
  has_contacts_ = hdf5::exists(file, "/contacts/first/value") && hdf5::exists(file, "/contacts/pair");
  // Fixed in time (docs/model.md §12); a file of another size is not this file's.
  if (hdf5::exists(file, "/particles/all/radius")) radii_ = hdf5::read_dataset<double>(file, "/particles/all/radius");
  if (hdf5::exists(file, "/particles/all/species")) species_ = hdf5::read_dataset<int>(file, "/particles/all/species");
  if ((!radii_.empty() && radii_.size() != static_cast<std::size_t>(particles_)) ||
      (!species_.empty() && species_.size() != static_cast<std::size_t>(particles_)))
    throw fail("/particles/all/radius or species does not have one entry per particle");
}

H5mdReader::~H5mdReader() {
  if (file_ >= 0) H5Fclose(static_cast<hid_t>(file_));
}

double H5mdReader::strain(std::int64_t k) const {
  if (!frame_strains_.empty()) return frame_strains_[static_cast<std::size_t>(k)];
  return times_[static_cast<std::size_t>(k)];
}

void H5mdReader::read_frame(const char* dataset, std::int64_t k, std::vector<double>& out) const {
  const hid_t file = static_cast<hid_t>(file_);
  Handle set(H5Dopen2(file, dataset, H5P_DEFAULT));
  if (set < 0) throw TrajectoryError(path_ + ": cannot open " + dataset);
  Handle space(H5Dget_space(set));
  hsize_t dims[3] = {0, 0, 0};
  if (H5Sget_simple_extent_ndims(space) != 3) throw TrajectoryError(path_ + ": " + dataset + " must be frames × N × 3");
  H5Sget_simple_extent_dims(space, dims, nullptr);
  if (static_cast<std::int64_t>(dims[0]) <= k || dims[1] != static_cast<hsize_t>(particles_) || dims[2] != 3)
    throw TrajectoryError(path_ + ": " + dataset + " has the wrong shape");
  const hsize_t start[3] = {static_cast<hsize_t>(k), 0, 0}, count[3] = {1, dims[1], 3};
  H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr);
  Handle memory(H5Screate_simple(3, count, nullptr));
  out.resize(3 * static_cast<std::size_t>(particles_));
  if (H5Dread(set, H5T_NATIVE_DOUBLE, memory, space, H5P_DEFAULT, out.data()) < 0)
    throw TrajectoryError(path_ + ": reading frame " + std::to_string(k) + " of " + dataset + " failed (truncated file?)");
}

void H5mdReader::positions(std::int64_t k, std::vector<double>& out) const {
  read_frame("/particles/all/position/value", k, out);
}
void H5mdReader::velocities(std::int64_t k, std::vector<double>& out) const {
  read_frame("/particles/all/velocity/value", k, out);
}
void H5mdReader::angular_velocities(std::int64_t k, std::vector<double>& out) const {
  read_frame("/particles/all/angular_velocity/value", k, out);
}

ContactFrame H5mdReader::contacts(std::int64_t k) const {
  const hid_t file = static_cast<hid_t>(file_);
  const auto first = hdf5::read_dataset<std::int64_t>(file, "/contacts/first/value");
  const auto count = hdf5::read_dataset<std::int64_t>(file, "/contacts/count/value");
  ContactFrame c;
  const auto rows = static_cast<hsize_t>(count.at(static_cast<std::size_t>(k)));
  if (rows == 0) return c;
  const auto offset = static_cast<hsize_t>(first.at(static_cast<std::size_t>(k)));
  auto slab = [&](const char* name, hsize_t width, auto& out, hid_t type) {
    Handle set(H5Dopen2(file, name, H5P_DEFAULT));
    Handle space(H5Dget_space(set));
    const int rank = H5Sget_simple_extent_ndims(space);
    const hsize_t start[2] = {offset, 0}, extent[2] = {rows, width};
    H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, extent, nullptr);
    Handle memory(H5Screate_simple(rank, extent, nullptr));
    out.resize(rows * width);
    if (H5Dread(set, type, memory, space, H5P_DEFAULT, out.data()) < 0)
      throw TrajectoryError(path_ + ": reading " + name + " failed");
  };
  slab("/contacts/pair", 2, c.pairs, H5T_NATIVE_INT64);
  slab("/contacts/surface_velocity", 3, c.surface_velocities, H5T_NATIVE_DOUBLE);
  slab("/contacts/gap", 1, c.gaps, H5T_NATIVE_DOUBLE);
  return c;
}

std::optional<std::vector<double>> H5mdReader::observable(const std::string& name) const {
  const std::string dataset = "/observables/" + name + "/value";
  if (!hdf5::exists(static_cast<hid_t>(file_), dataset)) return std::nullopt;
  auto v = hdf5::read_dataset<double>(static_cast<hid_t>(file_), dataset);
  if (static_cast<std::int64_t>(v.size()) > frames_) v.resize(static_cast<std::size_t>(frames_));
  return v;
}

std::optional<std::string> H5mdReader::config_json() const {
  const hid_t file = static_cast<hid_t>(file_);
  if (!hdf5::exists(file, "/parameters") || H5Aexists_by_name(file, "/parameters", "config_json", H5P_DEFAULT) <= 0)
    return std::nullopt;
  Handle group(hdf5::open_group(file, "/parameters"));
  return hdf5::read_string_attribute(group, "config_json");
}

std::optional<std::vector<double>> H5mdReader::observable_tensor(const std::string& name) const {
  const std::string dataset = "/observables/" + name + "/value";
  if (!hdf5::exists(static_cast<hid_t>(file_), dataset)) return std::nullopt;
  std::vector<hsize_t> shape;
  auto v = hdf5::read_dataset<double>(static_cast<hid_t>(file_), dataset, &shape);
  if (shape.size() != 3 || shape[1] != 3 || shape[2] != 3)
    throw TrajectoryError(path_ + ": " + dataset + " must be frames × 3 × 3");
  if (static_cast<std::int64_t>(v.size()) > 9 * frames_) v.resize(static_cast<std::size_t>(9 * frames_));
  return v;
}

std::optional<double> H5mdReader::config_roughness() const {
  const auto text = config_json();
  if (!text) return std::nullopt;
  nlohmann::json config;
  try {
    config = nlohmann::json::parse(*text);
  } catch (const nlohmann::json::exception& e) {
    throw TrajectoryError(path_ + ": /parameters@config_json is not valid JSON (" + e.what() + ")");
  }
  const auto contact = config.find("contact");
  if (contact == config.end() || !contact->is_object()) return std::nullopt;
  const auto roughness = contact->find("roughness");
  if (roughness == contact->end() || !roughness->is_number()) return std::nullopt;
  return roughness->get<double>();
}

}  // namespace lubdyn::io
