#include "simt/machine_config.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

namespace vksim::simt {
namespace {

uint64_t ReadEnv(const char* name, uint64_t fallback, bool (*valid)(uint64_t)) {
  const char* text = std::getenv(name);
  if (text == nullptr || *text == '\0') return fallback;
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text, &end, 0);
  if (end == text || *end != '\0' || !valid(value)) {
    std::fprintf(stderr, "vksim: ignoring %s=%s (invalid), using %llu\n", name, text,
                 static_cast<unsigned long long>(fallback));
    return fallback;
  }
  return value;
}

}  // namespace

bool IsValidWarpWidth(uint32_t width) {
  return width >= 4 && width <= 64 && (width & (width - 1)) == 0;
}

const MachineConfig& DefaultMachineConfig() {
  static const MachineConfig config = [] {
    MachineConfig c;
    c.warp_width = static_cast<uint32_t>(ReadEnv("VKSIM_WARP_SIZE", 32, [](uint64_t v) {
      return v <= 64 && IsValidWarpWidth(static_cast<uint32_t>(v));
    }));
    c.worker_threads = static_cast<uint32_t>(
        ReadEnv("VKSIM_THREADS", 0, [](uint64_t v) { return v >= 1 && v <= 1024; }));
    if (c.worker_threads == 0) c.worker_threads = std::max(1u, std::thread::hardware_concurrency());
    c.instruction_budget =
        ReadEnv("VKSIM_INSTRUCTION_BUDGET", c.instruction_budget, [](uint64_t v) { return v > 0; });
    c.workgroup_budget_per_warp =
        ReadEnv("VKSIM_WORKGROUP_BUDGET", c.workgroup_budget_per_warp, [](uint64_t v) { return v > 0; });
    if (const char* robust = std::getenv("VKSIM_ROBUST_ACCESS"); robust != nullptr && *robust != '\0') {
      const std::string value = robust;
      if (value == "fault") {
        c.fault_on_out_of_bounds = true;
      } else if (value != "contain") {
        std::fprintf(stderr, "vksim: ignoring VKSIM_ROBUST_ACCESS=%s (use contain or fault)\n", robust);
      }
    }
    if (const char* precision = std::getenv("VKSIM_PRECISION"); precision != nullptr && *precision != '\0') {
      const std::string value = precision;
      if (value == "fast") {
        c.precision = Precision::kFast;
      } else if (value != "precise") {
        std::fprintf(stderr, "vksim: ignoring VKSIM_PRECISION=%s (use precise or fast)\n", precision);
      }
    }
    return c;
  }();
  return config;
}

}  // namespace vksim::simt
