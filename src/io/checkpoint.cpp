#include "lubdyn/io/checkpoint.hpp"

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "hdf5_util.hpp"

namespace lubdyn::io {

namespace fs = std::filesystem;
using hdf5::Handle;

namespace {

constexpr int kFormatVersion = 1;

void write_file(const std::string& path, const Checkpoint& c) {
  Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  if (file < 0) throw CheckpointError(path + ": cannot create checkpoint file");
  Handle root(hdf5::open_group(file, "/"));
  hdf5::write_array_attribute<int>(root, "lubdyn_checkpoint_version", {kFormatVersion});
  hdf5::write_string_attribute(root, "meta_json", c.meta.dump());
  hdf5::write_dataset(file, "positions", c.positions, {});
  if (!c.radii.empty()) hdf5::write_dataset(file, "radii", c.radii, {});

  Handle model(hdf5::create_group(file, "model"));
  const auto& m = c.model;
  std::vector<std::int64_t> pairs;
  std::vector<double> springs;
  std::vector<std::int64_t> regimes;
  for (const auto& r : m.contacts) {
    pairs.insert(pairs.end(), {r.i, r.j});
    springs.insert(springs.end(), {r.spring.x(), r.spring.y(), r.spring.z()});
    regimes.push_back(r.regime);
  }
  const hsize_t contacts = m.contacts.size();
  hdf5::write_dataset(model, "contact_pairs", pairs, {contacts, 2});
  hdf5::write_dataset(model, "contact_springs", springs, {contacts, 3});
  hdf5::write_dataset(model, "contact_regimes", regimes, {contacts});
  const auto& k = m.counters;
  hdf5::write_dataset<std::int64_t>(model, "counters",
                                    {k.mobility_solves, k.gap_floor_uses, k.cg_iterations, k.contact_onsets,
                                     k.contact_losses, k.cutoff_crossings, k.solver_fallbacks,
                                     k.preconditioner_factorizations, k.spring_loss_restarts},
                                    {});
  hdf5::write_dataset(model, "neighbour_reference", m.neighbour_reference, {});
  hdf5::write_dataset<double>(model, "neighbour_reference_strain", {m.neighbour_reference_strain}, {});
  hdf5::write_dataset<std::int64_t>(model, "neighbour_builds", {m.neighbour_builds}, {});
  hdf5::write_dataset(model, "last_solution", m.last_solution, {});

  Handle integrator(hdf5::create_group(file, "integrator"));
  hdf5::write_string_attribute(integrator, "kind", c.integrator.kind);
  hdf5::write_dataset(integrator, "reals", c.integrator.reals, {});
  hdf5::write_dataset(integrator, "integers", c.integrator.integers, {});
  std::vector<double> flat;
  for (const auto& v : c.integrator.vectors) flat.insert(flat.end(), v.begin(), v.end());
  const hsize_t rows = c.integrator.vectors.size();
  const hsize_t columns = rows ? c.integrator.vectors.front().size() : 0;
  hdf5::write_dataset(integrator, "vectors", flat, {rows, columns});
  hdf5::check(H5Fflush(file, H5F_SCOPE_GLOBAL), "flush checkpoint");
}

}  // namespace

void write_checkpoint(const std::string& path, const Checkpoint& checkpoint) {
  hdf5::quiet_errors();
  const std::string temporary = path + ".tmp";
  try {
    write_file(temporary, checkpoint);
  } catch (const std::exception& e) {
    std::remove(temporary.c_str());
    throw CheckpointError(std::string("writing checkpoint failed (disk full?): ") + e.what());
  }
  // The new file replaces the old by one atomic rename, and the old one is kept as .prev by a
  // second name (a hard link, or a copy where links are refused), never moved away first: a
  // run killed anywhere in here leaves a whole checkpoint at `path`, the old one or the new.
  // (Moving the old file to .prev first left only .prev and .tmp to a run killed between
  // the two renames, and --resume then found no checkpoint.)
  std::error_code ec;
  if (fs::exists(path, ec)) {
    const std::string previous = path + ".prev", staged = previous + ".tmp";
    fs::remove(staged, ec);
    fs::create_hard_link(path, staged, ec);
    if (ec) {
      ec.clear();
      fs::copy_file(path, staged, fs::copy_options::overwrite_existing, ec);
    }
    if (!ec) fs::rename(staged, previous, ec);
    if (ec) throw CheckpointError(path + ": cannot keep the previous checkpoint: " + ec.message());
    // Test hook (tests/test_restart.cpp): die here, with the new checkpoint written but not
    // yet in place.
    if (const char* fault = std::getenv("LUBDYN_FAULT_INJECTION"); fault && std::string(fault) == "kill-replacing-checkpoint")
      std::raise(SIGKILL);
  }
  fs::rename(temporary, path, ec);
  if (ec) throw CheckpointError(path + ": cannot move the new checkpoint into place: " + ec.message());
}

Checkpoint read_checkpoint(const std::string& path) {
  hdf5::quiet_errors();
  if (!fs::is_regular_file(path)) throw CheckpointError(path + ": no checkpoint to resume from");
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (file < 0) throw CheckpointError(path + ": not a readable HDF5 checkpoint (truncated or corrupt?)");
  Checkpoint c;
  try {
    Handle root(hdf5::open_group(file, "/"));
    c.meta = nlohmann::json::parse(hdf5::read_string_attribute(root, "meta_json"));
    c.positions = hdf5::read_dataset<double>(file, "positions");
    if (hdf5::exists(file, "radii")) c.radii = hdf5::read_dataset<double>(file, "radii");
    for (double a : c.radii)
      if (!(a > 0.0) || !std::isfinite(a)) throw CheckpointError("a radius is not a positive number");
    if (!c.radii.empty() && 3 * c.radii.size() != c.positions.size())
      throw CheckpointError("radii for another particle count than the positions");
    Handle model(hdf5::open_group(file, "model"));
    std::vector<hsize_t> shape;
    const auto pairs = hdf5::read_dataset<std::int64_t>(model, "contact_pairs", &shape);
    const auto springs = hdf5::read_dataset<double>(model, "contact_springs");
    const auto regimes = hdf5::read_dataset<std::int64_t>(model, "contact_regimes");
    if (pairs.size() != 2 * regimes.size() || springs.size() != 3 * regimes.size())
      throw CheckpointError("contact datasets have inconsistent shapes");
    for (std::size_t k = 0; k < regimes.size(); ++k)
      c.model.contacts.push_back({static_cast<int>(pairs[2 * k]), static_cast<int>(pairs[2 * k + 1]),
                                  Vec3(springs[3 * k], springs[3 * k + 1], springs[3 * k + 2]),
                                  static_cast<int>(regimes[k])});
    const auto counters = hdf5::read_dataset<std::int64_t>(model, "counters");
    // 8 counters before spring_loss_restarts was added: such checkpoints still resume.
    if (counters.size() != 8 && counters.size() != 9) throw CheckpointError("model counters have the wrong size");
    c.model.counters = {counters[0], counters[1], counters[2], counters[3], counters[4],
                        counters[5], counters[6], counters[7], counters.size() > 8 ? counters[8] : 0};
    c.model.neighbour_reference = hdf5::read_dataset<double>(model, "neighbour_reference");
    c.model.neighbour_reference_strain = hdf5::read_dataset<double>(model, "neighbour_reference_strain").at(0);
    c.model.neighbour_builds = hdf5::read_dataset<std::int64_t>(model, "neighbour_builds").at(0);
    c.model.last_solution = hdf5::read_dataset<double>(model, "last_solution");

    Handle integrator(hdf5::open_group(file, "integrator"));
    c.integrator.kind = hdf5::read_string_attribute(integrator, "kind");
    c.integrator.reals = hdf5::read_dataset<double>(integrator, "reals");
    c.integrator.integers = hdf5::read_dataset<std::int64_t>(integrator, "integers");
    const auto flat = hdf5::read_dataset<double>(integrator, "vectors", &shape);
    if (shape.size() == 2)
      for (hsize_t r = 0; r < shape[0]; ++r)
        c.integrator.vectors.emplace_back(flat.begin() + static_cast<std::ptrdiff_t>(r * shape[1]),
                                          flat.begin() + static_cast<std::ptrdiff_t>((r + 1) * shape[1]));
  } catch (const CheckpointError& e) {
    throw CheckpointError(path + ": " + e.what());
  } catch (const std::exception& e) {
    throw CheckpointError(path + ": malformed checkpoint: " + e.what());
  }
  if (c.positions.size() != c.model.neighbour_reference.size())
    throw CheckpointError(path + ": positions and neighbour reference differ in size");
  return c;
}

}  // namespace lubdyn::io
