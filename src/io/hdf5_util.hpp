#pragma once
// Small checked helpers over the HDF5 C API, shared by the trajectory writer, the checkpoint
// files and the trajectory reader (private to src/io).
#include <hdf5.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace lubdyn::io::hdf5 {

inline void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: " + what + " failed");
}
inline hid_t check_id(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error("HDF5: " + what + " failed");
  return id;
}

/// Closes any HDF5 identifier on scope exit.
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  ~Handle() { reset(); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept {
    std::swap(id_, o.id_);
    return *this;
  }
  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }
  void reset() {
    if (id_ < 0) return;
    switch (H5Iget_type(id_)) {
      case H5I_FILE: H5Fclose(id_); break;
      case H5I_GROUP: H5Gclose(id_); break;
      case H5I_DATASET: H5Dclose(id_); break;
      case H5I_DATASPACE: H5Sclose(id_); break;
      case H5I_DATATYPE: H5Tclose(id_); break;
      case H5I_ATTR: H5Aclose(id_); break;
      case H5I_GENPROP_LST: H5Pclose(id_); break;
      default: break;
    }
    id_ = -1;
  }

 private:
  hid_t id_ = -1;
};

/// Silence HDF5's automatic error printing (lubdyn reports its own errors).
inline void quiet_errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

inline Handle create_group(hid_t parent, const std::string& name) {
  return Handle(check_id(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create group " + name));
}
inline Handle open_group(hid_t parent, const std::string& name) {
  return Handle(check_id(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), "open group " + name));
}
inline bool exists(hid_t parent, const std::string& path) {
  // Walk the path one link at a time: H5Lexists on a path with a missing middle fails.
  std::string partial;
  std::size_t start = path[0] == '/' ? 1 : 0;
  if (start) partial = "/";
  while (start <= path.size()) {
    const std::size_t slash = path.find('/', start);
    const std::string part = path.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
    partial += (partial.empty() || partial == "/" ? "" : "/") + part;
    if (H5Lexists(parent, partial.c_str(), H5P_DEFAULT) <= 0) return false;
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return true;
}

inline void write_string_attribute(hid_t object, const std::string& name, const std::string& value) {
  Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type, std::max<std::size_t>(1, value.size()));
  H5Tset_strpad(type, H5T_STR_NULLTERM);
  Handle space(H5Screate(H5S_SCALAR));
  if (H5Aexists(object, name.c_str()) > 0) H5Adelete(object, name.c_str());
  Handle attr(check_id(H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), name));
  check(H5Awrite(attr, type, value.c_str()), "write attribute " + name);
}

inline std::string read_string_attribute(hid_t object, const std::string& name) {
  Handle attr(check_id(H5Aopen(object, name.c_str(), H5P_DEFAULT), "open attribute " + name));
  Handle type(H5Aget_type(attr));
  if (H5Tget_class(type) != H5T_STRING) throw std::runtime_error("HDF5: attribute " + name + " is not a string");
  if (H5Tis_variable_str(type) > 0) {
    char* value = nullptr;
    Handle memory(H5Tcopy(H5T_C_S1));
    H5Tset_size(memory, H5T_VARIABLE);
    check(H5Aread(attr, memory, &value), "read attribute " + name);
    std::string out = value ? value : "";
    H5free_memory(value);
    return out;
  }
  const std::size_t size = H5Tget_size(type);
  std::string out(size, '\0');
  Handle memory(H5Tcopy(H5T_C_S1));
  H5Tset_size(memory, size);
  check(H5Aread(attr, memory, out.data()), "read attribute " + name);
  out.resize(std::strlen(out.c_str()));
  return out;
}

template <typename T>
hid_t native_type();
template <>
inline hid_t native_type<double>() { return H5T_NATIVE_DOUBLE; }
template <>
inline hid_t native_type<std::int64_t>() { return H5T_NATIVE_INT64; }
template <>
inline hid_t native_type<int>() { return H5T_NATIVE_INT; }

template <typename T>
void write_array_attribute(hid_t object, const std::string& name, const std::vector<T>& v) {
  const hsize_t n = v.size();
  Handle space(H5Screate_simple(1, &n, nullptr));
  if (H5Aexists(object, name.c_str()) > 0) H5Adelete(object, name.c_str());
  Handle attr(check_id(H5Acreate2(object, name.c_str(), native_type<T>(), space, H5P_DEFAULT, H5P_DEFAULT), name));
  check(H5Awrite(attr, native_type<T>(), v.data()), "write attribute " + name);
}

/// A contiguous dataset of the given shape (row-major data).
template <typename T>
void write_dataset(hid_t parent, const std::string& name, const std::vector<T>& data,
                   std::vector<hsize_t> shape) {
  if (shape.empty()) shape = {data.size()};
  Handle space(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr));
  Handle set(check_id(H5Dcreate2(parent, name.c_str(), native_type<T>(), space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                      "create dataset " + name));
  if (!data.empty()) check(H5Dwrite(set, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), "write " + name);
}

/// Read a whole dataset; `shape` receives its dimensions.
template <typename T>
std::vector<T> read_dataset(hid_t parent, const std::string& name, std::vector<hsize_t>* shape = nullptr) {
  Handle set(check_id(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), "open dataset " + name));
  Handle space(H5Dget_space(set));
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  hsize_t total = 1;
  for (auto d : dims) total *= d;
  std::vector<T> out(total);
  if (total) check(H5Dread(set, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "read " + name);
  if (shape) *shape = dims;
  return out;
}

}  // namespace lubdyn::io::hdf5
