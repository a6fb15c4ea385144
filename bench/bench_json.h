// Collects Google Benchmark medians and prints one JSON line per (file, reader) at the end.
#pragma once

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <utility>

namespace hanim::bench {

// Wraps the console reporter; remembers the median of each benchmark named "reader/file".
class MedianCollector : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override;
  // Prints {"file": …, "<keyName>": …, "median_ms": …} lines, one per benchmark.
  void printJsonLines(const std::string& keyName) const;
  const std::map<std::pair<std::string, std::string>, double>& medians() const { return medians_; }

 private:
  std::map<std::pair<std::string, std::string>, double> medians_;  // (file, reader) -> ms
};

}  // namespace hanim::bench
