#pragma once
// Minimal H5MD files written directly with the HDF5 API — not by lubdyn — for the analysis
// tests: /particles/all/position/{time,value}, a fixed cubic box, optionally velocities.
#include <hdf5.h>

#include <algorithm>
#include <string>
#include <vector>

namespace lubdyn::testing {

struct SyntheticTrajectory {
  int particles = 0;
  double box = 20.0;
  double dt = 0.1;
  std::vector<double> positions;   // frames × N × 3
  std::vector<double> velocities;  // empty, or frames × N × 3
  std::vector<double> contacts_per_particle;  // empty, or one per frame (/observables)
  std::size_t frames() const { return positions.size() / (3 * static_cast<std::size_t>(particles)); }
};

inline void write_dataset(hid_t parent, const char* name, hid_t type, const void* data, std::vector<hsize_t> dims) {
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t set = H5Dcreate2(parent, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  H5Dclose(set);
  H5Sclose(space);
}

inline void write_synthetic_h5md(const std::string& path, const SyntheticTrajectory& t) {
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t link = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(link, 1);
  auto group = [&](const char* name) { return H5Gcreate2(file, name, link, H5P_DEFAULT, H5P_DEFAULT); };
  const hsize_t frames = t.frames(), n = static_cast<hsize_t>(t.particles);
  std::vector<double> time(frames);
  std::vector<long long> step(frames);
  for (hsize_t k = 0; k < frames; ++k) {
    time[k] = k * t.dt;
    step[k] = static_cast<long long>(k);
  }
  const hid_t h5md = group("/h5md");
  H5Gclose(h5md);
  const hid_t box = group("/particles/all/box");
  const double edges[3] = {t.box, t.box, t.box};
  write_dataset(box, "edges", H5T_NATIVE_DOUBLE, edges, {3});
  H5Gclose(box);
  const hid_t pos = group("/particles/all/position");
  write_dataset(pos, "value", H5T_NATIVE_DOUBLE, t.positions.data(), {frames, n, 3});
  write_dataset(pos, "time", H5T_NATIVE_DOUBLE, time.data(), {frames});
  write_dataset(pos, "step", H5T_NATIVE_LLONG, step.data(), {frames});
  H5Gclose(pos);
  if (!t.velocities.empty()) {
    const hid_t vel = group("/particles/all/velocity");
    write_dataset(vel, "value", H5T_NATIVE_DOUBLE, t.velocities.data(), {frames, n, 3});
    write_dataset(vel, "time", H5T_NATIVE_DOUBLE, time.data(), {frames});
    H5Gclose(vel);
  }
  if (!t.contacts_per_particle.empty()) {
    // One value per frame, or (to test the readers) a series of another length: its first times.
    const hsize_t values = t.contacts_per_particle.size(), stamps = std::min(values, frames);
    const hid_t nc = group("/observables/contacts_per_particle");
    write_dataset(nc, "value", H5T_NATIVE_DOUBLE, t.contacts_per_particle.data(), {values});
    write_dataset(nc, "time", H5T_NATIVE_DOUBLE, time.data(), {stamps});
    write_dataset(nc, "step", H5T_NATIVE_LLONG, step.data(), {stamps});
    H5Gclose(nc);
  }
  H5Pclose(link);
  H5Fclose(file);
}

}  // namespace lubdyn::testing
