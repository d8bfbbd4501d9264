// Checkpoint and restart through the CLI: a run killed (SIGKILL) or stopped (SIGTERM) and
// then continued with --resume gives the same frames as an uninterrupted run — bit for bit
// with AB4 on one thread, to the tolerance with CVODE; the H5MD layout read back with the
// HDF5 API; a resume with a changed config is refused; and two threads give the one-thread
// frames bit for bit.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sched.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <map>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"
#include "h5_helpers.hpp"
#include "lubdyn/io/run_checkpoint_meta.hpp"
#include "lubdyn/version.hpp"

extern char** environ;

namespace lubdyn {
namespace {

namespace fs = std::filesystem;

/// CHOLMOD by name (not the automatic choice): the signal tests' timing margins were measured
/// with it, and the near-contact CG has tests of its own below.
nlohmann::json config_for(const fs::path& out, const nlohmann::json& integrator) {
  return {{"particles", {{"volume_fraction", 0.3}, {"box_length", 11.2}, {"seed", 2}}},
          {"contact", {{"roughness", 0.002}, {"friction", 0.5}}},
          {"integrator", integrator},
          {"solver", {{"kind", "cholmod"}}},
          {"run", {{"warmup_strain", 0.1}, {"strain", 0.5}, {"sample_interval", 0.05}, {"checkpoint_interval", 0.1}}},
          {"output", {{"dir", out.string()}, {"contacts", true}}}};
}

using testing::read_all;

/// Each listed dataset of run `b`'s trajectory equals run `a`'s bit for bit.
void expect_same_datasets(const fs::path& a, const fs::path& b, std::initializer_list<const char*> sets) {
  for (const char* set : sets) {
    const auto x = read_all(a / "trajectory.h5", set);
    const auto y = read_all(b / "trajectory.h5", set);
    ASSERT_EQ(x.size(), y.size()) << set;
    EXPECT_TRUE(x == y) << set << " differs between " << a << " and " << b;
  }
}

nlohmann::json read_summary(const fs::path& run) {
  std::ifstream in(run / "summary.json");
  return nlohmann::json::parse(in);
}

/// config_for with AB4 at the paper's step and the near-contact CG at 1e-6.
nlohmann::json near_contact_config_for(const fs::path& out) {
  auto c = config_for(out, {{"kind", "ab4"}, {"dt", 2e-4}});
  c["solver"] = {{"kind", "cg"}, {"preconditioner", "near_contact"}, {"tolerance", 1e-6}};
  return c;
}

/// Start `lubdyn run --quiet config` in the background; its pid, or -1.
pid_t spawn_run(const fs::path& config) {
  const std::string exe = LUBDYN_EXECUTABLE;
  std::vector<std::string> args = {exe, "run", "--quiet", config.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid;
  return posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ) == 0 ? pid : -1;
}

/// Start lubdyn on `config`, wait until `trigger` exists, then send `sig`; returns the status,
/// or -1 (no start), -2 (finished before the trigger), -3 (finished before the signal). Only
/// for runs that go on for seconds after the trigger: the kill lands 150–170 ms after it.
int run_and_signal(const fs::path& config, const fs::path& trigger, int sig) {
  const pid_t pid = spawn_run(config);
  if (pid < 0) return -1;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  int status = 0;
  while (!fs::exists(trigger) && std::chrono::steady_clock::now() < give_up) {
    if (waitpid(pid, &status, WNOHANG) == pid) return -2;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(150));  // land somewhere mid-segment
  if (waitpid(pid, &status, WNOHANG) == pid) return -3;
  kill(pid, sig);
  waitpid(pid, &status, 0);
  return status;
}

/// Run lubdyn on `config` with LUBDYN_FAULT_INJECTION="kill@STEP", so that it dies by SIGKILL
/// before that step (run_driver.cpp): a kill at a known point mid-segment, for runs too short
/// for run_and_signal to hit; returns the status, or -1.
int run_killed_before_step(const fs::path& config, long step) {
  setenv("LUBDYN_FAULT_INJECTION", ("kill@" + std::to_string(step)).c_str(), 1);
  const pid_t pid = spawn_run(config);
  unsetenv("LUBDYN_FAULT_INJECTION");
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) != pid) return -1;
  return status;
}

class Restart : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    base_ = testing::scratch_directory("restart");
    testing::write_text(base_ / "u.json", config_for(base_ / "uninterrupted", {{"kind", "ab4"}, {"dt", 2e-4}}).dump());
    const auto r = testing::run_lubdyn("run --quiet " + (base_ / "u.json").string(), base_);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  static fs::path base_;
};
fs::path Restart::base_;

// What a SIGKILL mid-frame may leave: a chunk that takes rows frame after frame must take them
// in place, uncompressed, or rewriting it moves the rows of committed frames with it and a kill
// during the rewrite loses them (--resume then failed with "set_extent failed" in ~1 run of the
// Sigkill tests in 12); per-frame arrays, one chunk per frame written once, may be compressed.
// Checked on the trajectory of the suite's uninterrupted run (contacts output on): fails when
// the contact tables or the scalar series are deflated again.
TEST_F(Restart, RowsOfCommittedFramesAreNeverRewrittenCompressed) {
  const hid_t file = H5Fopen((base_ / "uninterrupted" / "trajectory.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const auto filters_and_rows_per_chunk = [file](const char* name) {
    const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
    EXPECT_GE(set, 0) << name;
    const hid_t plist = H5Dget_create_plist(set);
    hsize_t chunk[3] = {0, 0, 0};
    H5Pget_chunk(plist, 3, chunk);
    const int filters = H5Pget_nfilters(plist);
    H5Pclose(plist);
    H5Dclose(set);
    return std::pair<int, hsize_t>(filters, chunk[0]);
  };
  for (const char* many_rows : {"/contacts/pair", "/contacts/spring", "/contacts/surface_velocity", "/contacts/gap",
                                "/contacts/first/value", "/observables/contacts_per_particle/value",
                                "/particles/all/position/time", "/particles/all/box/edges/value"}) {
    const auto [filters, rows] = filters_and_rows_per_chunk(many_rows);
    EXPECT_GT(rows, 1u) << many_rows;
    EXPECT_EQ(filters, 0) << many_rows << ": a chunk of many rows must not be compressed";
  }
  const auto [filters, rows] = filters_and_rows_per_chunk("/particles/all/position/value");
  EXPECT_EQ(rows, 1u);  // one frame per chunk: compressed, and written once
  EXPECT_GT(filters, 0);
  H5Fclose(file);
}

TEST_F(Restart, SigkillThenResumeIsBitwiseIdentical) {
  const fs::path out = base_ / "killed";
  testing::write_text(base_ / "k.json", config_for(out, {{"kind", "ab4"}, {"dt", 2e-4}}).dump());
  const int status = run_and_signal(base_ / "k.json", out / "checkpoint.h5.prev", SIGKILL);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << status;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  // The killed trajectory is readable and holds its committed frames.
  EXPECT_FALSE(read_all(out / "trajectory.h5", "/particles/all/position/time").empty());
  const auto r = testing::run_lubdyn("run --quiet --resume " + (base_ / "k.json").string(), base_);
  ASSERT_EQ(r.status, 0) << r.err;
  expect_same_datasets(base_ / "uninterrupted", out,
                       {"/particles/all/position/value", "/particles/all/velocity/value",
                        "/particles/all/angular_velocity/value", "/observables/contacts_per_particle/value",
                        "/contacts/spring", "/particles/all/position/time", "/observables/stress/value",
                        "/observables/stress_contact_tangential/value"});
  const auto j1 = read_summary(base_ / "uninterrupted"), j2 = read_summary(out);
  EXPECT_EQ(j1.at("mobility_solves"), j2.at("mobility_solves"));
  EXPECT_EQ(j1.at("contacts_per_particle_mean"), j2.at("contacts_per_particle_mean"));
  EXPECT_EQ(j2.at("segments").get<int>(), 2);
  EXPECT_GT(j2.at("cpu_seconds").get<double>(), 0.0);  // both segments' CPU time
  // Both segments ran this binary: its revision once per segment.
  EXPECT_EQ(j2.at("segment_revisions"), nlohmann::json::array({revision(), revision()}));
}

// CPU seconds add up over segments as wall seconds do, so that a resumed run's summary counts
// all of them; a checkpoint written before lubdyn counted them leaves the total unknown (null
// from then on), not a silent undercount.
TEST(CheckpointMeta, CpuSecondsAddUpOverSegmentsOrStayUnknown) {
  io::RunCheckpointMeta m;
  m.config = {{"run", {{"strain", 1.0}}}};
  m.progress.wall_before = 10.0;
  m.progress.cpu_before = 7.0;
  const nlohmann::json j = io::checkpoint_meta_json(m, 4.0, 3.0, "test");
  EXPECT_DOUBLE_EQ(j.at("progress").at("cpu_seconds").get<double>(), 10.0);
  const io::RunCheckpointMeta back = io::read_checkpoint_meta(j, "c.h5");
  EXPECT_DOUBLE_EQ(back.progress.cpu_before, 10.0);
  // The revisions of the segments so far travel too; a checkpoint without them has "unknown" ones.
  EXPECT_EQ(back.progress.revisions_before, std::vector<std::string>{revision()});
  EXPECT_DOUBLE_EQ(back.progress.wall_before, 14.0);
  nlohmann::json old = j;
  old.at("progress").erase("cpu_seconds");
  const io::RunCheckpointMeta from_old = io::read_checkpoint_meta(old, "c.h5");
  EXPECT_TRUE(std::isnan(from_old.progress.cpu_before));
  old.at("progress").erase("segment_revisions");
  EXPECT_EQ(io::read_checkpoint_meta(old, "c.h5").progress.revisions_before, std::vector<std::string>{"unknown"});
  EXPECT_TRUE(io::checkpoint_meta_json(from_old, 1.0, 1.0, "test").at("progress").at("cpu_seconds").is_null());
}

// The near-contact CG reuses its preconditioner factor across steps; that factor is not in the
// checkpoint, so every checkpoint and every frame make the solver forget it. A run stopped at a checkpoint
// (here: it ends at strain 0.3, where the uninterrupted run writes a periodic checkpoint) and
// extended with --resume must then give the uninterrupted run's frames bit for bit.
TEST_F(Restart, NearContactCgRunExtendedByResumeIsBitwiseIdentical) {
  testing::write_text(base_ / "nc-whole.json", near_contact_config_for(base_ / "nc-whole").dump());
  ASSERT_EQ(testing::run_lubdyn("run --quiet " + (base_ / "nc-whole.json").string(), base_).status, 0);
  auto part = near_contact_config_for(base_ / "nc-part");
  part["run"]["strain"] = 0.2;  // + 0.1 warm-up: ends at the periodic checkpoint at 0.3
  testing::write_text(base_ / "nc-part.json", part.dump());
  ASSERT_EQ(testing::run_lubdyn("run --quiet " + (base_ / "nc-part.json").string(), base_).status, 0);
  part["run"]["strain"] = 0.5;
  testing::write_text(base_ / "nc-part.json", part.dump());
  const auto r = testing::run_lubdyn("run --quiet --resume " + (base_ / "nc-part.json").string(), base_);
  ASSERT_EQ(r.status, 0) << r.err;
  expect_same_datasets(base_ / "nc-whole", base_ / "nc-part",
                       {"/particles/all/position/value", "/particles/all/velocity/value",
                        "/particles/all/angular_velocity/value"});
  const auto j1 = read_summary(base_ / "nc-whole"), j2 = read_summary(base_ / "nc-part");
  EXPECT_EQ(j1.at("cg_iterations"), j2.at("cg_iterations"));
  EXPECT_EQ(j1.at("preconditioner_factorizations"), j2.at("preconditioner_factorizations"));
}

// The same from 256 particles, where A is numbered by slabs of the box
// (suspension_model.cpp): the numbering follows the neighbour list's reference positions,
// which the checkpoint holds, so the resumed run must number A, and round its sums, as the
// uninterrupted one did (it fails when the restored pattern keeps the particles' numbering
// instead: tried). ~267 particles (φ = 0.3, L = 15.5), subdomains of 100; short, since the
// test also runs under the sanitizers: the part run stops at the checkpoint at 0.04.
TEST_F(Restart, SlabNumberedRunExtendedByResumeIsBitwiseIdentical) {
  const auto config = [](const fs::path& out, double strain) {
    auto c = near_contact_config_for(out);
    c["particles"]["box_length"] = 15.5;
    c["solver"]["subdomain_size"] = 100;
    c["run"] = {{"warmup_strain", 0.02}, {"strain", strain}, {"sample_interval", 0.01}, {"checkpoint_interval", 0.02}};
    return c;
  };
  testing::write_text(base_ / "slab-whole.json", config(base_ / "slab-whole", 0.06).dump());
  ASSERT_EQ(testing::run_lubdyn("run --quiet " + (base_ / "slab-whole.json").string(), base_).status, 0);
  testing::write_text(base_ / "slab-part.json", config(base_ / "slab-part", 0.02).dump());
  ASSERT_EQ(testing::run_lubdyn("run --quiet " + (base_ / "slab-part.json").string(), base_).status, 0);
  testing::write_text(base_ / "slab-part.json", config(base_ / "slab-part", 0.06).dump());
  const auto r = testing::run_lubdyn("run --quiet --resume " + (base_ / "slab-part.json").string(), base_);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j1 = read_summary(base_ / "slab-whole"), j2 = read_summary(base_ / "slab-part");
  ASSERT_GE(j1.at("N").get<int>(), 256) << "below the slab numbering's threshold";
  expect_same_datasets(base_ / "slab-whole", base_ / "slab-part",
                       {"/particles/all/position/value", "/particles/all/velocity/value",
                        "/particles/all/angular_velocity/value", "/observables/stress/value"});
  EXPECT_EQ(j1.at("cg_iterations"), j2.at("cg_iterations"));
}

// The same after SIGKILL, with the near-contact CG, whose reused factor and extrapolated first
// guess are not checkpointed: the resumed run must forget them exactly where the
// uninterrupted one did. (It did not while a checkpoint recorded itself as still due: the
// resumed run then wrote, and forgot at, an extra checkpoint after its first step.) This run
// takes ~0.3 s, ~0.15 s of it after the second checkpoint, so a signal sent from outside
// 150–170 ms after that checkpoint came too late in 1 try in 5 (measured); it dies instead
// before step 1620 (strain 0.324: after the checkpoint and frame at 0.3, before the frame at
// 0.35 and the checkpoint at 0.4).
TEST_F(Restart, NearContactCgSigkillThenResumeIsBitwiseIdentical) {
  testing::write_text(base_ / "nck-whole.json", near_contact_config_for(base_ / "nck-whole").dump());
  ASSERT_EQ(testing::run_lubdyn("run --quiet " + (base_ / "nck-whole.json").string(), base_).status, 0);
  const fs::path out = base_ / "nck-killed";
  testing::write_text(base_ / "nck-killed.json", near_contact_config_for(out).dump());
  const int status = run_killed_before_step(base_ / "nck-killed.json", 1620);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << status;
  ASSERT_TRUE(fs::exists(out / "checkpoint.h5"));
  ASSERT_FALSE(fs::exists(out / "summary.json"));
  const auto r = testing::run_lubdyn("run --quiet --resume " + (base_ / "nck-killed.json").string(), base_);
  ASSERT_EQ(r.status, 0) << r.err;
  expect_same_datasets(base_ / "nck-whole", out, {"/particles/all/position/value", "/particles/all/velocity/value"});
  const auto j1 = read_summary(base_ / "nck-whole"), j2 = read_summary(out);
  EXPECT_EQ(j1.at("cg_iterations"), j2.at("cg_iterations"));
  EXPECT_EQ(j2.at("segments").get<int>(), 2);
}

// Killed while a checkpoint replaces the previous one (the new file written, not yet renamed
// into place; the LUBDYN_FAULT_INJECTION hook in io/checkpoint.cpp): the old checkpoint must
// still be there to resume from, and the resumed run must be the uninterrupted one. Fails when
// the old file is moved to .prev before the new one is renamed into place (then only .prev and
// .tmp are left: "no checkpoint to resume from"), a window that the SIGKILL tests above hit
// now and then.
TEST_F(Restart, KilledWhileReplacingTheCheckpointResumesFromTheOldOne) {
  const fs::path out = base_ / "kr-killed";
  testing::write_text(base_ / "kr.json", config_for(out, {{"kind", "ab4"}, {"dt", 2e-4}}).dump());
  setenv("LUBDYN_FAULT_INJECTION", "kill-replacing-checkpoint", 1);
  const auto killed = testing::run_lubdyn("run --quiet " + (base_ / "kr.json").string(), base_);
  unsetenv("LUBDYN_FAULT_INJECTION");
  ASSERT_NE(killed.status, 0);
  ASSERT_TRUE(fs::exists(out / "checkpoint.h5.tmp"));  // died where the hook is, before the rename
  const auto r = testing::run_lubdyn("run --quiet --resume " + (base_ / "kr.json").string(), base_);
  ASSERT_EQ(r.status, 0) << r.err;
  expect_same_datasets(base_ / "uninterrupted", out,
                       {"/particles/all/position/value", "/particles/all/velocity/value",
                        "/contacts/spring", "/particles/all/position/time"});
  EXPECT_EQ(read_summary(out).at("segments").get<int>(), 2);
}

/// Write `config` to `path` and run it on `threads` threads. The child runs without this
/// suite's OMP_THREAD_LIMIT=1, so that --threads 2 does start two threads.
void run_on_threads(const nlohmann::json& config, const fs::path& path, int threads) {
  testing::write_text(path, config.dump());
  std::string command = "env -u OMP_THREAD_LIMIT " LUBDYN_EXECUTABLE " run --quiet --threads ";
  command += std::to_string(threads) + " " + path.string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
}

// The near-contact CG splits its product, its vector updates and dot products and, with
// subdomains, its factorisations and triangular solves over the threads. A run on two threads
// must give the one-thread run's frames bit for bit: each factor and each sum is fixed by the
// partition and the fixed chunks of the dot products, never by the thread count
// (near_contact_preconditioner.hpp, team_sum.hpp; this test fails when the chunk sums are
// added in another order on two threads). Subdomains of 25 split these ~100 particles into
// several, summed additively, or, with subdomains of 8, swept multiplicatively (colour by
// colour, the subdomains of a colour over the threads: 13–15 subdomains in 2–5 colours over
// this run, measured, so that the sweep is shared, near_contact_preconditioner.cpp); 0 is
// the one-factor default.
TEST(Threads, NearContactCgOnTwoThreadsIsBitwiseIdenticalToOne) {
  const fs::path base = testing::scratch_directory("threads");
  const auto run_name = [](int subdomain_size, const std::string& schwarz, int threads) {
    std::string name = "s";  // built by appending: GCC 12 warns (-Wrestrict) on "s" + std::string
    name += std::to_string(subdomain_size);
    name += schwarz;
    name += "-t";
    name += std::to_string(threads);
    return name;
  };
  const std::pair<int, std::string> cases[] = {{25, "additive"}, {8, "multiplicative"}, {0, ""}};
  for (const auto& [subdomain_size, schwarz] : cases) {
    for (int threads : {1, 2}) {
      const std::string name = run_name(subdomain_size, schwarz, threads);
      auto c = near_contact_config_for(base / name);
      c["solver"]["subdomain_size"] = subdomain_size;
      if (!schwarz.empty()) c["solver"]["schwarz"] = schwarz;
      c["run"]["strain"] = 0.3;
      ASSERT_NO_FATAL_FAILURE(run_on_threads(c, base / (name + ".json"), threads));
    }
    const fs::path one = base / run_name(subdomain_size, schwarz, 1), two = base / run_name(subdomain_size, schwarz, 2);
    expect_same_datasets(one, two, {"/particles/all/position/value", "/particles/all/velocity/value",
                                    "/particles/all/angular_velocity/value", "/observables/stress/value"});
    const auto j1 = read_summary(one), j2 = read_summary(two);
    EXPECT_EQ(j1.at("cg_iterations"), j2.at("cg_iterations"));
    EXPECT_EQ(j2.at("threads").get<int>(), 2);
  }
}

// The same for the assembly, which is shared over the threads only from 256 particles
// (suspension_model.cpp): below that, as in the test above, both runs assemble pair by pair
// on one thread. Here ~267 particles (φ = 0.3, L = 15.5), so the two-thread run assembles
// by runs of A's rows, each row receiving its pairs' terms in the order the pair loop meets
// them (A's storage order; A numbered by slabs on both runs), and must give the one-thread
// pair loop's frames bit for bit (it fails when a thread adds the pairs from the other
// thread's rows after its own instead of before: the sums then round differently; tried).
/// Runs `c` (a near-contact config) on one and on two threads under `base` and compares them.
void expect_shared_assembly_bitwise(const fs::path& base, nlohmann::json c) {
  for (int threads : {1, 2}) {
    std::string name = "t";  // appended, as above: GCC 12 warns (-Wrestrict) on "t" + std::string
    name += std::to_string(threads);
    c["output"]["dir"] = (base / name).string();
    ASSERT_NO_FATAL_FAILURE(run_on_threads(c, base / (name + ".json"), threads));
  }
  const auto j1 = read_summary(base / "t1");
  ASSERT_GE(j1.at("N").get<int>(), 256) << "below the threaded assembly's threshold";
  expect_same_datasets(base / "t1", base / "t2", {"/particles/all/position/value", "/particles/all/velocity/value",
                                                  "/particles/all/angular_velocity/value", "/observables/stress/value"});
  EXPECT_EQ(j1.at("cg_iterations"), read_summary(base / "t2").at("cg_iterations"));
}

nlohmann::json shared_assembly_config(const fs::path& base, double box_length) {
  auto c = near_contact_config_for(base / "t1");
  c["particles"]["box_length"] = box_length;
  c["solver"]["subdomain_size"] = 100;
  // 300 steps: enough, since the sums differ from the first assembly on; the test also runs
  // under the sanitizers, ~5× slower.
  c["run"]["warmup_strain"] = 0.02;
  c["run"]["strain"] = 0.04;
  c["run"]["sample_interval"] = 0.01;
  return c;
}

TEST(Threads, SharedAssemblyOnTwoThreadsIsBitwiseIdenticalToOne) {
  const fs::path base = testing::scratch_directory("threads-assembly");
  expect_shared_assembly_bitwise(base, shared_assembly_config(base, 15.5));
}

// The same with unequal spheres (bidisperse 1 : 1.4, ~285 particles at φ = 0.3, L = 18):
// the pairs' radii enter every term the threads add (the ξ gaps, the blocks of the pair's
// radius order, the contact laws), so a thread that read another pair's radii, or the
// equal-sphere terms, would change the sums.
TEST(Threads, SharedAssemblyOfUnequalSpheresOnTwoThreadsIsBitwiseIdenticalToOne) {
  const fs::path base = testing::scratch_directory("threads-assembly-bidisperse");
  auto c = shared_assembly_config(base, 18.0);
  c["particles"]["radii"] = {{"distribution", "bidisperse"}, {"ratio", 1.4}, {"large_volume_share", 0.5}};
  expect_shared_assembly_bitwise(base, c);
}

// With OMP_PROC_BIND set, as cluster job scripts often set it, the run that lubdyn re-executes
// with OMP_THREAD_LIMIT (cli/thread_environment.cpp) must still give its two threads two
// CPUs. It inherited the first place's CPU alone from the process before the exec and ran
// both threads there, 1.7× slower; this fails then (both threads report the same affinity).
TEST(Threads, BoundThreadsOfTheReexecutedRunGetTwoCpus) {
  cpu_set_t allowed;
  if (sched_getaffinity(0, sizeof allowed, &allowed) != 0 || CPU_COUNT(&allowed) < 2) GTEST_SKIP() << "needs two CPUs";
  const fs::path base = testing::scratch_directory("threads-bind");
  auto c = config_for(base / "run", {{"kind", "ab4"}, {"dt", 2e-4}});
  c["run"] = {{"strain", 0.002}, {"sample_interval", 0.002}};
  testing::write_text(base / "run.json", c.dump());
  // Both streams: libgomp prints the affinities on stderr, LLVM's libomp on stdout.
  const fs::path output = base / "output.txt";
  const std::string command = "env -u OMP_THREAD_LIMIT OMP_PROC_BIND=true OMP_PLACES=threads OMP_DISPLAY_AFFINITY=true "
                              "'OMP_AFFINITY_FORMAT=lubdyn-thread %n cpus %A' " LUBDYN_EXECUTABLE " run --quiet --threads 2 " +
                              (base / "run.json").string() + " > " + output.string() + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(output);
  std::map<int, std::string> cpus_of_thread;
  for (std::string line; std::getline(in, line);) {
    int thread = -1;
    char cpus[64] = {};
    if (std::sscanf(line.c_str(), "lubdyn-thread %d cpus %63s", &thread, cpus) == 2) cpus_of_thread[thread] = cpus;
  }
  ASSERT_EQ(cpus_of_thread.size(), 2u) << "OMP_DISPLAY_AFFINITY reported no two-thread team";
  EXPECT_NE(cpus_of_thread[0], cpus_of_thread[1]);
}

TEST_F(Restart, SigtermWritesCheckpointAndExitsNonZero) {
  const fs::path out = base_ / "terminated";
  testing::write_text(base_ / "t.json", config_for(out, {{"kind", "ab4"}, {"dt", 2e-4}}).dump());
  const int status = run_and_signal(base_ / "t.json", out / "checkpoint.h5", SIGTERM);
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  const auto r = testing::run_lubdyn("run --quiet --resume " + (base_ / "t.json").string(), base_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(read_all(base_ / "uninterrupted" / "trajectory.h5", "/particles/all/position/value") ==
              read_all(out / "trajectory.h5", "/particles/all/position/value"));
}

// CVODE's history is not in the checkpoint: the resumed run restarts the method, so the
// frames agree to the integration error, not bit for bit. That error is measured here as the
// difference between uninterrupted runs at rtol 1e-8 (the default) and 1e-9; the resumed run
// must stay within 3 times it.
TEST_F(Restart, CvodeResumeAgreesWithinTolerance) {
  const nlohmann::json cvode = {{"kind", "cvode"}}, tighter = {{"kind", "cvode"}, {"rtol", 1e-9}};
  testing::write_text(base_ / "cu.json", config_for(base_ / "cvode_u", cvode).dump());
  ASSERT_EQ(testing::run_lubdyn("run --quiet " + (base_ / "cu.json").string(), base_).status, 0);
  testing::write_text(base_ / "c9.json", config_for(base_ / "cvode_9", tighter).dump());
  ASSERT_EQ(testing::run_lubdyn("run --quiet " + (base_ / "c9.json").string(), base_).status, 0);
  const fs::path out = base_ / "cvode_k";
  testing::write_text(base_ / "ck.json", config_for(out, cvode).dump());
  const int status = run_and_signal(base_ / "ck.json", out / "checkpoint.h5.prev", SIGKILL);
  ASSERT_TRUE(WIFSIGNALED(status)) << status;
  ASSERT_EQ(testing::run_lubdyn("run --quiet --resume " + (base_ / "ck.json").string(), base_).status, 0);
  const auto a = read_all(base_ / "cvode_u" / "trajectory.h5", "/particles/all/position/value");
  const auto b = read_all(out / "trajectory.h5", "/particles/all/position/value");
  const auto c = read_all(base_ / "cvode_9" / "trajectory.h5", "/particles/all/position/value");
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), c.size());
  double resumed = 0, integration = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    resumed = std::max(resumed, std::abs(a[k] - b[k]));
    integration = std::max(integration, std::abs(a[k] - c[k]));
  }
  EXPECT_GT(resumed, 0.0);  // not bitwise: the method restarted
  EXPECT_LT(resumed, 3.0 * integration + 1e-9) << "integration error " << integration;
}

TEST_F(Restart, ResumeWithChangedConfigOrWithoutCheckpointIsRefused) {
  auto changed = config_for(base_ / "uninterrupted", {{"kind", "ab4"}, {"dt", 2e-4}});
  changed["contact"]["friction"] = 0.4;
  testing::write_text(base_ / "changed.json", changed.dump());
  const auto r = testing::run_lubdyn("run --quiet --resume " + (base_ / "changed.json").string(), base_);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("different config"), std::string::npos) << r.err;
  testing::write_text(base_ / "none.json", config_for(base_ / "nothing_here", {{"kind", "ab4"}, {"dt", 2e-4}}).dump());
  const auto n = testing::run_lubdyn("run --quiet --resume " + (base_ / "none.json").string(), base_);
  EXPECT_NE(n.status, 0);
  EXPECT_NE(n.err.find("no checkpoint to resume from"), std::string::npos) << n.err;
}

// The box's edge matrix carries the Lees–Edwards tilt γL mod L (the image shift, in [0, L)),
// not γL: at strain 1.25 the tilt is 0.25 L, while the offset observable keeps γL.
TEST_F(Restart, BoxTiltIsTheImageShiftModuloTheBox) {
  auto c = config_for(base_ / "tilted", {{"kind", "ab4"}, {"dt", 2e-4}});
  c["solver"] = {{"kind", "auto"}};
  c["run"] = {{"warmup_strain", 0}, {"strain", 1.25}, {"sample_interval", 0.25}, {"checkpoint_interval", 2}};
  testing::write_text(base_ / "tilted.json", c.dump());
  ASSERT_EQ(testing::run_lubdyn("run --quiet " + (base_ / "tilted.json").string(), base_).status, 0);
  const auto edges = read_all(base_ / "tilted" / "trajectory.h5", "/particles/all/box/edges/value");
  const auto offset = read_all(base_ / "tilted" / "trajectory.h5", "/observables/lees_edwards_offset/value");
  ASSERT_EQ(edges.size(), 6u * 9u);
  const double l = 11.2;
  for (std::size_t k = 0; k < 6; ++k) {
    const double strain = 0.25 * static_cast<double>(k);
    EXPECT_NEAR(edges[9 * k + 3], l * (strain - std::floor(strain)), 1e-9) << "frame " << k;
    EXPECT_NEAR(offset[k], l * strain, 1e-9) << "frame " << k;
  }
}

// The H5MD 1.1 layout, read back with the HDF5 API.
TEST_F(Restart, H5mdLayout) {
  const fs::path file = base_ / "uninterrupted" / "trajectory.h5";
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  int version[2] = {0, 0};
  const hid_t h5md = H5Gopen2(f, "/h5md", H5P_DEFAULT);
  const hid_t attr = H5Aopen(h5md, "version", H5P_DEFAULT);
  H5Aread(attr, H5T_NATIVE_INT, version);
  EXPECT_EQ(version[0], 1);
  EXPECT_EQ(version[1], 1);
  EXPECT_GT(H5Lexists(h5md, "creator", H5P_DEFAULT), 0);
  EXPECT_GT(H5Aexists(h5md, "lubdyn_committed_frames"), 0);
  H5Aclose(attr);
  H5Gclose(h5md);
  for (const char* path : {"/particles/all/box/edges/value", "/particles/all/position/step",
                           "/particles/all/position/time", "/particles/all/position/value",
                           "/particles/all/velocity/value", "/particles/all/angular_velocity/value",
                           "/observables/contacts_per_particle/value", "/observables/gap_floor_uses/value",
                           "/observables/sigma2_Uy/value", "/observables/sigma2_Omega/value",
                           "/observables/lees_edwards_offset/value", "/contacts/pair", "/contacts/spring"})
    EXPECT_GT(H5Lexists(f, path, H5P_DEFAULT) > 0 || H5Oexists_by_name(f, path, H5P_DEFAULT) > 0, 0) << path;
  const hid_t d = H5Dopen2(f, "/particles/all/position/value", H5P_DEFAULT);
  const hid_t s = H5Dget_space(d);
  hsize_t dims[3];
  ASSERT_EQ(H5Sget_simple_extent_ndims(s), 3);
  H5Sget_simple_extent_dims(s, dims, nullptr);
  EXPECT_EQ(dims[0], 11u);  // production strain 0.5 sampled every 0.05, both ends
  EXPECT_EQ(dims[2], 3u);
  const hid_t b = H5Gopen2(f, "/particles/all/box", H5P_DEFAULT);
  EXPECT_GT(H5Aexists(b, "boundary"), 0);
  EXPECT_GT(H5Aexists(b, "dimension"), 0);
  const hid_t p = H5Gopen2(f, "/parameters", H5P_DEFAULT);
  EXPECT_GT(H5Aexists(p, "config_json"), 0);
  H5Gclose(p);
  H5Gclose(b);
  H5Sclose(s);
  H5Dclose(d);
  H5Fclose(f);
  const auto times = read_all(file, "/particles/all/position/time");
  EXPECT_NEAR(times.front(), 0.1, 1e-12);  // first frame at the end of the warm-up
  EXPECT_NEAR(times.back(), 0.6, 1e-12);
}

}  // namespace
}  // namespace lubdyn
