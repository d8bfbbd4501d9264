// libFuzzer target: any byte string given to the config parser must end in a valid config or
// a ConfigError — never a crash, a hang, an uncaught exception of another type or UB (built
// with -fsanitize=fuzzer,address,undefined). Run: build-fuzz/fuzz/lubdyn_config_fuzzer
// fuzz/corpus/config -max_total_time=60.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "lubdyn/io/config_reader.hpp"
#include "lubdyn/io/run_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    return 0;  // not JSON: read_json_file reports it as a ConfigError
  }
  try {
    lubdyn::io::parse_run_config(root, "fuzz.json");
  } catch (const lubdyn::io::ConfigError&) {
  }
  try {
    lubdyn::io::parse_pair_config(root, "fuzz.json");
  } catch (const lubdyn::io::ConfigError&) {
  }
  return 0;
}
