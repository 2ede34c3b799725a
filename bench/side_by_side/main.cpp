// vksim-bench: runs the same Vulkan compute workloads on several drivers in one run and prints
// a side-by-side table (issue 5). The parent process never touches Vulkan: for every
// (repetition, workload, thread count, driver) it runs itself again as a child with
// VK_DRIVER_FILES naming one driver's manifest, and reads the child's timings from its stdout.
// Drivers alternate in the innermost loop, so slow drift of a shared machine falls on all of them
// alike. A child that fails, crashes or hangs becomes a cell in the table, not the end of the run.
//
// Child protocol, one fact per line on stdout: "device <name>", "run_ms <ms>" per submission (the
// first is the warm-up), "invocations <n>", "lane_ops <n>", "check PASS" or "check <mismatch>",
// and "error <message>" when it could not finish.
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "side_by_side/child_process.h"
#include "side_by_side/host_stream.h"
#include "side_by_side/report.h"
#include "side_by_side/vulkan_harness.h"
#include "side_by_side/workloads.h"

#ifndef VKSIM_BENCH_SHADER_DIR
#define VKSIM_BENCH_SHADER_DIR "shaders"
#endif
#ifndef VKSIM_BENCH_VKSIM_MANIFEST
#define VKSIM_BENCH_VKSIM_MANIFEST "vksim_icd.json"
#endif

namespace bench {
namespace {

constexpr const char* kHostLoop = "c++ loop";
constexpr const char* kHostStreamChild = "host_stream";
constexpr const char* kLavapipeManifest = "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json";

struct Options {
  int reps = 3;
  std::string filter;
  unsigned threads = 0;  // 0: all cores
  bool quick = false;
  bool markdown = false;
  bool scaling = true;
  int inner = 5;
  double budget_ms = 3000;
  double timeout_s = 120;
  std::string shader_dir = VKSIM_BENCH_SHADER_DIR;
  std::vector<std::string> driver_overrides;
  std::string baseline = "lavapipe";
  bool list = false;
  // Child mode.
  std::string child;
};

struct Driver {
  std::string name;
  std::string manifest;  // empty for the host loop
  std::vector<std::pair<std::string, std::string>> environment;  // added to the child's
};

// ---- child ----------------------------------------------------------------------------------

int RunChildMode(const Options& options) {
  const Sizes sizes = options.quick ? QuickSizes() : FullSizes();
  try {
    if (options.child == kHostStreamChild) {
      const HostStreamResult result =
          RunHostStream(sizes.elements, options.threads, options.inner, options.budget_ms);
      std::printf("device host\n");
      for (double ms : result.run_ms) std::printf("run_ms %.6f\n", ms);
      std::printf("invocations %u\nlane_ops 0\n", sizes.elements);
      std::printf("check %s\n", result.check.empty() ? "PASS" : result.check.c_str());
      return 0;
    }
    Harness harness(options.shader_dir);
    std::printf("device %s\n", harness.DeviceName().c_str());
    std::fflush(stdout);
    if (options.child == "first_result") {
      std::string check;
      const double ms = RunFirstResult(harness, sizes, check);
      std::printf("run_ms %.6f\ninvocations %u\nlane_ops 0\n", ms,
                  sizes.first_matrix * sizes.first_matrix);
      std::printf("check %s\n", check.empty() ? "PASS" : check.c_str());
      return 0;
    }
    PreparedWorkload workload = Prepare(harness, options.child, sizes);
    std::printf("invocations %llu\nlane_ops %.0f\n",
                static_cast<unsigned long long>(workload.invocations), workload.lane_ops);
    double timed_ms = 0;
    for (int run = 0; run < std::max(options.inner, 1); ++run) {
      if (workload.before_run) workload.before_run();
      const double ms = harness.SubmitAndWait(workload.commands);
      std::printf("run_ms %.6f\n", ms);
      std::fflush(stdout);  // a later hang still leaves the earlier runs with the parent
      if (run == 0) {
        const std::string check = workload.check();
        std::printf("check %s\n", check.empty() ? "PASS" : check.c_str());
      } else {
        timed_ms += ms;
        if (timed_ms > options.budget_ms) break;
      }
    }
  } catch (const std::exception& error) {
    std::printf("error %s\n", error.what());
    return 1;
  }
  return 0;
}

// ---- parent ---------------------------------------------------------------------------------

std::string SelfPath() {
  std::error_code error;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? "vksim-bench" : path.string();
}

std::string CpuModel() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown CPU";
}

std::string Now() {
  const std::time_t now = std::time(nullptr);
  char text[64];
  std::strftime(text, sizeof(text), "%Y-%m-%d %H:%M:%S %Z", std::localtime(&now));
  return text;
}

ChildRecord ParseChild(const ChildOutcome& outcome, double timeout_s) {
  ChildRecord record;
  std::istringstream lines(outcome.stdout_text);
  for (std::string line; std::getline(lines, line);) {
    const size_t space = line.find(' ');
    const std::string key = line.substr(0, space);
    const std::string value = space == std::string::npos ? "" : line.substr(space + 1);
    if (key == "device") record.device = value;
    if (key == "run_ms") record.run_ms.push_back(std::strtod(value.c_str(), nullptr));
    if (key == "invocations") record.invocations = std::strtoull(value.c_str(), nullptr, 10);
    if (key == "lane_ops") record.lane_ops = std::strtod(value.c_str(), nullptr);
    if (key == "check") record.check = value;
    if (key == "error") record.error = "ERROR " + value;
  }
  // The last line the child wrote to stderr often names the fault (a driver's diagnostic).
  std::string last_stderr;
  std::istringstream errors(outcome.stderr_text);
  for (std::string line; std::getline(errors, line);) {
    if (!line.empty()) last_stderr = line;
  }
  auto with_stderr = [&](std::string text) {
    return last_stderr.empty() ? text : text + " (stderr: " + last_stderr.substr(0, 200) + ")";
  };
  if (outcome.spawn_failed) {
    record.error = "ERROR cannot start child: " + outcome.stderr_text;
  } else if (outcome.timed_out) {
    record.error = with_stderr("TIMEOUT after " + std::to_string(static_cast<int>(timeout_s)) +
                               " s, " + std::to_string(record.run_ms.size()) + " runs done");
  } else if (outcome.signal != 0) {
    record.error = with_stderr(
        "CRASH signal " + std::to_string(outcome.signal) + " (" + strsignal(outcome.signal) + ")" +
        (record.check.empty()
             ? ""
             : " after the check and " + std::to_string(record.run_ms.size()) + " runs"));
  } else if (record.error.empty() && (outcome.exit_code != 0 || record.check.empty())) {
    record.error =
        with_stderr("ERROR exit code " + std::to_string(outcome.exit_code) + " without a result");
  } else if (!record.error.empty()) {
    record.error = with_stderr(record.error);
  }
  record.peak_rss_kib = outcome.peak_rss_kib;
  return record;
}

// Reads the optional statistics file a driver may write when VKSIM_STATS_FILE names one:
// lines "warp_instructions <n>" and "lane_operations <n>", totals over the process.
void ReadStats(const std::string& path, ChildRecord& record) {
  std::ifstream file(path);
  for (std::string key; file >> key;) {
    double value = 0;
    if (!(file >> value)) break;
    if (key == "warp_instructions") record.warp_instructions = value;
    if (key == "lane_operations") record.lane_operations = value;
  }
  std::filesystem::remove(path);
}

std::vector<Driver> ResolveDrivers(const Options& options) {
  // vksim-ptx: vksim running every pipeline through SPIR-V -> PTX -> the PTX executor
  // (VKSIM_EXECUTOR=ptx, docs/ptx.md), the PTX path's time next to the SPIR-V path's.
  std::vector<Driver> drivers = {{"vksim", VKSIM_BENCH_VKSIM_MANIFEST, {}},
                                 {"vksim-ptx", VKSIM_BENCH_VKSIM_MANIFEST, {{"VKSIM_EXECUTOR", "ptx"}}},
                                 {"lavapipe", kLavapipeManifest, {}}};
  for (const std::string& override_text : options.driver_overrides) {
    const size_t equals = override_text.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw CLI::ValidationError("--driver", "expected name=manifest, got " + override_text);
    }
    const std::string name = override_text.substr(0, equals);
    const std::string manifest = override_text.substr(equals + 1);
    const auto found = std::find_if(drivers.begin(), drivers.end(),
                                    [&](const Driver& driver) { return driver.name == name; });
    if (manifest.empty()) {  // "name=" drops a driver
      if (found != drivers.end()) drivers.erase(found);
    } else if (found != drivers.end()) {
      found->manifest = manifest;
    } else {
      drivers.push_back({name, manifest, {}});
    }
  }
  return drivers;
}

int RunParent(const Options& options) {
  const std::vector<Driver> drivers = ResolveDrivers(options);
  const unsigned all_threads =
      options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  std::vector<unsigned> thread_counts = {all_threads};
  if (options.scaling && all_threads > 1) thread_counts.push_back(1);

  std::vector<std::string> workloads;
  const std::regex filter(options.filter.empty() ? "." : options.filter);
  for (const WorkloadInfo& info : Workloads()) {
    if (std::regex_search(info.name, filter)) workloads.push_back(info.name);
  }
  if (workloads.empty()) {
    std::fprintf(stderr, "vksim-bench: no workload matches --filter '%s'\n",
                 options.filter.c_str());
    return 2;
  }

  struct Job {
    std::string workload;
    Driver driver;
    unsigned threads;
  };
  std::vector<Job> jobs;
  for (int rep = 0; rep < options.reps; ++rep) {
    for (const std::string& workload : workloads) {
      for (unsigned threads : thread_counts) {
        for (const Driver& driver : drivers) jobs.push_back({workload, driver, threads});
        if (workload == "vector_add") jobs.push_back({workload, {kHostLoop, "", {}}, threads});
      }
    }
  }

  const std::string self = SelfPath();
  const std::string stats_dir =
      (std::filesystem::temp_directory_path() / ("vksim-bench-" + std::to_string(getpid())))
          .string();
  std::filesystem::create_directories(stats_dir);
  std::map<CellKey, Cell> cells;
  std::map<std::string, std::string> device_names;
  size_t done = 0;
  for (const Job& job : jobs) {
    ++done;
    const bool host = job.driver.manifest.empty();
    ChildRecord record;
    if (!host && !std::filesystem::exists(job.driver.manifest)) {
      record.error = "ERROR manifest not found: " + job.driver.manifest;
    } else {
      std::vector<std::string> arguments = {"--child",      host ? kHostStreamChild : job.workload,
                                            "--threads",    std::to_string(job.threads),
                                            "--inner",      std::to_string(options.inner),
                                            "--budget-ms",  std::to_string(options.budget_ms),
                                            "--shader-dir", options.shader_dir};
      if (options.quick) arguments.push_back("--quick");
      const std::string stats_file = stats_dir + "/stats-" + std::to_string(done) + ".txt";
      const std::string threads = std::to_string(job.threads);
      // Same thread count for every driver; no on-disk shader cache, so that lavapipe's first
      // result includes its LLVM compile as a new pipeline does.
      std::vector<std::pair<std::string, std::string>> environment = {
          {"VK_DRIVER_FILES", job.driver.manifest},
          {"VK_ICD_FILENAMES", job.driver.manifest},
          {"VKSIM_THREADS", threads},
          {"LP_NUM_THREADS", threads},
          {"MESA_SHADER_CACHE_DISABLE", "true"},
          {"VKSIM_STATS_FILE", stats_file}};
      environment.insert(environment.end(), job.driver.environment.begin(), job.driver.environment.end());
      const ChildOutcome outcome = RunChild(self, arguments, environment, options.timeout_s);
      record = ParseChild(outcome, options.timeout_s);
      ReadStats(stats_file, record);
    }
    record.first_is_warmup = job.workload != "first_result";
    if (!record.device.empty()) device_names[job.driver.name] = record.device;
    cells[CellKey{job.workload, job.driver.name, job.threads}].Add(record);
    const auto ms = record.TimedMedianMs();
    std::fprintf(stderr, "[%3zu/%zu] %-15s %-9s %u thr: %10s ms  %s\n", done, jobs.size(),
                 job.workload.c_str(), job.driver.name.c_str(), job.threads,
                 ms ? std::to_string(*ms).c_str() : "-",
                 record.error.empty() ? record.check.substr(0, 60).c_str()
                                      : record.error.substr(0, 100).c_str());
  }
  std::filesystem::remove_all(stats_dir);

  ReportSettings settings;
  settings.workloads = workloads;
  for (const Driver& driver : drivers) settings.drivers.push_back(driver.name);
  settings.drivers.push_back(kHostLoop);
  settings.baseline = options.baseline;
  settings.host_loop = kHostLoop;
  settings.threads = all_threads;
  settings.scaling = thread_counts.size() > 1;
  settings.markdown = options.markdown;
  settings.lane_ops_note = kLaneOpsNote;

  const Sizes sizes = options.quick ? QuickSizes() : FullSizes();
  const char* bullet = options.markdown ? "- " : "";
  std::printf("%svksim-bench %s sizes: %u elements, matmul %u, mandelbrot %u (%u iterations), large_grid %u "
              "workgroups\n",
              bullet, options.quick ? "quick" : "full", sizes.elements, sizes.matrix, sizes.image,
              sizes.max_iterations, sizes.tiny_groups);
  std::printf("%s%s, %s, %u hardware threads; %d reps, up to %d submissions per child\n", bullet,
              Now().c_str(), CpuModel().c_str(), std::thread::hardware_concurrency(), options.reps,
              options.inner);
  for (const Driver& driver : drivers) {
    const auto name = device_names.find(driver.name);
    std::printf("%s%s: %s (%s)\n", bullet, driver.name.c_str(),
                name == device_names.end() ? "no device" : name->second.c_str(),
                driver.manifest.c_str());
  }
  std::printf("\n%s", FormatReport(settings, cells).c_str());
  return 0;
}

}  // namespace
}  // namespace bench

int main(int argc, char** argv) {
  bench::Options options;
  CLI::App app{
      "vksim-bench: Vulkan compute workloads on vksim and lavapipe side by side (issue 5)"};
  app.add_option("--reps", options.reps, "child processes per (workload, driver, threads)")
      ->check(CLI::PositiveNumber);
  app.add_option("--filter", options.filter, "run only workloads matching this regex");
  app.add_option("--threads", options.threads,
                 "worker threads (VKSIM_THREADS, LP_NUM_THREADS); 0: all cores");
  app.add_flag("--quick", options.quick, "small problem sizes (CI)");
  app.add_flag("--markdown", options.markdown, "print markdown tables (docs/performance.md)");
  app.add_flag("!--no-scaling", options.scaling, "skip the 1-thread runs");
  app.add_option("--inner", options.inner, "submissions per child, the first a warm-up")
      ->check(CLI::PositiveNumber);
  app.add_option("--budget-ms", options.budget_ms,
                 "stop a child's timed submissions after this many milliseconds");
  app.add_option("--timeout", options.timeout_s, "seconds before a child is killed");
  app.add_option("--shader-dir", options.shader_dir, "where the compiled .comp.spv files are");
  app.add_option("--driver", options.driver_overrides,
                 "name=manifest: add or replace a driver; name= drops it");
  app.add_option("--baseline", options.baseline, "driver the ratio column divides by");
  app.add_flag("--list", options.list, "list the workloads and exit");
  app.add_option("--child", options.child, "internal: run one workload in this process")->group("");
  CLI11_PARSE(app, argc, argv);

  if (!options.child.empty()) return bench::RunChildMode(options);
  if (options.list) {
    for (const bench::WorkloadInfo& info : bench::Workloads()) {
      std::printf("%-16s %s\n", info.name, info.what);
    }
    return 0;
  }
  try {
    return bench::RunParent(options);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "vksim-bench: %s\n", error.what());
    return 1;
  }
}
