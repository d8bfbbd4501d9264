#pragma once
// Run the lubdyn executable from a test and capture its exit status and stderr.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace lubdyn::testing {

struct CommandResult {
  int status;
  std::string err;
};

inline std::filesystem::path scratch_directory(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("lubdyn-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline CommandResult run_lubdyn(const std::string& arguments, const std::filesystem::path& dir) {
  const auto err_file = dir / "stderr.txt";
  const std::string command = std::string(LUBDYN_EXECUTABLE) + " " + arguments + " 2> " + err_file.string() + " > /dev/null";
  const int raw = std::system(command.c_str());
  std::ifstream in(err_file);
  std::stringstream s;
  s << in.rdbuf();
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, s.str()};
}

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

}  // namespace lubdyn::testing
