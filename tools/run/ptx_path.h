// vksim-run on the PTX path (--executor ptx|both): the shader translated by spirv_to_ptx, built
// by ptx_exec and launched with vksim-run's buffers bound to the kernel's parameters as the ICD
// binds them (docs/ptx.md), so the trace reports show per-PTX-line statistics; and, for both
// paths, the two dispatches' statistics side by side.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "ptx_exec/program.h"
#include "spirv_to_ptx/translate.h"
#include "tools/run/runner.h"
#include "trace/statistics.h"

namespace vksim::run {

struct PtxKernel {
  spirv_to_ptx::Translation translation;
  std::shared_ptr<const ptx_exec::Program> program;
  std::string error;  // why the shader cannot run on the PTX path
};

PtxKernel BuildPtxKernel(std::span<const uint32_t> words, const RunOptions& options);

// Launches the kernel over options.groups with `contents` (one per options.buffers entry) bound.
// Returns "" or why it could not run (a fault is a description, as the SPIR-V path's).
std::string RunPtxKernelOn(const PtxKernel& kernel, const RunOptions& options,
                           std::vector<std::vector<std::byte>>& contents, simt::Observer* observer);

// The two paths' figures of the same dispatch, one row per figure, and per buffer whether both
// paths left the same bytes.
std::string FormatPathComparison(const trace::DispatchStatistics& spirv, const trace::DispatchStatistics& ptx,
                                 const std::vector<std::string>& buffer_results);

}  // namespace vksim::run
