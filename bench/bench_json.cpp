#include "bench/bench_json.h"

#include <cstdio>

namespace hanim::bench {

void MedianCollector::ReportRuns(const std::vector<Run>& runs) {
  ConsoleReporter::ReportRuns(runs);
  for (const Run& r : runs) {
    if (r.aggregate_name != "median") continue;
    // Benchmark names are "reader/file" (+ "_median" and repetition suffixes from the library).
    std::string name = r.run_name.function_name;
    auto slash = name.find('/');
    if (slash == std::string::npos) continue;
    double ms = r.GetAdjustedRealTime();
    switch (r.time_unit) {
      case benchmark::kNanosecond:
        ms /= 1e6;
        break;
      case benchmark::kMicrosecond:
        ms /= 1e3;
        break;
      case benchmark::kMillisecond:
        break;
      case benchmark::kSecond:
        ms *= 1e3;
        break;
    }
    medians_[{name.substr(slash + 1), name.substr(0, slash)}] = ms;
  }
}

void MedianCollector::printJsonLines(const std::string& keyName) const {
  std::printf("\033[0m\n");  // the console reporter leaves a colour escape behind
  for (const auto& [key, ms] : medians_)
    std::printf("{\"file\": \"%s\", \"%s\": \"%s\", \"median_ms\": %.4f}\n", key.first.c_str(),
                keyName.c_str(), key.second.c_str(), ms);
  std::fflush(stdout);
}

}  // namespace hanim::bench
