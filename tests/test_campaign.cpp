// Campaigns: expansion (products, zips, seeds, names), and through the CLI on Snakemake: the
// smoke campaign, re-running it does no work, plain snakemake gives the same table, a SIGKILL
// in the middle then a re-run finishes with the same table without redoing finished runs, and
// a failing run is isolated and reported.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli_helpers.hpp"
#include "lubdyn/analysis/campaign_table.hpp"
#include "lubdyn/io/campaign.hpp"
#include "lubdyn/io/campaign_reuse.hpp"
#include "lubdyn/io/config_reader.hpp"
#include "lubdyn/io/output_files.hpp"

namespace lubdyn {
namespace {

namespace fs = std::filesystem;

nlohmann::json tiny_base() {
  return {{"particles", {{"count", 30}, {"box_length", 7.5}}},
          {"contact", {{"roughness", 0.002}, {"friction", 0.5}}},
          {"integrator", {{"kind", "ab4"}, {"dt", 5e-4}}},
          {"solver", {{"kind", "cg"}, {"tolerance", 1e-8}}},
          {"run", {{"warmup_strain", 0.1}, {"strain", 0.4}, {"sample_interval", 0.02}, {"checkpoint_interval", 0.2}}}};
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The cells of one campaign.csv line (an empty last cell included).
std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream row(line);
  for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

/// campaign.csv without the timing columns (strain_per_second and cpu_seconds differ between runs).
std::string table_without_timing(const fs::path& csv) {
  std::istringstream in(read_text(csv));
  std::string line, out;
  std::vector<bool> keep;
  bool header = true;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = csv_cells(line);
    if (header) {
      for (const auto& c : cells) keep.push_back(c.rfind("strain_per_second", 0) != 0 && c.rfind("cpu_seconds", 0) != 0);
      header = false;
    }
    for (std::size_t k = 0; k < cells.size(); ++k)
      if (k < keep.size() && keep[k]) out += cells[k] + ",";
    out += "\n";
  }
  return out;
}

TEST(Campaign, ExpansionOfProductsZipsAndSeeds) {
  const auto dir = testing::scratch_directory("campaign-expand");
  nlohmann::json c = {{"base", tiny_base()},
                      {"product", {{"contact.friction", {0.0, 0.5}}, {"particles.count", {30, 40}}}},
                      {"zip", {{"contact.roughness", {0.002, 0.02}}, {"integrator.dt", {5e-4, 1e-3}}}},
                      {"seeds", {3, 7}}};
  testing::write_text(dir / "c.json", c.dump());
  const auto campaign = io::load_campaign((dir / "c.json").string());
  ASSERT_EQ(campaign.runs.size(), 2u * 2u * 2u * 2u);
  std::set<std::string> names;
  for (const auto& r : campaign.runs) {
    names.insert(r.name);
    EXPECT_EQ(r.config["particles"]["seed"], r.seed);
    // Zipped keys vary together.
    const double eps = r.config["contact"]["roughness"], dt = r.config["integrator"]["dt"];
    EXPECT_EQ(eps == 0.002, dt == 5e-4) << r.name;
  }
  EXPECT_EQ(names.size(), campaign.runs.size());
  EXPECT_EQ(campaign.runs.front().name, "friction-0_count-30_roughness-0.002_dt-0.0005_seed-3");
  // Deterministic: the same file expands to the same names in the same order.
  const auto again = io::load_campaign((dir / "c.json").string());
  for (std::size_t k = 0; k < campaign.runs.size(); ++k) EXPECT_EQ(again.runs[k].name, campaign.runs[k].name);
}

// The base's output keys other than dir reach every run (each run gets its own dir from the
// campaign): a base asking for contacts and no velocities must not run with the defaults.
TEST(Campaign, BaseOutputKeysOtherThanDirReachTheRuns) {
  const auto dir = testing::scratch_directory("campaign-output-keys");
  auto base = tiny_base();
  base["output"] = {{"dir", "somewhere"}, {"contacts", true}, {"velocities", false}};
  testing::write_text(dir / "c.json", nlohmann::json({{"base", base}, {"seeds", 2}}).dump());
  const auto campaign = io::load_campaign((dir / "c.json").string());
  ASSERT_EQ(campaign.runs.size(), 2u);
  for (const auto& r : campaign.runs) {
    EXPECT_FALSE(r.config["output"].contains("dir")) << r.name;
    EXPECT_EQ(r.config["output"]["contacts"], true) << r.name;
    EXPECT_EQ(r.config["output"]["velocities"], false) << r.name;
  }
  base["output"] = {{"dir", "somewhere"}};  // nothing left but the dir: no output section
  testing::write_text(dir / "d.json", nlohmann::json({{"base", base}}).dump());
  EXPECT_FALSE(io::load_campaign((dir / "d.json").string()).runs.front().config.contains("output"));
}

// A nested key sweeps a key of a nested section (particles.radii): the runs are named by
// its last component, and each run's radii hold the swept value next to the base's others.
TEST(Campaign, NestedKeysSweepNestedSections) {
  const auto dir = testing::scratch_directory("campaign-nested");
  auto base = tiny_base();
  base["particles"] = {{"volume_fraction", 0.3}, {"box_length", 12.0},
                       {"radii", {{"distribution", "bidisperse"}, {"ratio", 1.4}, {"large_volume_share", 0.5}}}};
  testing::write_text(dir / "c.json",
                      nlohmann::json({{"base", base}, {"product", {{"particles.radii.ratio", {1.2, 1.6}}}}}).dump());
  const auto campaign = io::load_campaign((dir / "c.json").string());
  ASSERT_EQ(campaign.runs.size(), 2u);
  EXPECT_EQ(campaign.runs[0].name, "ratio-1.2_seed-1");
  EXPECT_EQ(campaign.runs[1].config["particles"]["radii"]["ratio"], 1.6);
  EXPECT_EQ(campaign.runs[1].config["particles"]["radii"]["large_volume_share"], 0.5);
  EXPECT_EQ(campaign.runs[1].parameters["particles.radii.ratio"], 1.6);
  // Through a key that is not a section: named, before any work.
  testing::write_text(dir / "bad.json",
                      nlohmann::json({{"base", base}, {"product", {{"particles.box_length.x", {1.0}}}}}).dump());
  try {
    io::load_campaign((dir / "bad.json").string());
    ADD_FAILURE() << "a key through a number was accepted";
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("particles.box_length.x: particles.box_length is not a section"), std::string::npos)
        << e.what();
  }
}

// Run names are directory names and words in the workflow's shell commands: a swept file path
// names its run by the file's stem, other unsafe characters (here a space) become '_', and
// two files of the same stem in different folders collide and are refused by name. A relative
// path is found next to the campaign file (this process runs elsewhere: the files would not
// be found, and expansion would fail, if it were taken from the working directory).
TEST(Campaign, SweptFilesNameRunsByTheirStemAndAreFoundNextToTheCampaign) {
  const auto dir = testing::scratch_directory("campaign-files");
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  for (const char* f : {"a/start-1.csv", "b/my start.csv", "b/start-1.csv"})
    testing::write_text(dir / f, "x,y,z\n1,1,1\n4,4,4\n");
  auto base = tiny_base();
  base["particles"] = {{"box_length", 7.5}};
  auto campaign_of = [&](const char* first, const char* second) {
    const nlohmann::json files = {first, second};
    testing::write_text(dir / "c.json",
                        nlohmann::json({{"base", base}, {"zip", {{"particles.initial_state", files}}}}).dump());
    return io::load_campaign((dir / "c.json").string());
  };
  ASSERT_NE(fs::current_path(), dir);
  const auto campaign = campaign_of("a/start-1.csv", (dir / "b/my start.csv").c_str());
  ASSERT_EQ(campaign.runs.size(), 2u);
  EXPECT_EQ(campaign.runs[0].name, "initial_state-start-1_seed-1");
  EXPECT_EQ(campaign.runs[1].name, "initial_state-my_start_seed-1");
  EXPECT_EQ(campaign.runs[0].config["particles"]["initial_state"], (dir / "a/start-1.csv").string());
  EXPECT_EQ(campaign.runs[0].parameters["particles.initial_state"], "a/start-1.csv");  // as written
  EXPECT_EQ(campaign.runs[1].config["particles"]["initial_state"], (dir / "b/my start.csv").string());
  try {
    campaign_of("a/start-1.csv", "b/start-1.csv");
    ADD_FAILURE() << "two runs of the same name were accepted";
  } catch (const io::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("two runs share the name initial_state-start-1_seed-1"), std::string::npos)
        << e.what();
  }
}

TEST(Campaign, BadCampaignsAreRefusedBeforeAnyWork) {
  const auto dir = testing::scratch_directory("campaign-bad");
  auto error_of = [&](const nlohmann::json& c) {
    testing::write_text(dir / "c.json", c.dump());
    try {
      io::load_campaign((dir / "c.json").string());
    } catch (const io::ConfigError& e) {
      std::string all;
      for (const auto& l : e.lines()) all += l + "\n";
      return all;
    }
    return std::string();
  };
  EXPECT_NE(error_of({{"base", tiny_base()}, {"product", {{"contact.frction", {0.1}}}}}).find("contact.frction: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of({{"base", tiny_base()}, {"zip", {{"contact.friction", {0.1, 0.2}}, {"integrator.dt", {1e-4}}}}}).find("zip.integrator.dt"),
            std::string::npos);
  const auto negative = error_of({{"base", tiny_base()}, {"product", {{"contact.friction", {0.1, -1.0}}}}});
  EXPECT_NE(negative.find("friction--1_seed-1"), std::string::npos) << negative;
  EXPECT_NE(negative.find("contact.friction: must be"), std::string::npos) << negative;
  EXPECT_NE(error_of({{"base", tiny_base()}, {"sedes", 2}}).find("sedes: unknown key"), std::string::npos);
}

class CampaignCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (std::system("snakemake --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "snakemake not installed";
  }
  static fs::path write_campaign(const fs::path& dir, const nlohmann::json& product) {
    testing::write_text(dir / "c.json", nlohmann::json({{"base", tiny_base()}, {"product", product}, {"seeds", 2}}).dump());
    return dir / "c.json";
  }
};

// A campaign directory's manifest.json of one state point (friction 0) run as seeds 1 and 2
// under the names `first` and `second`, for the aggregation tests.
void write_two_seed_manifest(const fs::path& dir, const char* first, const char* second) {
  const nlohmann::json manifest = {
      {"campaign", "c.json"},
      {"axes", {"contact.friction"}},
      {"runs",
       {{{"name", first}, {"point", "p"}, {"parameters", {{"contact.friction", 0}}}, {"seed", 1}},
        {{"name", second}, {"point", "p"}, {"parameters", {{"contact.friction", 0}}}, {"seed", 2}}}}};
  testing::write_text(dir / "manifest.json", manifest.dump());
}

// A run whose summary.json exists but is not JSON is reported as corrupt (not as a run not
// yet done, which a re-run would silently redo or skip); the intact run is aggregated.
TEST(Campaign, CorruptResultFilesAreReportedNotReadAsMissing) {
  const auto dir = testing::scratch_directory("campaign-corrupt");
  write_two_seed_manifest(dir, "good", "bad");
  for (const char* run : {"good", "bad"}) fs::create_directories(dir / "runs" / run / "analysis");
  testing::write_text(dir / "runs" / "good" / "summary.json", R"({"strain_per_second": 2.0})");
  testing::write_text(dir / "runs" / "good" / "analysis" / "analysis.json", R"({"D_yy": 0.04})");
  testing::write_text(dir / "runs" / "bad" / "summary.json", R"({"strain_per_second": 2.)");  // truncated
  testing::write_text(dir / "runs" / "bad" / "analysis" / "analysis.json", R"({"D_yy": 0.05})");
  const auto table = analysis::aggregate_campaign(dir.string());
  ASSERT_EQ(table.at("failed").size(), 1u);
  EXPECT_EQ(table.at("failed")[0].at("run"), "bad");
  const std::string why = table.at("failed")[0].at("error");
  EXPECT_NE(why.find("corrupt result"), std::string::npos) << why;
  EXPECT_NE(why.find("summary.json: not valid JSON"), std::string::npos) << why;
  EXPECT_EQ(table.at("points")[0].at("finished"), 1);
  EXPECT_DOUBLE_EQ(table.at("points")[0].at("D_yy").get<double>(), 0.04);
  EXPECT_THROW(io::read_result_json((dir / "runs" / "bad" / "summary.json").string()), io::CorruptFileError);
  EXPECT_FALSE(io::read_result_json((dir / "runs" / "none.json").string()));
}

// Runs of two sizes: each species' D_yy and D_zz are averaged over the seeds like D_yy itself
// (hand-computed means and standard errors of two made-up values), in both the JSON and the
// CSV; a point without species has no such columns.
TEST(Campaign, SpeciesDiffusivitiesGetColumnsOfTheirOwn) {
  const auto dir = testing::scratch_directory("campaign-species");
  write_two_seed_manifest(dir, "a", "b");
  const double small[] = {0.05, 0.07}, large[] = {0.03, 0.04};
  for (int i = 0; i < 2; ++i) {
    const fs::path run = dir / "runs" / (i == 0 ? "a" : "b");
    fs::create_directories(run / "analysis");
    testing::write_text(run / "summary.json", R"({"strain_per_second": 2.0})");
    const nlohmann::json analysis = {
        {"D_yy", 0.04},
        {"species", {{"0", {{"D_yy", small[i]}, {"D_zz", 0.01}}}, {"1", {{"D_yy", large[i]}, {"D_zz", 0.02}}}}}};
    testing::write_text(run / "analysis" / "analysis.json", analysis.dump());
  }
  const auto table = analysis::aggregate_campaign(dir.string());
  const auto& p = table.at("points")[0];
  EXPECT_NEAR(p.at("D_yy_species_0").get<double>(), 0.06, 1e-15);
  EXPECT_NEAR(p.at("D_yy_species_0_stderr").get<double>(), 0.01, 1e-15);  // |0.07 - 0.05| / 2
  EXPECT_NEAR(p.at("D_yy_species_1").get<double>(), 0.035, 1e-15);
  EXPECT_NEAR(p.at("D_yy_species_1_stderr").get<double>(), 0.005, 1e-15);
  EXPECT_NEAR(p.at("D_zz_species_1").get<double>(), 0.02, 1e-15);
  std::istringstream csv(read_text(dir / "campaign.csv"));
  std::string header, first_row;
  std::getline(csv, header);
  std::getline(csv, first_row);
  for (const char* column : {",D_yy_species_0,D_yy_species_0_stderr", ",D_zz_species_1,D_zz_species_1_stderr"})
    EXPECT_NE(header.find(column), std::string::npos) << header;
  // The CSV's cell under D_yy_species_0 holds the same mean.
  const auto names = csv_cells(header), row = csv_cells(first_row);
  const auto at = std::find(names.begin(), names.end(), "D_yy_species_0") - names.begin();
  ASSERT_LT(static_cast<std::size_t>(at), row.size()) << header << "\n" << first_row;
  EXPECT_NEAR(std::stod(row[at]), 0.06, 1e-15);
}

// configs/campaigns/smoke.json itself (2 friction values × 2 seeds).
TEST_F(CampaignCli, RunsAggregatesAndRerunsNothing) {
  const auto dir = testing::scratch_directory("campaign-run");
  const fs::path file = fs::path(LUBDYN_SOURCE_DIR) / "configs" / "campaigns" / "smoke.json";
  auto r = testing::run_lubdyn("campaign " + file.string() + " --jobs 2 --quiet --out " + (dir / "a").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto table = nlohmann::json::parse(read_text(dir / "a" / "campaign.json"));
  ASSERT_EQ(table["points"].size(), 2u);
  for (const auto& p : table["points"]) {
    EXPECT_EQ(p["finished"], 2);
    EXPECT_FALSE(p["D_yy_stderr"].is_null());  // standard error over the 2 seeds
    EXPECT_FALSE(p.contains("D_yy_species_0"));  // one size: no species columns
    // The rheology from each run's stress series (analyze), aggregated the same way; the
    // particles add to the solvent's viscosity.
    ASSERT_TRUE(p["eta_r"].is_number()) << p.dump();
    EXPECT_GT(p["eta_r"].get<double>(), 1.0);
    EXPECT_FALSE(p["eta_r_stderr"].is_null());
    for (const char* key : {"N1", "N2", "particle_pressure"}) EXPECT_TRUE(p[key].is_number()) << key;
  }
  const auto stamp = fs::last_write_time(dir / "a" / "runs" / "friction-0_seed-1" / "summary.json");
  r = testing::run_lubdyn("campaign " + file.string() + " --jobs 2 --out " + (dir / "a").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(stamp, fs::last_write_time(dir / "a" / "runs" / "friction-0_seed-1" / "summary.json"));
  EXPECT_EQ(r.err.find("rule run:"), std::string::npos) << "a finished run was run again";
  // A config rewritten after its run finished (here made to differ from what expansion
  // writes, as another lubdyn version's expansion would) leaves the finished run alone, also
  // where Snakemake has no record of the run (runs copied in from another campaign, or the
  // directory moved: then only file times count).
  const fs::path config = dir / "a" / "configs" / "friction-0_seed-1.json";
  testing::write_text(config, read_text(config) + "\n");
  fs::remove_all(dir / "a" / ".snakemake" / "metadata");
  r = testing::run_lubdyn("campaign " + file.string() + " --jobs 2 --out " + (dir / "a").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(stamp, fs::last_write_time(dir / "a" / "runs" / "friction-0_seed-1" / "summary.json"));
  EXPECT_EQ(r.err.find("rule run:"), std::string::npos) << "a finished run was redone after its config changed";

  // The same campaign under plain snakemake gives the same table.
  const std::string plain = "cd " + (dir / "b").string() + " && snakemake --snakefile " LUBDYN_SOURCE_DIR
                            "/workflow/Snakefile --cores 2 --quiet --config campaign=" + file.string() +
                            " lubdyn=" LUBDYN_EXECUTABLE " > /dev/null 2>&1";
  fs::create_directories(dir / "b");
  ASSERT_EQ(std::system(plain.c_str()), 0);
  EXPECT_EQ(table_without_timing(dir / "a" / "campaign.csv"), table_without_timing(dir / "b" / "campaign.csv"));
}

TEST_F(CampaignCli, KilledCampaignResumesWithSameTable) {
  const auto dir = testing::scratch_directory("campaign-kill");
  const auto file = write_campaign(dir, {{"contact.friction", {0.0, 0.5}}});
  ASSERT_EQ(testing::run_lubdyn("campaign " + file.string() + " --jobs 1 --quiet --out " + (dir / "whole").string(), dir).status, 0);
  // Start in a process group of its own, kill the whole group once one run has finished.
  const std::string exe = LUBDYN_EXECUTABLE;
  std::vector<std::string> args = {exe, "campaign", file.string(), "--jobs", "1", "--quiet", "--out", (dir / "killed").string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  pid_t pid;
  ASSERT_EQ(posix_spawn(&pid, exe.c_str(), nullptr, &attr, argv.data(), environ), 0);
  // Wait until some run has finished and Snakemake has moved on to another run, which has
  // written a checkpoint but not finished: kill then (mid-run, the finished one recorded).
  const fs::path runs = dir / "killed" / "runs";
  fs::path finished;
  auto another_run_mid_way = [&] {
    if (!fs::exists(runs)) return false;
    fs::path done, busy;
    for (const auto& entry : fs::directory_iterator(runs)) {
      if (fs::exists(entry.path() / "summary.json")) done = entry.path();
      else if (fs::exists(entry.path() / "checkpoint.h5")) busy = entry.path();
    }
    if (done.empty() || busy.empty()) return false;
    finished = done / "summary.json";
    return true;
  };
  for (int k = 0; k < 12000 && !another_run_mid_way(); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(another_run_mid_way());
  kill(-pid, SIGKILL);
  int status;
  waitpid(pid, &status, 0);
  ASSERT_FALSE(fs::exists(dir / "killed" / "campaign.csv"));
  const auto stamp = fs::last_write_time(finished);
  const auto r = testing::run_lubdyn("campaign " + file.string() + " --jobs 1 --quiet --out " + (dir / "killed").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(stamp, fs::last_write_time(finished)) << "a finished run was redone: " << finished;
  EXPECT_EQ(table_without_timing(dir / "whole" / "campaign.csv"), table_without_timing(dir / "killed" / "campaign.csv"));
}

// Which configs are the same run: output.dir aside, and an output key absent on one side
// equal to its default on the other; any other difference is another run.
TEST(Campaign, SameRunConfigSetsOnlyTheOutputDirAside) {
  auto a = tiny_base(), b = tiny_base();
  a["output"] = {{"dir", "runs/x"}};
  b["output"] = {{"dir", "runs/y"}, {"velocities", true}};
  EXPECT_TRUE(io::same_run_config(a, b));
  b["output"]["contacts"] = true;
  EXPECT_FALSE(io::same_run_config(a, b));
  b = tiny_base();
  b["contact"]["friction"] = 0.25;
  EXPECT_FALSE(io::same_run_config(a, b));
}

// --reuse: a second campaign whose point friction-0.5 is the first's under another name gets
// that run copied (the same files, not run again) and runs only its other point; a run
// directory already there is never overwritten; a directory that is not a campaign is named.
TEST_F(CampaignCli, ReusesFinishedRunsOfAnotherCampaign) {
  const auto dir = testing::scratch_directory("campaign-reuse");
  auto first = nlohmann::json({{"base", tiny_base()}, {"product", {{"contact.friction", {0.0, 0.5}}}}, {"seeds", 1}});
  testing::write_text(dir / "first.json", first.dump());
  ASSERT_EQ(testing::run_lubdyn("campaign " + (dir / "first.json").string() + " --jobs 2 --quiet --out " + (dir / "a").string(), dir).status, 0);
  // Same configs, other names: the tolerance is swept at the base's own value.
  auto second = nlohmann::json({{"base", tiny_base()},
                                {"product", {{"contact.friction", {0.5, 1.0}}, {"solver.tolerance", {1e-8}}}},
                                {"seeds", 1}});
  testing::write_text(dir / "second.json", second.dump());
  const fs::path source = dir / "a" / "runs" / "friction-0.5_seed-1" / "summary.json";
  const fs::path copied = dir / "b" / "runs" / "friction-0.5_tolerance-1e-08_seed-1" / "summary.json";
  auto r = testing::run_lubdyn("campaign " + (dir / "second.json").string() + " --jobs 2 --out " + (dir / "b").string() +
                                   " --reuse " + (dir / "a").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("copied 1 finished run(s)"), std::string::npos) << r.err;
  ASSERT_TRUE(fs::exists(copied));
  EXPECT_EQ(read_text(copied), read_text(source));
  EXPECT_FALSE(fs::exists(dir / "b" / "runs" / "friction-0.5_tolerance-1e-08_seed-1.partial"));
  EXPECT_TRUE(fs::exists(dir / "b" / "runs" / "friction-1_tolerance-1e-08_seed-1" / "summary.json"));
  const auto table = nlohmann::json::parse(read_text(dir / "b" / "campaign.json"));
  for (const auto& p : table["points"]) EXPECT_EQ(p["finished"], 1) << p["point"];
  // Again: both runs are there, nothing is copied or run.
  const auto stamp = fs::last_write_time(copied);
  r = testing::run_lubdyn("campaign " + (dir / "second.json").string() + " --jobs 2 --out " + (dir / "b").string() +
                              " --reuse " + (dir / "a").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("copied 0 finished run(s)"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("rule run:"), std::string::npos) << r.err;
  EXPECT_EQ(stamp, fs::last_write_time(copied));
  r = testing::run_lubdyn("campaign expand " + (dir / "second.json").string() + " --out " + (dir / "c").string() +
                              " --reuse " + (dir / "nowhere").string(), dir);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("nowhere/manifest.json: cannot open file"), std::string::npos) << r.err;
}

TEST_F(CampaignCli, FailingRunIsIsolatedAndReported) {
  const auto dir = testing::scratch_directory("campaign-fail");
  // CG limited to 1 iteration cannot converge: those runs fail at their first solve.
  const auto file = write_campaign(dir, {{"solver.max_iterations", {20000, 1}}});
  const auto r = testing::run_lubdyn("campaign " + file.string() + " --jobs 2 --quiet --out " + (dir / "c").string(), dir);
  EXPECT_EQ(r.status, 3) << r.err;  // finished, with failed runs
  const auto table = nlohmann::json::parse(read_text(dir / "c" / "campaign.json"));
  ASSERT_EQ(table["failed"].size(), 2u);
  for (const auto& f : table["failed"]) {
    EXPECT_NE(f["run"].get<std::string>().find("max_iterations-1_"), std::string::npos);
    EXPECT_NE(f["error"].get<std::string>().find("CG did not converge"), std::string::npos) << f["error"];
  }
  for (const auto& p : table["points"]) {
    if (p["point"] == "max_iterations-20000") {
      EXPECT_EQ(p["finished"], 2);
    }
  }
}

}  // namespace
}  // namespace lubdyn
