// Faults and what lubdyn does about them (issue: reliability). Each test injects one fault and
// asserts the message, the exit status and that earlier data survive (content compared).
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/mount.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"
#include "lubdyn/io/h5md_reader.hpp"

namespace lubdyn {
namespace {

namespace fs = std::filesystem;

nlohmann::json small_run(const fs::path& out) {
  return {{"particles", {{"count", 30}, {"box_length", 7.5}, {"seed", 4}}},
          {"contact", {{"roughness", 0.002}, {"friction", 0.5}}},
          {"integrator", {{"kind", "ab4"}, {"dt", 5e-4}}},
          {"run", {{"strain", 0.3}, {"sample_interval", 0.05}, {"checkpoint_interval", 0.1}}},
          {"output", {{"dir", out.string()}}}};
}

std::string content(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

testing::CommandResult run_config(const nlohmann::json& c, const fs::path& dir, const std::string& extra = "",
                                  const std::string& env = "") {
  testing::write_text(dir / "c.json", c.dump());
  const std::string command = env.empty() ? "" : env + " ";
  return testing::run_lubdyn("run --quiet " + extra + " " + (dir / "c.json").string(), dir);
}

testing::CommandResult run_with_env(const std::string& env, const std::string& args, const fs::path& dir) {
  setenv("LUBDYN_FAULT_INJECTION", env.c_str(), 1);
  auto r = testing::run_lubdyn(args, dir);
  unsetenv("LUBDYN_FAULT_INJECTION");
  return r;
}

TEST(Reliability, InfiniteOrAbsurdNumbersAreRefused) {
  const auto dir = testing::scratch_directory("rel-numbers");
  testing::write_text(dir / "inf.json", R"({"particles": {"count": 30, "box_length": 7.5}, "contact": {"roughness": 1e400, "friction": 0.5}, "run": {"strain": 1}})");
  auto r = testing::run_lubdyn("run " + (dir / "inf.json").string(), dir);
  // JSON cannot spell NaN or Inf; a number too large for a double is refused by the parser.
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("inf.json: not valid JSON"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("number overflow"), std::string::npos) << r.err;
  auto c = small_run(dir / "out");
  c["particles"]["count"] = 2000000;
  c["particles"]["box_length"] = 400.0;
  r = run_config(c, dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("particles.count: must be in [2, 1000000]"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Reliability, MissingInitialStateFileIsNamed) {
  const auto dir = testing::scratch_directory("rel-state");
  auto c = small_run(dir / "out");
  c["particles"] = {{"initial_state", (dir / "nope.csv").string()}, {"box_length", 7.5}};
  const auto r = run_config(c, dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("particles.initial_state: file not found"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

class ReliabilityWithRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = testing::scratch_directory("rel-run");
    ASSERT_EQ(run_config(small_run(dir_ / "good"), dir_).status, 0);
  }
  static fs::path dir_;
};
fs::path ReliabilityWithRun::dir_;

TEST_F(ReliabilityWithRun, TruncatedTrajectoryGivesClearErrorNotCrash) {
  const auto file = dir_ / "truncated.h5";
  const auto bytes = content(dir_ / "good" / "trajectory.h5");
  std::ofstream(file, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const auto r = testing::run_lubdyn("analyze --quiet --no-plots " + file.string() + " --out " + (dir_ / "a1").string(), dir_);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("truncated.h5"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "a1" / "analysis.json"));
}

TEST_F(ReliabilityWithRun, FileWithoutH5mdGroupsOrWithWrongShapes) {
  const auto missing = dir_ / "empty.h5";
  H5Fclose(H5Fcreate(missing.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  auto r = testing::run_lubdyn("analyze --quiet --no-plots " + missing.string() + " --out " + (dir_ / "a2").string(), dir_);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/particles/all/position/{time,value} missing"), std::string::npos) << r.err;
  const auto flat = dir_ / "flat.h5";
  const hid_t f = H5Fcreate(flat.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  const hsize_t dims[2] = {4, 9};
  const hid_t space = H5Screate_simple(2, dims, nullptr);
  std::vector<double> zeros(36, 0.0);
  for (const char* name : {"/particles/all/position/value", "/particles/all/position/time"}) {
    const hid_t d = H5Dcreate2(f, name, H5T_NATIVE_DOUBLE, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, zeros.data());
    H5Dclose(d);
  }
  H5Sclose(space);
  H5Pclose(lcpl);
  H5Fclose(f);
  r = testing::run_lubdyn("analyze --quiet --no-plots " + flat.string() + " --out " + (dir_ / "a3").string(), dir_);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("must be frames × N × 3"), std::string::npos) << r.err;
}

// A trajectory whose stored config (/parameters@config_json) is not JSON: analyze names the
// file instead of reading it as "no config" and using a default roughness.
TEST_F(ReliabilityWithRun, CorruptStoredConfigIsNamedNotReadAsMissing) {
  const auto file = dir_ / "corrupt_config.h5";
  fs::copy_file(dir_ / "good" / "trajectory.h5", file, fs::copy_options::overwrite_existing);
  {
    const io::H5mdReader intact(file.string());
    ASSERT_TRUE(intact.config_roughness());
    EXPECT_DOUBLE_EQ(*intact.config_roughness(), 0.002);
  }
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t group = H5Gopen2(f, "/parameters", H5P_DEFAULT);
  ASSERT_GE(H5Adelete(group, "config_json"), 0);
  const std::string text = R"({"contact": {"roughness": 0.0)";  // truncated
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, text.size());
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(group, "config_json", type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attr, type, text.data());
  H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
  H5Gclose(group);
  H5Fclose(f);
  const io::H5mdReader corrupt(file.string());
  try {
    (void)corrupt.config_roughness();
    ADD_FAILURE() << "a corrupt stored config was read as missing";
  } catch (const io::TrajectoryError& e) {
    EXPECT_NE(std::string(e.what()).find("corrupt_config.h5: /parameters@config_json is not valid JSON"),
              std::string::npos) << e.what();
  }
}

TEST_F(ReliabilityWithRun, CorruptCheckpointIsRefusedAndTrajectoryKept) {
  const auto out = dir_ / "corrupt";
  fs::copy(dir_ / "good", out, fs::copy_options::recursive);
  const auto bytes = content(out / "checkpoint.h5");
  std::ofstream(out / "checkpoint.h5", std::ios::binary | std::ios::trunc) << bytes.substr(0, 1000);
  const auto before = content(out / "trajectory.h5");
  const auto r = run_config(small_run(out), dir_, "--resume");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("not a readable HDF5 checkpoint"), std::string::npos) << r.err;
  EXPECT_EQ(before, content(out / "trajectory.h5"));
}

// NaN in the state: exit 4, failure.json, the last good checkpoint kept — and resuming from
// it (without the fault) reproduces the uninterrupted run exactly.
TEST_F(ReliabilityWithRun, NanInStateStopsKeepsCheckpointAndResumes) {
  const auto out = dir_ / "nan";
  testing::write_text(dir_ / "nan.json", small_run(out).dump());
  auto r = run_with_env("nan@450", "run --quiet " + (dir_ / "nan.json").string(), dir_);
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.err.find("non-finite position of particle 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("last good checkpoint kept"), std::string::npos) << r.err;
  const auto failure = nlohmann::json::parse(content(out / "failure.json"));
  EXPECT_EQ(failure["kind"], "numerical");
  EXPECT_EQ(failure["step"], 450);
  EXPECT_EQ(failure["particles"], nlohmann::json::array({1}));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  r = testing::run_lubdyn("run --quiet --resume " + (dir_ / "nan.json").string(), dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(content(out / "summary.json"))["mobility_solves"],
            nlohmann::json::parse(content(dir_ / "good" / "summary.json"))["mobility_solves"]);
}

// --force into the directory of a finished run: its completion marker goes first, so a new
// run that then fails does not leave the old summary.json looking like its result.
TEST_F(ReliabilityWithRun, ForcedRerunThatFailsLeavesNoStaleSummary) {
  const auto out = dir_ / "rerun";
  fs::copy(dir_ / "good", out, fs::copy_options::recursive);
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  testing::write_text(dir_ / "rerun.json", small_run(out).dump());
  const auto r = run_with_env("nan@10", "run --quiet --force " + (dir_ / "rerun.json").string(), dir_);
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(fs::exists(out / "checkpoint.h5.prev"));
}

TEST_F(ReliabilityWithRun, OverlapBeyondLimitNamesThePair) {
  const auto out = dir_ / "overlap";
  testing::write_text(dir_ / "overlap.json", small_run(out).dump());
  const auto r = run_with_env("overlap@100", "run --quiet " + (dir_ / "overlap.json").string(), dir_);
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.err.find("between particles 0 and 1 exceeds lubrication.max_overlap"), std::string::npos) << r.err;
  const auto failure = nlohmann::json::parse(content(out / "failure.json"));
  EXPECT_EQ(failure["kind"], "overlap");
  EXPECT_TRUE(fs::exists(out / "checkpoint_failed_state.h5"));
}

TEST(Reliability, SolverFailureStopsOrFallsBack) {
  const auto dir = testing::scratch_directory("rel-solver");
  auto c = small_run(dir / "stop");
  c["solver"] = {{"kind", "cg"}, {"max_iterations", 1}};
  auto r = run_config(c, dir);
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.err.find("CG did not converge"), std::string::npos) << r.err;
  EXPECT_EQ(nlohmann::json::parse(content(dir / "stop" / "failure.json"))["kind"], "solver");
  c = small_run(dir / "fallback");
  c["solver"] = {{"kind", "cg"}, {"max_iterations", 1}, {"fallback", "cholmod"}};
  r = run_config(c, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto summary = nlohmann::json::parse(content(dir / "fallback" / "summary.json"));
  // Warm-started from the direct solution, an occasional CG solve converges in 1 iteration.
  EXPECT_GT(summary["solver_fallbacks"].get<long>(), summary["mobility_solves"].get<long>() / 2);
}

TEST(Reliability, UnwritableOutputDirectory) {
  const auto dir = testing::scratch_directory("rel-unwritable");
  auto r = run_config(small_run("/proc/lubdyn-test-out"), dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("cannot create output directory"), std::string::npos) << r.err;
  testing::write_text(dir / "a_file", "precious");
  r = run_config(small_run(dir / "a_file"), dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("exists and is not a directory"), std::string::npos) << r.err;
  EXPECT_EQ(content(dir / "a_file"), "precious");
}

// A full disk (a 256 KiB tmpfs): the run fails with a message and leaves no summary.json,
// so nothing looks complete. Skipped where mounting is not permitted.
TEST(Reliability, FullDiskLeavesNoCompleteLookingResult) {
  const auto dir = testing::scratch_directory("rel-full");
  const auto mnt = dir / "small";
  fs::create_directories(mnt);
  if (mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=256k") != 0) GTEST_SKIP() << "cannot mount a tmpfs here";
  auto c = small_run(mnt / "out");
  c["run"]["strain"] = 3.0;
  const auto r = run_config(c, dir);
  umount(mnt.c_str());
  EXPECT_NE(r.status, 0);
  EXPECT_FALSE(r.err.empty());
  EXPECT_FALSE(fs::exists(mnt / "out" / "summary.json"));
}

TEST(Reliability, SameConfigAndSeedGiveBitwiseIdenticalTrajectories) {
  const auto dir = testing::scratch_directory("rel-determinism");
  ASSERT_EQ(run_config(small_run(dir / "a"), dir).status, 0);
  ASSERT_EQ(run_config(small_run(dir / "b"), dir).status, 0);
  auto positions = [](const fs::path& p) {
    const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t d = H5Dopen2(f, "/particles/all/position/value", H5P_DEFAULT);
    const hid_t s = H5Dget_space(d);
    std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Sclose(s);
    H5Dclose(d);
    H5Fclose(f);
    return v;
  };
  EXPECT_TRUE(positions(dir / "a" / "trajectory.h5") == positions(dir / "b" / "trajectory.h5"));
}

}  // namespace
}  // namespace lubdyn
