#include "lubdyn/io/output_files.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace lubdyn::io {

namespace fs = std::filesystem;

void prepare_output_directory(const std::string& dir, bool force) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw OutputError(dir + ": exists and is not a directory");
    if (!fs::is_empty(dir, ec) && !force)
      throw OutputError(dir + ": output directory is not empty (use --force to overwrite, or --out)");
    return;
  }
  fs::create_directories(dir, ec);
  if (ec) throw OutputError(dir + ": cannot create output directory: " + ec.message());
}

void write_json_atomically(const std::string& path, const nlohmann::json& value) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    if (!out) throw OutputError(temporary + ": cannot open for writing");
    out << value.dump(2) << '\n';
    out.flush();
    if (!out) throw OutputError(temporary + ": write failed (disk full?)");
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw OutputError(path + ": cannot rename the temporary file into place");
  }
}

std::optional<nlohmann::json> read_result_json(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  std::ifstream in(path);
  if (!in) throw CorruptFileError(path + ": exists but cannot be opened");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw CorruptFileError(path + ": not valid JSON (" + e.what() + ")");
  }
}

}  // namespace lubdyn::io
