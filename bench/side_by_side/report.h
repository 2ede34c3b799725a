// What the parent keeps from each child, how repetitions are folded into one cell per
// (workload, driver, thread count), and the two tables it prints: the results table and the
// table of the targets. The column set and order are the benchmark's stable output
// format (progress is tracked by diffing it); add columns at the end, never reorder.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace bench {

// One child process, as parsed from its stdout and its wait4 status.
struct ChildRecord {
  std::vector<double> run_ms;   // in submission order; the first is the warm-up
  bool first_is_warmup = true;  // false for first_result, whose only run is the measurement
  std::string check;            // "PASS" or the reference mismatch
  std::string error;            // nonempty when it did not finish: ERROR, TIMEOUT, CRASH text
  std::string device;
  uint64_t invocations = 0;
  double lane_ops = 0;  // estimated lane operations per run
  long peak_rss_kib = 0;
  // From the optional VKSIM_STATS_FILE hook: totals over all of the child's runs.
  std::optional<double> warp_instructions;
  std::optional<double> lane_operations;

  // The child's time: the median of its timed runs.
  std::optional<double> TimedMedianMs() const;
};

enum class Verdict { kPass, kFail, kError };

// All repetitions of one (workload, driver, threads).
struct Cell {
  std::vector<double> child_ms;  // one TimedMedianMs per successful child
  Verdict verdict = Verdict::kPass;
  std::string message;    // the first failure or error
  long peak_rss_kib = 0;  // largest over the children
  double lane_ops = 0;
  double warp_instructions = 0;  // summed over children that reported stats
  double lane_operations = 0;
  double stats_ms = 0;  // total submission time of those children
  bool has_stats = false;
  uint64_t children = 0;

  void Add(const ChildRecord& record);
  std::optional<double> MedianMs() const;
};

struct CellKey {
  std::string workload;
  std::string driver;
  unsigned threads;
  auto operator<=>(const CellKey&) const = default;
};

struct ReportSettings {
  std::vector<std::string> workloads;  // table order
  std::vector<std::string> drivers;    // table order, host loop included
  std::string subject = "vksim";       // the driver the targets are about
  std::string baseline = "lavapipe";   // the denominator of the ratio column
  std::string host_loop;               // the host streaming loop's driver name
  unsigned threads = 1;                // the "all threads" count
  bool scaling = true;                 // whether 1-thread cells exist
  bool markdown = false;
  const char* lane_ops_note = "";
};

// Prints the results table, the targets table and the notes (full failure messages).
std::string FormatReport(const ReportSettings& settings, const std::map<CellKey, Cell>& cells);

}  // namespace bench
