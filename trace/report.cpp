// The listing, JSON and HTML outputs (report.h), all three from RowsByLine's rows.
#include "trace/report.h"

#include "trace/glsl_rendering.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <map>

namespace vksim::trace {
namespace {

std::string Printf(const char* format, auto... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, format, args...);
  return buffer;
}

std::string Percent(double fraction) { return Printf("%.2f%%", 100.0 * fraction); }

std::string Dims(const simt::Dim3& d) { return Printf("%ux%ux%u", d.x, d.y, d.z); }

std::string LocationName(const ProgramListing& listing, const SourceLocation& location) {
  if (!location.known()) return "";
  const std::string& file = listing.source.files()[location.file].name;
  return (file.empty() ? std::string("<source>") : file) + ":" + std::to_string(location.line);
}

// What a row shows as its text: the source line, or the instruction's disassembly.
std::string RowText(const ProgramListing& listing, const ListingRow& row) {
  if (row.location.known()) return std::string(listing.source.LineText(row.location));
  const uint32_t index = row.instructions.front();
  return index < listing.instructions.size() ? listing.instructions[index].text : "";
}

double Efficiency(uint64_t lanes, uint64_t executions, uint32_t width) {
  return executions == 0 ? 0.0 : static_cast<double>(lanes) / (static_cast<double>(executions) * width);
}

// Row indices with executions, hottest first; ties keep source order.
std::vector<size_t> Hottest(const std::vector<ListingRow>& rows) {
  std::vector<size_t> order;
  for (size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].counters.executions != 0) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return rows[a].counters.executions > rows[b].counters.executions; });
  return order;
}

nlohmann::json MemoryJson(const MemoryCounters& m) {
  return {{"warp_accesses", m.warp_accesses},
          {"lane_accesses", m.lane_accesses},
          {"out_of_bounds_lanes", m.out_of_bounds_lanes},
          {"loads", m.loads},
          {"stores", m.stores},
          {"atomics", m.atomics},
          {"bytes", m.bytes},
          {"sectors", m.sectors},
          {"wavefronts", m.wavefronts},
          {"bank_conflicts", m.bank_conflicts},
          {"atomic_lanes", m.atomic_lanes},
          {"contended_atomic_lanes", m.contended_atomic_lanes}};
}

nlohmann::json CountersJson(const InstructionCounters& c, uint32_t width) {
  return {{"warp_instructions", c.executions},
          {"lane_instructions", c.active_lanes},
          {"simd_efficiency", Efficiency(c.active_lanes, c.executions, width)},
          {"divergent_branches", c.divergences},
          {"divergent_paths", c.divergent_paths},
          {"reconvergences", c.reconvergences},
          {"barrier_arrivals", c.barrier_arrivals},
          {"memory", MemoryJson(c.memory)}};
}

std::string HtmlEscape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out.push_back(c);
    }
  }
  return out;
}

// A heat colour for `count` of `hottest`: white through yellow to red, on a log scale so that
// a loop body a thousand times hotter than the prologue does not wash everything else out.
std::string HeatColour(uint64_t count, uint64_t hottest) {
  if (count == 0 || hottest == 0) return "#ffffff";
  const double t = std::log1p(static_cast<double>(count)) / std::log1p(static_cast<double>(hottest));
  const int green = static_cast<int>(std::lround(255.0 - 200.0 * t));
  const int blue = static_cast<int>(std::lround(220.0 * (1.0 - std::min(1.0, 2.0 * t))));
  return Printf("#ff%02x%02x", green, blue);
}

}  // namespace

ProgramListing ListProgram(const spirv_exec::Program& program) {
  ProgramListing listing;
  static_cast<spirv_exec::ProgramDescription&>(listing) = spirv_exec::DescribeProgram(program);
  if (!listing.source.has_lines()) RenderGlsl(listing.words, listing.glsl, listing.glsl_error);
  return listing;
}

ProgramListing ListPtxProgram(const ptx_exec::Program& program, std::string_view ptx_text) {
  ProgramListing listing;
  const ptx_exec::PtxProgramInfo& info = ptx_exec::GetPtxProgramInfo(program);
  listing.name = info.entry_point + ".ptx";
  listing.entry_point = info.entry_point;
  listing.source = spirv_exec::SourceMap::FromText(listing.name, ptx_text);
  const std::vector<ptx_exec::PtxInstructionSource>& sources = ptx_exec::DescribePtxInstructions(program);
  for (uint32_t i = 0; i < sources.size(); ++i) {
    spirv_exec::InstructionDescription d;
    d.index = i;
    d.text = sources[i].text;
    if (sources[i].line != 0) d.location = SourceLocation{0, sources[i].line};
    listing.instructions.push_back(std::move(d));
  }
  return listing;
}

double ListingRow::SimdEfficiency(uint32_t warp_width) const {
  return Efficiency(counters.active_lanes, counters.executions, warp_width);
}

std::vector<ListingRow> RowsByLine(const ProgramListing& listing, const DispatchStatistics& stats) {
  std::map<SourceLocation, ListingRow> lines;
  std::vector<ListingRow> unlined;
  const size_t count = std::max(listing.instructions.size(), stats.instructions.size());
  for (uint32_t i = 0; i < count; ++i) {
    const SourceLocation location = i < listing.instructions.size() ? listing.instructions[i].location : SourceLocation{};
    const InstructionCounters counters = i < stats.instructions.size() ? stats.instructions[i] : InstructionCounters{};
    if (location.known()) {
      ListingRow& row = lines[location];
      row.location = location;
      row.instructions.push_back(i);
      row.counters.Add(counters);
    } else {
      ListingRow row;
      row.instructions.push_back(i);
      row.counters = counters;
      unlined.push_back(std::move(row));
    }
  }
  std::vector<ListingRow> rows;
  for (auto& [location, row] : lines) rows.push_back(std::move(row));
  for (ListingRow& row : unlined) rows.push_back(std::move(row));
  return rows;
}

std::string FormatListing(const ProgramListing& listing, const DispatchDescription& dispatch,
                          const DispatchStatistics& stats, size_t max_rows) {
  const InstructionCounters& t = stats.totals;
  std::string out;
  out += "shader " + listing.name + " (entry point " + listing.entry_point + ")";
  if (!dispatch.label.empty()) out += ", " + dispatch.label;
  out += "\n";
  out += "grid " + Dims(dispatch.group_count) + " workgroups of " + Dims(dispatch.workgroup_size) +
         ", warp width " + std::to_string(stats.warp_width) + ", " + std::to_string(stats.warps.size()) + " warps\n";
  out += Printf("warp instructions %" PRIu64 ", lane instructions %" PRIu64 ", SIMD efficiency %s\n", t.executions,
                t.active_lanes, Percent(stats.SimdEfficiency()).c_str());
  out += Printf("divergent branches %" PRIu64 " (%" PRIu64 " paths), reconvergences %" PRIu64
                ", barrier arrivals %" PRIu64 "\n",
                t.divergences, t.divergent_paths, t.reconvergences, t.barrier_arrivals);
  out += Printf("%-15s %10s %10s %12s %10s %10s %10s %8s %10s %8s\n", "memory", "accesses", "lanes", "bytes",
                "sectors", "wavefronts", "conflicts", "atomics", "contended", "oob");
  for (size_t k = 0; k < kMemorySpaceCount; ++k) {
    const MemoryCounters& m = stats.spaces[k];
    if (m.warp_accesses == 0) continue;
    out += Printf("%-15s %10" PRIu64 " %10" PRIu64 " %12" PRIu64 " %10" PRIu64 " %10" PRIu64 " %10" PRIu64
                  " %8" PRIu64 " %10" PRIu64 " %8" PRIu64 "\n",
                  std::string(SpaceName(kMemorySpaces[k])).c_str(), m.warp_accesses, m.lane_accesses, m.bytes,
                  m.sectors, m.wavefronts, m.bank_conflicts, m.atomics, m.contended_atomic_lanes,
                  m.out_of_bounds_lanes);
  }
  const std::vector<ListingRow> rows = RowsByLine(listing, stats);
  std::vector<size_t> order = Hottest(rows);
  if (max_rows != 0 && order.size() > max_rows) order.resize(max_rows);
  out += listing.source.has_lines() ? "\nsource lines, hottest first:\n" : "\nSPIR-V instructions, hottest first:\n";
  out += Printf("%12s %7s %7s %8s %9s %5s  %-22s %s\n", "warp-instr", "share", "simd", "sectors", "conflicts", "div",
                "where", "text");
  for (size_t i : order) {
    const ListingRow& row = rows[i];
    const InstructionCounters& c = row.counters;
    const std::string where = row.location.known()
                                  ? LocationName(listing, row.location)
                                  : "%" + std::to_string(row.instructions.front());
    out += Printf("%12" PRIu64 " %7s %7s %8" PRIu64 " %9" PRIu64 " %5" PRIu64 "  %-22s ", c.executions,
                  Percent(t.executions == 0 ? 0.0 : static_cast<double>(c.executions) / static_cast<double>(t.executions)).c_str(),
                  Percent(row.SimdEfficiency(stats.warp_width)).c_str(), c.memory.sectors, c.memory.bank_conflicts,
                  c.divergences, where.c_str());
    out += RowText(listing, row) + "\n";
  }
  return out;
}

nlohmann::json StatisticsJson(const ProgramListing& listing, const DispatchDescription& dispatch,
                              const DispatchStatistics& stats) {
  nlohmann::json j;
  j["shader"] = listing.name;
  j["entry_point"] = listing.entry_point;
  j["dispatch"] = {{"label", dispatch.label},
                   {"group_count", {dispatch.group_count.x, dispatch.group_count.y, dispatch.group_count.z}},
                   {"workgroup_size", {dispatch.workgroup_size.x, dispatch.workgroup_size.y, dispatch.workgroup_size.z}},
                   {"warp_width", stats.warp_width}};
  j["totals"] = CountersJson(stats.totals, stats.warp_width);
  nlohmann::json spaces = nlohmann::json::object();
  for (size_t k = 0; k < kMemorySpaceCount; ++k) spaces[std::string(SpaceName(kMemorySpaces[k]))] = MemoryJson(stats.spaces[k]);
  j["memory"] = spaces;
  nlohmann::json files = nlohmann::json::array();
  for (const SourceFile& f : listing.source.files()) files.push_back({{"name", f.name}, {"lines", f.lines.size()}});
  j["files"] = files;
  nlohmann::json lines = nlohmann::json::array();
  for (const ListingRow& row : RowsByLine(listing, stats)) {
    if (!row.location.known()) continue;
    nlohmann::json r = CountersJson(row.counters, stats.warp_width);
    r["file"] = row.location.file;
    r["line"] = row.location.line;
    r["source"] = std::string(listing.source.LineText(row.location));
    r["instructions"] = row.instructions;
    lines.push_back(std::move(r));
  }
  j["lines"] = lines;
  nlohmann::json instructions = nlohmann::json::array();
  for (uint32_t i = 0; i < stats.instructions.size(); ++i) {
    nlohmann::json r = CountersJson(stats.instructions[i], stats.warp_width);
    r["index"] = i;
    if (i < listing.instructions.size()) {
      const spirv_exec::InstructionDescription& li = listing.instructions[i];
      r["word_offset"] = li.word_offset;
      r["opcode"] = li.opcode;
      r["text"] = li.text;
      if (li.location.known()) {
        r["file"] = li.location.file;
        r["line"] = li.location.line;
      }
    }
    instructions.push_back(std::move(r));
  }
  j["instructions"] = instructions;
  nlohmann::json warps = nlohmann::json::array();
  for (const auto& [key, w] : stats.warps) {
    warps.push_back({{"workgroup", {key.x, key.y, key.z}},
                     {"warp", key.warp},
                     {"warp_instructions", w.instructions},
                     {"lane_instructions", w.active_lanes},
                     {"simd_efficiency", Efficiency(w.active_lanes, w.instructions, stats.warp_width)},
                     {"divergent_branches", w.divergences},
                     {"barrier_arrivals", w.barrier_arrivals}});
  }
  j["warps"] = warps;
  return j;
}

std::string FormatHtml(const ProgramListing& listing, const DispatchDescription& dispatch,
                       const DispatchStatistics& stats) {
  const std::vector<ListingRow> rows = RowsByLine(listing, stats);
  uint64_t hottest = 0;
  for (const ListingRow& row : rows) hottest = std::max(hottest, row.counters.executions);
  const InstructionCounters& t = stats.totals;
  std::string h;
  h += "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>vksim trace: " + HtmlEscape(listing.name) +
       "</title>\n<style>\n"
       "body{font-family:sans-serif;margin:1.5em;color:#222}\n"
       "table{border-collapse:collapse;margin:0.5em 0 1.5em 0}\n"
       "td,th{padding:1px 8px;text-align:right;font-size:13px}\n"
       "th{background:#eee;border-bottom:1px solid #999}\n"
       "td.src{text-align:left;font-family:monospace;white-space:pre}\n"
       "td.ln{color:#333;font-family:monospace}\n"
       ".legend span{display:inline-block;width:3em;text-align:center;font-size:12px}\n"
       "pre{background:#f6f6f6;padding:0.6em;font-size:12px}\n"
       "</style></head><body>\n";
  h += "<h1>vksim trace: " + HtmlEscape(listing.name) + " <small>(" + HtmlEscape(listing.entry_point) + ")</small></h1>\n";
  h += "<p>" + HtmlEscape(dispatch.label) + " grid " + Dims(dispatch.group_count) + " workgroups of " +
       Dims(dispatch.workgroup_size) + ", warp width " + std::to_string(stats.warp_width) + ", " +
       std::to_string(stats.warps.size()) + " warps.</p>\n";
  h += Printf("<p>warp instructions <b>%" PRIu64 "</b>, lane instructions <b>%" PRIu64
              "</b>, SIMD efficiency <b>%s</b>, divergent branches <b>%" PRIu64 "</b>, barrier arrivals <b>%" PRIu64
              "</b></p>\n",
              t.executions, t.active_lanes, Percent(stats.SimdEfficiency()).c_str(), t.divergences, t.barrier_arrivals);
  h += "<table><tr><th>memory</th><th>accesses</th><th>lanes</th><th>bytes</th><th>sectors</th><th>wavefronts</th>"
       "<th>bank conflicts</th><th>atomics</th><th>contended lanes</th><th>out of bounds</th></tr>\n";
  for (size_t k = 0; k < kMemorySpaceCount; ++k) {
    const MemoryCounters& m = stats.spaces[k];
    if (m.warp_accesses == 0) continue;
    h += Printf("<tr><td>%s</td><td>%" PRIu64 "</td><td>%" PRIu64 "</td><td>%" PRIu64 "</td><td>%" PRIu64
                "</td><td>%" PRIu64 "</td><td>%" PRIu64 "</td><td>%" PRIu64 "</td><td>%" PRIu64 "</td><td>%" PRIu64
                "</td></tr>\n",
                std::string(SpaceName(kMemorySpaces[k])).c_str(), m.warp_accesses, m.lane_accesses, m.bytes, m.sectors,
                m.wavefronts, m.bank_conflicts, m.atomics, m.contended_atomic_lanes, m.out_of_bounds_lanes);
  }
  h += "</table>\n<p class=\"legend\">heat (warp instructions, log scale): ";
  for (int i = 0; i <= 4; ++i) {
    const uint64_t v = hottest == 0 ? 0 : static_cast<uint64_t>(std::pow(static_cast<double>(hottest), i / 4.0));
    h += "<span style=\"background:" + HeatColour(i == 0 ? 0 : v, hottest) + "\">" + std::to_string(i == 0 ? 0 : v) + "</span>";
  }
  h += "</p>\n";
  auto row_cells = [&](const ListingRow* row) {
    if (row == nullptr || row->counters.executions == 0) return std::string("<td></td><td></td><td></td><td></td><td></td>");
    const InstructionCounters& c = row->counters;
    return Printf("<td>%" PRIu64 "</td><td>%s</td><td>%" PRIu64 "</td><td>%" PRIu64 "</td><td>%" PRIu64 "</td>",
                  c.executions, Percent(row->SimdEfficiency(stats.warp_width)).c_str(), c.memory.sectors,
                  c.memory.bank_conflicts, c.divergences);
  };
  const char* header = "<tr><th>line</th><th>warp instr.</th><th>SIMD eff.</th><th>sectors</th><th>bank conflicts</th>"
                       "<th>divergent</th><th style=\"text-align:left\">source</th></tr>\n";
  // Every file that has text: each line in order, coloured by its heat.
  std::map<SourceLocation, const ListingRow*> by_location;
  for (const ListingRow& row : rows) {
    if (row.location.known()) by_location[row.location] = &row;
  }
  for (uint32_t f = 0; f < listing.source.files().size(); ++f) {
    const SourceFile& file = listing.source.files()[f];
    if (file.lines.empty()) continue;
    h += "<h2>" + HtmlEscape(file.name.empty() ? "source" : file.name) + "</h2>\n<table>" + header;
    for (uint32_t l = 1; l <= file.lines.size(); ++l) {
      auto it = by_location.find(SourceLocation{f, l});
      const ListingRow* row = it == by_location.end() ? nullptr : it->second;
      const uint64_t count = row == nullptr ? 0 : row->counters.executions;
      h += "<tr style=\"background:" + HeatColour(count, hottest) + "\"><td class=\"ln\">" + std::to_string(l) + "</td>" +
           row_cells(row) + "<td class=\"src\">" + HtmlEscape(file.lines[l - 1]) + "</td></tr>\n";
    }
    h += "</table>\n";
  }
  // Instructions without a source line (all of them for a module without debug information).
  bool any_unlined = false;
  for (const ListingRow& row : rows) any_unlined = any_unlined || !row.location.known();
  if (any_unlined) {
    h += std::string("<h2>SPIR-V instructions") + (listing.source.has_lines() ? " without a source line" : "") +
         "</h2>\n<table>" + header;
    for (const ListingRow& row : rows) {
      if (row.location.known()) continue;
      const uint32_t index = row.instructions.front();
      h += "<tr style=\"background:" + HeatColour(row.counters.executions, hottest) + "\"><td class=\"ln\">%" +
           std::to_string(index) + "</td>" + row_cells(&row) + "<td class=\"src\">" + HtmlEscape(RowText(listing, row)) +
           "</td></tr>\n";
    }
    h += "</table>\n";
  }
  if (!listing.source.has_lines()) {
    h += "<h2>GLSL rendering (SPIRV-Cross)</h2>\n<pre>" +
         HtmlEscape(listing.glsl.empty() ? listing.glsl_error : listing.glsl) + "</pre>\n";
  }
  h += "</body></html>\n";
  return h;
}

}  // namespace vksim::trace
