// Provenance of a bench: the source revision, the build, the CPU.

#include "bench/build_info.hpp"
#include "c3to/bench.hpp"
#include "c3to/version.hpp"

#include <unistd.h>

#include <array>
#include <ctime>
#include <fstream>
#include <set>
#include <sstream>

namespace c3to {

Provenance current_provenance(const std::string& command) {
  Provenance p;
  p.git_revision = bench::kBuildRevision;
  p.version = kVersion;
  p.build_type = bench::kBuildType;
  p.compiler = bench::kCompiler;
  p.cxx_flags = bench::kCxxFlags;
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  std::set<std::string> flags;
  while (std::getline(cpuinfo, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    const std::string key = line.substr(0, line.find_last_not_of(" \t", colon - 1) + 1);
    const std::string value = colon + 2 <= line.size() ? line.substr(colon + 2) : "";
    if (key == "model name" && p.cpu_model.empty()) p.cpu_model = value;
    if (key == "flags" && flags.empty()) {
      std::istringstream words(value);
      for (std::string w; words >> w;) flags.insert(w);
    }
  }
  for (const char* isa : {"avx512f", "avx512bw", "avx512vl", "avx2", "fma", "sse4_2"}) {
    if (flags.count(isa)) p.cpu_isa += (p.cpu_isa.empty() ? "" : " ") + std::string(isa);
  }
  std::array<char, 256> host{};
  gethostname(host.data(), host.size() - 1);
  p.hostname = host.data();
  const std::time_t now = std::time(nullptr);
  std::array<char, 64> date{};
  std::strftime(date.data(), date.size(), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  p.date_utc = date.data();
  p.command = command;
  return p;
}

}  // namespace c3to
