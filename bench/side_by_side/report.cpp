// Folding repetitions into cells and printing the tables (see report.h). Times are medians of
// per-child medians: a child is one fresh process, so the spread between children is the noise
// that matters on a shared machine, and the median keeps one slow child from moving the table.
#include "side_by_side/report.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <sstream>

namespace bench {
namespace {

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const size_t middle = values.size() / 2;
  return values.size() % 2 == 1 ? values[middle] : (values[middle - 1] + values[middle]) / 2;
}

std::string Format(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

std::string FormatMs(double ms) {
  return Format(ms < 10 ? "%.3f" : ms < 100 ? "%.2f" : "%.1f", ms);
}

std::string FormatRate(double per_second) {
  if (per_second >= 1e9) return Format("%.2f G", per_second / 1e9);
  if (per_second >= 1e6) return Format("%.1f M", per_second / 1e6);
  return Format("%.0f k", per_second / 1e3);
}

// A table printed either as aligned text or as markdown; both use the same cells, so the text
// form can be pasted into docs/performance.md with --markdown giving the same columns.
class Table {
 public:
  explicit Table(std::vector<std::string> header) { rows_.push_back(std::move(header)); }
  void AddRow(std::vector<std::string> row) { rows_.push_back(std::move(row)); }

  std::string Print(bool markdown) const {
    std::vector<size_t> widths(rows_.front().size(), 0);
    for (const auto& row : rows_) {
      for (size_t i = 0; i < row.size(); ++i) widths[i] = std::max(widths[i], row[i].size());
    }
    std::ostringstream out;
    for (size_t r = 0; r < rows_.size(); ++r) {
      out << (markdown ? "| " : "");
      for (size_t i = 0; i < rows_[r].size(); ++i) {
        out << rows_[r][i] << std::string(widths[i] - rows_[r][i].size(), ' ');
        if (i + 1 < rows_[r].size()) out << " | ";
      }
      out << (markdown ? " |" : "") << "\n";
      if (r == 0) {
        out << (markdown ? "| " : "");
        for (size_t i = 0; i < widths.size(); ++i) {
          out << std::string(markdown ? std::max<size_t>(widths[i], 3) : widths[i], '-');
          if (i + 1 < widths.size()) out << (markdown ? " | " : "-+-");
        }
        out << (markdown ? " |" : "") << "\n";
      }
    }
    return out.str();
  }

 private:
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace

std::optional<double> ChildRecord::TimedMedianMs() const {
  if (run_ms.empty()) return std::nullopt;
  if (!first_is_warmup || run_ms.size() == 1) return Median(run_ms);
  return Median(std::vector<double>(run_ms.begin() + 1, run_ms.end()));
}

void Cell::Add(const ChildRecord& record) {
  ++children;
  peak_rss_kib = std::max(peak_rss_kib, record.peak_rss_kib);
  // A child that crashed after reporting (in teardown, say) still contributes its times; the
  // cell's verdict is the error all the same.
  if (!record.error.empty()) {
    if (verdict != Verdict::kError) message = record.error;
    verdict = Verdict::kError;
  } else if (record.check != "PASS" && verdict == Verdict::kPass) {
    verdict = Verdict::kFail;
    message = "FAIL " + record.check;
  }
  if (const auto ms = record.TimedMedianMs()) child_ms.push_back(*ms);
  lane_ops = record.lane_ops;
  if (record.warp_instructions) {
    has_stats = true;
    warp_instructions += *record.warp_instructions;
    lane_operations += record.lane_operations.value_or(0);
    for (double ms : record.run_ms) stats_ms += ms;
  }
}

std::optional<double> Cell::MedianMs() const {
  if (child_ms.empty()) return std::nullopt;
  return Median(child_ms);
}

std::string FormatReport(const ReportSettings& settings, const std::map<CellKey, Cell>& cells) {
  auto find = [&](const std::string& workload, const std::string& driver,
                  unsigned threads) -> const Cell* {
    const auto it = cells.find(CellKey{workload, driver, threads});
    return it == cells.end() ? nullptr : &it->second;
  };
  // A time that the targets may use: the cell exists and passed its check.
  auto passing_ms = [&](const std::string& workload, const std::string& driver,
                        unsigned threads) -> std::optional<double> {
    const Cell* cell = find(workload, driver, threads);
    if (cell == nullptr || cell->verdict != Verdict::kPass) return std::nullopt;
    return cell->MedianMs();
  };

  std::vector<std::string> notes;
  const std::string threads_text = std::to_string(settings.threads);
  Table results({"workload", "driver", "median ms", "vs " + settings.baseline, "1-thread ms",
                 "speed-up", "check", "lane-ops/s", "warp-instr/s", "peak RSS MiB"});
  for (const std::string& workload : settings.workloads) {
    for (const std::string& driver : settings.drivers) {
      const Cell* cell = find(workload, driver, settings.threads);
      if (cell == nullptr) continue;
      std::vector<std::string> row = {workload, driver};
      const auto ms = cell->MedianMs();
      row.push_back(ms ? FormatMs(*ms) : "-");
      const auto baseline_ms = passing_ms(workload, settings.baseline, settings.threads);
      row.push_back(ms && baseline_ms ? Format("%.2f", *ms / *baseline_ms) : "-");
      const Cell* single = settings.scaling ? find(workload, driver, 1) : nullptr;
      const auto single_ms = single != nullptr ? single->MedianMs() : std::nullopt;
      row.push_back(single_ms ? FormatMs(*single_ms) : "-");
      row.push_back(single_ms && ms ? Format("%.2f", *single_ms / *ms) : "-");
      std::string check = "PASS";
      for (const Cell* judged : {cell, single}) {
        if (judged == nullptr || judged->verdict == Verdict::kPass) continue;
        notes.push_back(workload + " / " + driver + (judged == single ? " (1 thread)" : "") + ": " +
                        judged->message);
        check = judged->message.substr(0, judged->message.find(' ')) + " [" +
                std::to_string(notes.size()) + "]";
        break;
      }
      row.push_back(check);
      row.push_back(ms && cell->lane_ops > 0 ? FormatRate(cell->lane_ops / (*ms / 1e3)) : "-");
      row.push_back(cell->has_stats && cell->stats_ms > 0
                        ? FormatRate(cell->warp_instructions / (cell->stats_ms / 1e3))
                        : "-");
      row.push_back(cell->peak_rss_kib > 0 ? Format("%.0f", cell->peak_rss_kib / 1024.0) : "-");
      results.AddRow(std::move(row));
    }
  }

  // The targets, each as measured ratios and whether all of them are met.
  const std::string& subject = settings.subject;
  const std::string& baseline = settings.baseline;
  Table targets({"target", "measured", "goal", "met"});
  auto ratio_target = [&](const std::string& label, const std::vector<std::string>& workloads,
                          double goal) {
    std::string measured;
    int met = 0, missed = 0;
    for (const std::string& workload : workloads) {
      if (find(workload, subject, settings.threads) == nullptr) continue;
      const auto ms = passing_ms(workload, subject, settings.threads);
      const auto base = passing_ms(workload, baseline, settings.threads);
      if (!measured.empty()) measured += ", ";
      if (ms && base) {
        measured += Format("%.2f", *ms / *base);
        (*ms / *base <= goal ? met : missed)++;
      } else {
        measured += ms ? "no baseline" : "failed";
        if (!ms) ++missed;
      }
    }
    if (measured.empty()) return;
    targets.AddRow({label, measured, Format("<= %.1f", goal),
                    missed > 0 ? "no"
                    : met > 0  ? "yes"
                               : "-"});
  };
  const std::string per = " " + subject + " / " + baseline;
  ratio_target("vector_add, saxpy" + per, {"vector_add", "saxpy"}, 1.5);
  ratio_target("matmul_tiled" + per, {"matmul_tiled"}, 1.0);
  ratio_target("mandelbrot" + per, {"mandelbrot"}, 2.0);
  ratio_target("reduce_shared, reduce_subgroup, prefix_sum" + per,
               {"reduce_shared", "reduce_subgroup", "prefix_sum"}, 1.5);
  ratio_target("first_result" + per, {"first_result"}, 0.5);
  // Issue 17's.
  ratio_target("large_grid" + per, {"large_grid"}, 1.0);
  ratio_target("nbody, blackscholes, dot, fft2d, jacobi" + per, {"nbody", "blackscholes", "dot", "fft2d", "jacobi"},
               2.0);

  if (const auto ms = passing_ms("vector_add", subject, settings.threads)) {
    if (const auto loop = passing_ms("vector_add", settings.host_loop, settings.threads)) {
      targets.AddRow(
          {"vector_add " + subject + " / " + settings.host_loop + " (" + threads_text + " threads)",
           Format("%.2f", *ms / *loop), "<= 3.0", *ms / *loop <= 3.0 ? "yes" : "no"});
    }
  }
  if (settings.scaling && settings.threads > 1) {
    double worst = 0;
    std::string worst_workload;
    for (const std::string& workload : settings.workloads) {
      if (workload == "first_result") continue;  // pipeline creation is not spread over threads
      const auto all = passing_ms(workload, subject, settings.threads);
      const auto one = passing_ms(workload, subject, 1);
      if (!all || !one) continue;
      if (worst_workload.empty() || *one / *all < worst) {
        worst = *one / *all;
        worst_workload = workload;
      }
    }
    if (!worst_workload.empty()) {
      targets.AddRow({subject + " " + threads_text + " threads vs 1 (slowest-scaling workload)",
                      Format("%.2f", worst) + " (" + worst_workload + ")", ">= 1.8",
                      worst >= 1.8 ? "yes" : "no"});
    }
  }
  const Cell* subject_add = find("vector_add", subject, settings.threads);
  const Cell* baseline_add = find("vector_add", baseline, settings.threads);
  // Only a vector add that did its work counts: a shader that skips its stores touches less.
  if (subject_add != nullptr && baseline_add != nullptr && subject_add->verdict == Verdict::kPass &&
      subject_add->peak_rss_kib > 0 && baseline_add->peak_rss_kib > 0) {
    const double ratio = static_cast<double>(subject_add->peak_rss_kib) /
                         static_cast<double>(baseline_add->peak_rss_kib);
    targets.AddRow({"vector_add peak RSS" + per, Format("%.2f", ratio), "<= 1.2",
                    ratio <= 1.2 ? "yes" : "no"});
  }

  std::ostringstream out;
  out << results.Print(settings.markdown) << "\n";
  out << "median ms: median over child processes of each child's median timed submission, "
      << threads_text << " threads; 1-thread ms and speed-up: the same with 1 thread\n";
  out << settings.lane_ops_note << "\n\n";
  out << targets.Print(settings.markdown);
  if (!notes.empty()) {
    out << "\n";
    for (size_t i = 0; i < notes.size(); ++i) {
      out << (settings.markdown ? "- " : "") << "[" << i + 1 << "] " << notes[i] << "\n";
    }
  }
  return out.str();
}

}  // namespace bench
