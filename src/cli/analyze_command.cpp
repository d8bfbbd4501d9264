#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "commands.hpp"
#include "lubdyn/analysis/analysis_report.hpp"
#include "lubdyn/io/h5md_reader.hpp"
#include "lubdyn/io/output_files.hpp"

namespace lubdyn::cli {

namespace fs = std::filesystem;

int analyze_command(const AnalyzeArguments& args) {
  const auto start = std::chrono::steady_clock::now();
  // Resolve and open every input before writing anything.
  std::vector<std::unique_ptr<io::H5mdReader>> readers;
  for (const auto& input : args.inputs) {
    const fs::path p = fs::is_directory(input) ? fs::path(input) / "trajectory.h5" : fs::path(input);
    readers.push_back(std::make_unique<io::H5mdReader>(p.string()));
  }
  std::string dir = args.out;
  if (dir.empty()) {
    const fs::path first(args.inputs.front());
    dir = fs::is_directory(first) ? (first / "analysis").string() : (first.parent_path() / (first.stem().string() + "_analysis")).string();
  }
  io::prepare_output_directory(dir, args.force);

  analysis::AnalysisOptions options;
  options.skip_strain = args.skip_strain;
  options.length_strain = args.length_strain;
  std::vector<analysis::RunAnalysis> runs;
  for (const auto& reader : readers) {
    if (!args.quiet) std::fprintf(stderr, "lubdyn: analysing %s (%lld frames, N = %d)\n", reader->path().c_str(),
                                  static_cast<long long>(reader->frames()), reader->particles());
    runs.push_back(analysis::analyze_trajectory(*reader, options));
    // Relative to the analysis folder, so that analysis.json still names its trajectory when
    // the run directory is moved or committed elsewhere.
    runs.back().path = fs::relative(fs::absolute(reader->path()), fs::absolute(dir)).generic_string();
  }
  nlohmann::json summary = analysis::combine_runs(runs);
  summary["skip_strain"] = args.skip_strain;
  summary["length_strain"] = args.length_strain ? nlohmann::json(*args.length_strain) : nlohmann::json(nullptr);
  summary["analysis_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto files = analysis::write_report(dir, runs, summary);
  if (!args.no_plots) {
    const fs::path script = fs::path(LUBDYN_SOURCE_DIR) / "scripts" / "plot_analysis.py";
    const std::string command = "/usr/bin/python3 '" + script.string() + "' '" + dir + "'" + (args.quiet ? " > /dev/null" : "");
    if (!fs::exists(script) || std::system(command.c_str()) != 0)
      std::fprintf(stderr, "lubdyn: warning: plots not drawn (%s); the CSV tables are in %s\n", command.c_str(), dir.c_str());
  }
  if (!args.quiet)
    std::fprintf(stderr, "lubdyn: wrote %s/analysis.json (D_yy = %.4g, %zu files) in %.2f s\n", dir.c_str(),
                 summary.at("D_yy").get<double>(), files.size(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return 0;
}

}  // namespace lubdyn::cli
