// vksim-accuracy-bench: run time against error (issue 6, item 3). Five math-heavy fp32 compute
// workloads (an n-body step, Black-Scholes, a long dot product, a 2-D FFT, Jacobi sweeps) run on
// each driver configuration (vksim precise, vksim fast, lavapipe, and any --driver given), each
// in its own child process selected by VK_DRIVER_FILES (and VKSIM_PRECISION for vksim), with
// bench/side_by_side's child-process runner and Vulkan harness. Every child times its
// submissions and measures its first result against a reference computed on the CPU in long
// double from the same fp32 inputs and constants, so the error is the arithmetic's alone (not
// the algorithm's: the reference runs the same algorithm, exactly enough). The parent prints a
// table and writes docs/accuracy-vs-time.md and an SVG plot of error against time.
//
//   vksim-accuracy-bench [--markdown FILE] [--svg FILE] [--svg-link NAME] [--reps N]
//                        [--only NAME] [--driver NAME=MANIFEST[,precise|fast]]... [--no-default-drivers]
//                        [--extra NAME=TABLE]
//
// --extra adds a column measured elsewhere: TABLE is this program's own printed table with one
// configuration (tests/accuracy/run_on_nvidia.sh runs it on the GPU machine). By default
// bench/accuracy/nvidia_h100.txt, when it exists, is added as "NVIDIA H100".
//
// Child protocol (stdout): "device <name>", "run_ms <ms>" per submission (the first is the
// warm-up whose result is measured), "error <relative error>", or "fail <message>".
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>
#include <thread>
#include <string>
#include <vector>

#include "accuracy/workloads.h"
#include "side_by_side/child_process.h"
#include "side_by_side/vulkan_harness.h"

#ifndef VKSIM_ACC_BENCH_SHADER_DIR
#define VKSIM_ACC_BENCH_SHADER_DIR "shaders"
#endif
#ifndef VKSIM_ACC_BENCH_SOURCE_DIR
#define VKSIM_ACC_BENCH_SOURCE_DIR "bench/accuracy"
#endif
#ifndef VKSIM_ACC_BENCH_VKSIM_MANIFEST
#define VKSIM_ACC_BENCH_VKSIM_MANIFEST "vksim_icd.json"
#endif

namespace {

using bench::Harness;
using bench::HostBuffer;
using LD = long double;

// ---- workloads (child side): accuracy/workloads.h -------------------------------------------

using accuracy::Prepared;
using accuracy::WorkloadInfo;
using accuracy::Workloads;

int RunChildMode(const std::string& workload, const std::string& shader_dir, int reps, double budget_ms) {
  try {
    Harness harness(shader_dir);
    std::printf("device %s\n", harness.DeviceName().c_str());
    std::fflush(stdout);
    Prepared p = accuracy::Prepare(harness, workload);
    double timed = 0;
    for (int run = 0; run <= reps; ++run) {
      if (p.before_run) p.before_run();
      const double ms = harness.SubmitAndWait(p.commands);
      std::printf("run_ms %.6f\n", ms);
      std::fflush(stdout);
      if (run == 0) std::printf("error %.6e\n", p.error());
      if (run > 0 && (timed += ms) > budget_ms) break;
    }
  } catch (const std::exception& e) {
    std::printf("fail %s\n", e.what());
    return 1;
  }
  return 0;
}

// ---- parent ----------------------------------------------------------------------------------

struct Config {
  std::string name;
  std::string manifest;
  std::string precision;  // VKSIM_PRECISION for the child ("" leaves it unset)
};

struct Cell {
  std::string device, failure;
  double median_ms = NAN, error = NAN;
};

std::string SelfPath() {
  std::error_code ec;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? "vksim-accuracy-bench" : path.string();
}

Cell RunCell(const std::string& workload, const Config& config, const std::string& shader_dir, int reps) {
  std::vector<std::pair<std::string, std::string>> env = {{"VK_DRIVER_FILES", config.manifest},
                                                          {"VK_ICD_FILENAMES", config.manifest}};
  if (!config.precision.empty()) env.push_back({"VKSIM_PRECISION", config.precision});
  const bench::ChildOutcome out =
      bench::RunChild(SelfPath(), {"--child", workload, "--shader-dir", shader_dir, "--reps", std::to_string(reps)},
                      env, 300);
  Cell cell;
  std::vector<double> runs;
  std::istringstream lines(out.stdout_text);
  for (std::string line; std::getline(lines, line);) {
    const size_t sp = line.find(' ');
    const std::string key = line.substr(0, sp), value = sp == std::string::npos ? "" : line.substr(sp + 1);
    if (key == "device") cell.device = value;
    if (key == "run_ms") runs.push_back(std::strtod(value.c_str(), nullptr));
    if (key == "error") cell.error = std::strtod(value.c_str(), nullptr);
    if (key == "fail") cell.failure = value;
  }
  if (out.timed_out) cell.failure = "timeout";
  else if (out.signal != 0) cell.failure = "signal " + std::to_string(out.signal);
  else if (cell.failure.empty() && std::isnan(cell.error)) cell.failure = "no result (exit " + std::to_string(out.exit_code) + ")";
  // The median of the timed runs (the warm-up only when it is the sole run).
  if (runs.size() > 1) runs.erase(runs.begin());
  if (!runs.empty()) {
    std::sort(runs.begin(), runs.end());
    cell.median_ms = runs[runs.size() / 2];
  }
  return cell;
}

std::string Fmt(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

// Error against time, one panel per workload, log-log, one marker per configuration.
std::string Svg(const std::vector<Config>& configs, const std::map<std::pair<std::string, std::string>, Cell>& cells) {
  const char* colors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b"};
  const int pw = 300, ph = 240, ml = 60, mt = 40, gap = 30, legend = 40;
  const int count = static_cast<int>(Workloads().size());
  const int cols = 3, rows = (count + cols - 1) / cols;
  const int width = ml + cols * (pw + gap), height = mt + rows * (ph + mt + gap) + legend;
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) + "\" height=\"" +
                  std::to_string(height) + "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += "<text x=\"" + std::to_string(width / 2) + "\" y=\"18\" text-anchor=\"middle\" font-size=\"14\">"
       "Relative error against run time (fp32, log-log)</text>\n";
  for (int w = 0; w < count; ++w) {
    const std::string name = Workloads()[w].name;
    const int x0 = ml + (w % cols) * (pw + gap), y0 = mt + (w / cols) * (ph + mt + gap);
    // Axis ranges: whole decades around the points.
    double tmin = 1e300, tmax = -1e300, emin = 1e300, emax = -1e300;
    for (const Config& c : configs) {
      const Cell& cell = cells.at({name, c.name});
      if (!cell.failure.empty() || !(cell.median_ms > 0)) continue;
      const double e = std::max(cell.error, 1e-12);
      tmin = std::min(tmin, std::log10(cell.median_ms));
      tmax = std::max(tmax, std::log10(cell.median_ms));
      emin = std::min(emin, std::log10(e));
      emax = std::max(emax, std::log10(e));
    }
    if (tmin > tmax) continue;
    tmin = std::floor(tmin);
    tmax = std::max(std::ceil(tmax), tmin + 1);
    emin = std::floor(emin);
    emax = std::max(std::ceil(emax), emin + 1);
    auto px = [&](double t) { return x0 + (t - tmin) / (tmax - tmin) * pw; };
    auto py = [&](double e) { return y0 + ph - (e - emin) / (emax - emin) * ph; };
    s += "<text x=\"" + std::to_string(x0 + pw / 2) + "\" y=\"" + std::to_string(y0 - 6) +
         "\" text-anchor=\"middle\" font-size=\"13\">" + name + "</text>\n";
    s += "<rect x=\"" + std::to_string(x0) + "\" y=\"" + std::to_string(y0) + "\" width=\"" + std::to_string(pw) +
         "\" height=\"" + std::to_string(ph) + "\" fill=\"none\" stroke=\"black\"/>\n";
    for (double t = tmin; t <= tmax + 1e-9; t += 1) {
      s += "<line x1=\"" + Fmt("%.1f", px(t)) + "\" x2=\"" + Fmt("%.1f", px(t)) + "\" y1=\"" + std::to_string(y0) +
           "\" y2=\"" + std::to_string(y0 + ph) + "\" stroke=\"#ddd\"/>\n";
      s += "<text x=\"" + Fmt("%.1f", px(t)) + "\" y=\"" + std::to_string(y0 + ph + 14) +
           "\" text-anchor=\"middle\">" + Fmt("%g", std::pow(10.0, t)) + " ms</text>\n";
    }
    for (double e = emin; e <= emax + 1e-9; e += 1) {
      s += "<line x1=\"" + std::to_string(x0) + "\" x2=\"" + std::to_string(x0 + pw) + "\" y1=\"" + Fmt("%.1f", py(e)) +
           "\" y2=\"" + Fmt("%.1f", py(e)) + "\" stroke=\"#ddd\"/>\n";
      s += "<text x=\"" + std::to_string(x0 - 4) + "\" y=\"" + Fmt("%.1f", py(e) + 4) + "\" text-anchor=\"end\">1e" +
           std::to_string(static_cast<int>(e)) + "</text>\n";
    }
    for (size_t c = 0; c < configs.size(); ++c) {
      const Cell& cell = cells.at({name, configs[c].name});
      if (!cell.failure.empty() || !(cell.median_ms > 0)) continue;
      s += "<circle cx=\"" + Fmt("%.1f", px(std::log10(cell.median_ms))) + "\" cy=\"" +
           Fmt("%.1f", py(std::log10(std::max(cell.error, 1e-12)))) + "\" r=\"6\" fill=\"" + colors[c % 6] +
           "\" fill-opacity=\"0.8\" stroke=\"black\"><title>" + configs[c].name + ": " + Fmt("%.3g", cell.median_ms) +
           " ms, error " + Fmt("%.3g", cell.error) + "</title></circle>\n";
    }
  }
  const int ly = height - legend / 2;
  for (size_t c = 0; c < configs.size(); ++c) {
    const int lx = ml + static_cast<int>(c) * 170;
    s += "<circle cx=\"" + std::to_string(lx) + "\" cy=\"" + std::to_string(ly) + "\" r=\"6\" fill=\"" + colors[c % 6] +
         "\" stroke=\"black\"/><text x=\"" + std::to_string(lx + 10) + "\" y=\"" + std::to_string(ly + 4) + "\">" +
         configs[c].name + "</text>\n";
  }
  return s + "</svg>\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::string child, shader_dir = VKSIM_ACC_BENCH_SHADER_DIR, markdown, svg, svg_link = "accuracy-vs-time.svg", only;
  int reps = 3;
  bool default_drivers = true;
  std::vector<Config> extra;
  std::vector<std::pair<std::string, std::string>> measured = {
      {"NVIDIA H100", std::string(VKSIM_ACC_BENCH_SOURCE_DIR) + "/nvidia_h100.txt"}};
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (arg == "--child") child = next();
    else if (arg == "--shader-dir") shader_dir = next();
    else if (arg == "--reps") reps = std::max(0, std::stoi(next()));
    else if (arg == "--markdown") markdown = next();
    else if (arg == "--svg") svg = next();
    else if (arg == "--svg-link") svg_link = next();
    else if (arg == "--only") only = next();
    else if (arg == "--no-default-drivers") default_drivers = false;
    else if (arg == "--extra") {
      const std::string spec = next();
      measured = {{spec.substr(0, spec.find('=')), spec.substr(spec.find('=') + 1)}};
    }
    else if (arg == "--driver") {
      // NAME=MANIFEST[,precise|fast]
      const std::string spec = next();
      const size_t eq = spec.find('='), comma = spec.find(',', eq);
      Config c{spec.substr(0, eq), spec.substr(eq + 1, comma == std::string::npos ? std::string::npos : comma - eq - 1),
               comma == std::string::npos ? "" : spec.substr(comma + 1)};
      extra.push_back(c);
    } else {
      std::fprintf(stderr, "usage: %s [--markdown FILE] [--svg FILE] [--reps N] [--only NAME] "
                           "[--driver NAME=MANIFEST[,precise|fast]]... [--no-default-drivers]\n", argv[0]);
      return 2;
    }
  }
  if (!child.empty()) return RunChildMode(child, shader_dir, reps, 5000);

  std::vector<Config> configs;
  if (default_drivers) {
    configs = {{"vksim precise", VKSIM_ACC_BENCH_VKSIM_MANIFEST, "precise"},
               {"vksim fast", VKSIM_ACC_BENCH_VKSIM_MANIFEST, "fast"},
               {"lavapipe", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json", ""}};
  }
  configs.insert(configs.end(), extra.begin(), extra.end());
  std::map<std::pair<std::string, std::string>, Cell> cells;
  std::map<std::string, std::string> devices;
  for (const WorkloadInfo& w : Workloads()) {
    if (!only.empty() && std::string(w.name).find(only) == std::string::npos) continue;
    for (const Config& c : configs) {
      Cell cell = RunCell(w.name, c, shader_dir, reps);
      std::fprintf(stderr, "%-13s %-14s %10.3f ms  error %.3e %s\n", w.name, c.name.c_str(), cell.median_ms, cell.error,
                   cell.failure.c_str());
      if (!cell.device.empty()) devices[c.name] = cell.device;
      cells[{w.name, c.name}] = cell;
    }
  }
  // Columns measured elsewhere: "| workload | ms | error |" rows of a one-configuration table.
  if (default_drivers) {
    for (const auto& [name, path] : measured) {
      std::ifstream file(path);
      if (!file) continue;
      configs.push_back({name, "", ""});
      for (const WorkloadInfo& w : Workloads()) cells[{w.name, name}] = Cell{"", "not measured"};
      for (std::string line; std::getline(file, line);) {
        if (line.rfind("device ", 0) == 0) devices[name] = line.substr(7);
        std::vector<std::string> fields;
        std::istringstream in(line);
        for (std::string f; std::getline(in, f, '|');) {
          f.erase(0, f.find_first_not_of(' '));
          f.erase(f.find_last_not_of(' ') + 1);
          fields.push_back(f);
        }
        if (fields.size() < 4 || cells.count({fields[1], name}) == 0) continue;
        Cell cell;
        cell.median_ms = std::strtod(fields[2].c_str(), nullptr);
        cell.error = std::strtod(fields[3].c_str(), nullptr);
        cells[{fields[1], name}] = cell;
      }
    }
  }
  // Table: one row per workload, time and error per configuration.
  std::string table = "| workload |";
  for (const Config& c : configs) table += " " + c.name + " ms | " + c.name + " error |";
  table += "\n|---|";
  for (size_t c = 0; c < configs.size(); ++c) table += "---:|---:|";
  table += "\n";
  for (const WorkloadInfo& w : Workloads()) {
    if (cells.count({w.name, configs.front().name}) == 0) continue;
    table += std::string("| ") + w.name + " |";
    for (const Config& c : configs) {
      const Cell& cell = cells[{w.name, c.name}];
      if (!cell.failure.empty()) table += " " + cell.failure + " | - |";
      else table += " " + Fmt("%.3g", cell.median_ms) + " | " + Fmt("%.2e", cell.error) + " |";
    }
    table += "\n";
  }
  std::fputs(table.c_str(), stdout);
  if (!svg.empty()) std::ofstream(svg) << Svg(configs, cells);
  if (!markdown.empty()) {
    std::ofstream out(markdown);
    out << "# Run time against error\n\n"
           "Generated by `vksim-accuracy-bench --markdown docs/accuracy-vs-time.md --svg docs/accuracy-vs-time.svg` "
           "(bench/accuracy/, issue 6 item 3); do not edit by hand. Five fp32 compute workloads run on each driver "
           "configuration, each in its own child process (VK_DRIVER_FILES selects the driver, VKSIM_PRECISION "
           "vksim's mode). Time is the median wall time of " << reps << " timed submissions after a warm-up "
           "(vkQueueSubmit to the fence). Error is measured on the warm-up's result against the same algorithm "
           "run on the CPU in long double (x87, 64-bit significand) from the same fp32 inputs and fp32-rounded "
           "constants, so it is the error of the arithmetic alone; fp32's unit roundoff is 6.0e-08.\n\n";
    out << "| workload | what | error measure |\n|---|---|---|\n";
    for (const WorkloadInfo& w : Workloads()) out << "| " << w.name << " | " << w.what << " | " << w.metric << " |\n";
    out << "\nDevices: ";
    bool first = true;
    for (const auto& [name, device] : devices) {
      out << (first ? "" : "; ") << name << " = " << device;
      first = false;
    }
    out << ". Host: " << std::thread::hardware_concurrency() << " hardware threads.\n\n" << table << "\n![error against time](" << svg_link << ")\n";
  }
  return 0;
}
