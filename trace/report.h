// The trace tool's outputs for one dispatch: the annotated listing (source lines, or SPIR-V
// instructions when the module carries no lines, hottest first, with counts, SIMD efficiency
// and memory figures), the JSON of every statistic, and a self-contained HTML report that
// shows the listing as a heat map. All three are computed from the same rows (RowsByLine), so
// they always agree.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "simt/dim3.h"
#include "ptx_exec/program.h"
#include "spirv_exec/introspection.h"
#include "trace/statistics.h"

namespace vksim::trace {

using spirv_exec::SourceFile;
using spirv_exec::SourceLocation;
using spirv_exec::SourceMap;

// A Program described for reports: its instructions by index (spirv_exec/introspection.h) and,
// for a module without source lines, SPIRV-Cross's GLSL rendering of it.
struct ProgramListing : spirv_exec::ProgramDescription {
  std::string glsl;        // empty when the module has lines, or SPIRV-Cross failed
  std::string glsl_error;  // why there is no rendering
};

ProgramListing ListProgram(const spirv_exec::Program& program);
// The PTX path's kernel described the same way: its instructions by the machine's index, each
// on its line of `ptx_text` (the text the program was built from), so statistics are per PTX line.
ProgramListing ListPtxProgram(const ptx_exec::Program& program, std::string_view ptx_text);

struct DispatchDescription {
  std::string label;  // e.g. "dispatch 3 of command buffer 0x..." or the vksim-run command
  simt::Dim3 group_count{1, 1, 1};
  simt::Dim3 workgroup_size{1, 1, 1};
  uint32_t warp_width = 32;
};

// The statistics of one source line, or of one instruction without a line.
struct ListingRow {
  SourceLocation location;            // unknown for an instruction row
  std::vector<uint32_t> instructions;  // Program instruction indices on this row
  InstructionCounters counters;
  double SimdEfficiency(uint32_t warp_width) const;
};

// Rows for every line (and every instruction without a line) that some instruction maps to,
// in source order.
std::vector<ListingRow> RowsByLine(const ProgramListing& listing, const DispatchStatistics& stats);

// The annotated listing as text: totals, memory per space, then rows hottest first (most warp
// instructions; ties in source order). `max_rows` 0: every executed row.
std::string FormatListing(const ProgramListing& listing, const DispatchDescription& dispatch,
                          const DispatchStatistics& stats, size_t max_rows = 0);

nlohmann::json StatisticsJson(const ProgramListing& listing, const DispatchDescription& dispatch,
                              const DispatchStatistics& stats);

std::string FormatHtml(const ProgramListing& listing, const DispatchDescription& dispatch,
                       const DispatchStatistics& stats);

}  // namespace vksim::trace
