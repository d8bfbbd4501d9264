#include "lubdyn/simulation/fault_injection.hpp"

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <string>

namespace lubdyn::simulation {

void inject_fault(std::int64_t step, double* x) {
  static const char* spec = std::getenv("LUBDYN_FAULT_INJECTION");
  if (!spec) return;
  const std::string text(spec);
  const auto at = text.find('@');
  if (at == std::string::npos || std::stoll(text.substr(at + 1)) != step) return;
  const std::string what = text.substr(0, at);
  if (what == "kill") std::raise(SIGKILL);
  if (what == "nan") x[4] = std::nan("");
  if (what == "overlap")
    for (int a = 0; a < 3; ++a) x[3 + a] = x[a] + (a == 0 ? 1.0 : 0.0);
}

}  // namespace lubdyn::simulation
