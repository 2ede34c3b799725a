// The bounded instruction trace (instruction_trace.h).
#include "trace/instruction_trace.h"

#include <algorithm>
#include <charconv>
#include <cinttypes>
#include <cstdio>
#include <cstring>

namespace vksim::trace {
namespace {


std::string FormatValue(uint64_t bits, uint8_t size, bool is_float) {
  char text[64];
  if (is_float && size == 4) {
    float f = 0;
    const auto b = static_cast<uint32_t>(bits);
    std::memcpy(&f, &b, 4);
    std::snprintf(text, sizeof text, "%.9g", static_cast<double>(f));
  } else if (is_float && size == 8) {
    double d = 0;
    std::memcpy(&d, &bits, 8);
    std::snprintf(text, sizeof text, "%.17g", d);
  } else {
    std::snprintf(text, sizeof text, "%" PRIu64, bits);
  }
  return text;
}

// "  | store root 2: l0@16=7 l1@20=oob": each lane's offset and the value there afterwards (an
// unsigned little-endian integer up to 8 bytes, hex bytes beyond; "?" where it was not read
// back, e.g. image texels).
std::string FormatAccess(const InstructionTrace::Access& a) {
  const char* kind = a.kind == simt::MemoryAccessKind::kLoad    ? "load"
                     : a.kind == simt::MemoryAccessKind::kStore ? "store"
                                                                : "atomic";
  std::string out = std::string("  | ") + kind;
  out += a.root == simt::kMixedRoots ? std::string(" mixed roots:") : " root " + std::to_string(a.root) + ":";
  for (size_t i = 0; i < a.lanes.size(); ++i) {
    out += " l" + std::to_string(a.lanes[i]) + "@" + std::to_string(a.offsets[i]) + "=";
    if (((a.out_of_bounds >> a.lanes[i]) & 1) != 0) {
      out += "oob";
      continue;
    }
    if (((a.valued >> a.lanes[i]) & 1) == 0) {
      out += "?";
      continue;
    }
    const std::byte* v = a.values.data() + i * a.bytes_per_lane;
    if (a.bytes_per_lane <= 8) {
      uint64_t bits = 0;
      std::memcpy(&bits, v, a.bytes_per_lane);
      out += std::to_string(bits);
    } else {
      char hex[3];
      out += "0x";
      for (uint32_t b = a.bytes_per_lane; b-- > 0;) {
        std::snprintf(hex, sizeof hex, "%02x", static_cast<unsigned>(v[b]));
        out += hex;
      }
    }
  }
  return out;
}

}  // namespace

InstructionTrace::InstructionTrace(const ProgramListing& listing, uint32_t warp_width, TraceSelection selection)
    : listing_(listing), width_(warp_width), selection_(std::move(selection)) {}

bool InstructionTrace::Selected(const WarpKey& key) const {
  return selection_.warps.empty() ||
         std::find(selection_.warps.begin(), selection_.warps.end(), key) != selection_.warps.end();
}

InstructionTrace::WarpTrace* InstructionTrace::Find(const simt::WarpId& warp) {
  const WarpKey key = WarpKey::Of(warp);
  if (!Selected(key)) return nullptr;
  std::lock_guard<std::mutex> lock(mutex_);
  return &warps_[key];
}

// The record of `instruction` that this warp is running, if it is kept (an event after it).
InstructionTrace::Record* InstructionTrace::CurrentRecord(const simt::WarpId& warp, uint32_t instruction) {
  WarpTrace* t = Find(warp);
  if (t == nullptr || t->records.empty() || t->dropped != 0) return nullptr;
  Record& r = t->records.back();
  return r.instruction == instruction ? &r : nullptr;
}

void InstructionTrace::OnInstruction(const simt::WarpId& warp, uint32_t instruction, simt::LaneMask active) {
  WarpTrace* t = Find(warp);
  if (t == nullptr) return;
  if (t->records.size() >= selection_.max_records) {
    ++t->dropped;
    return;
  }
  t->records.push_back(Record{instruction, active, {}});
}

void InstructionTrace::OnRegisters(const simt::WarpId& warp, uint32_t instruction, simt::LaneMask active,
                                   const std::byte* registers) {
  if (instruction >= listing_.instructions.size() || !listing_.instructions[instruction].result.present) return;
  Record* current = CurrentRecord(warp, instruction);
  if (current == nullptr) return;
  Record& r = *current;
  const spirv_exec::RegisterSlot& result = listing_.instructions[instruction].result;
  uint32_t prefix = 0;
  std::vector<uint32_t> prefixes;
  for (uint8_t size : result.leaf_sizes) {
    prefixes.push_back(prefix);
    prefix += size;
  }
  simt::ForEachLane(active & selection_.lanes, [&](uint32_t lane) {
    for (size_t k = 0; k < result.leaf_sizes.size(); ++k) {
      uint64_t bits = 0;
      const uint8_t size = result.leaf_sizes[k];
      std::memcpy(&bits, registers + result.offset + size_t{prefixes[k]} * width_ + size_t{lane} * size, size);
      r.values.push_back(bits);
    }
  });
}

void InstructionTrace::OnMemoryAccess(const simt::WarpId& warp, uint32_t instruction,
                                      const simt::MemoryAccess& access) {
  Record* r = CurrentRecord(warp, instruction);
  if (r == nullptr) return;
  Access a;
  a.kind = access.kind;
  a.root = access.root;
  a.bytes_per_lane = access.bytes_per_lane;
  a.out_of_bounds = access.out_of_bounds;
  a.valued = access.valued;
  simt::ForEachLane(access.lanes & selection_.lanes, [&](uint32_t lane) {
    a.lanes.push_back(lane);
    a.offsets.push_back(lane < access.offsets.size() ? access.offsets[lane] : 0);
    const size_t at = size_t{lane} * access.bytes_per_lane;
    for (uint32_t b = 0; b < access.bytes_per_lane; ++b) {
      a.values.push_back(at + b < access.values.size() ? access.values[at + b] : std::byte{0});
    }
  });
  r->accesses.push_back(std::move(a));
}

std::string InstructionTrace::Format() const {
  const ProgramListing& listing = listing_;
  std::string out;
  char head[160];
  for (const auto& [key, t] : warps_) {
    for (const Record& r : t.records) {
      std::snprintf(head, sizeof head, "wg(%u,%u,%u) warp %u  %%%-5u [%0*" PRIx64 "] ", key.x, key.y, key.z, key.warp,
                    r.instruction, static_cast<int>((width_ + 3) / 4), r.active);
      out += head;
      if (r.instruction < listing.instructions.size()) out += listing.instructions[r.instruction].text;
      if (!r.values.empty() && r.instruction < listing.instructions.size()) {
        const spirv_exec::RegisterSlot& result = listing.instructions[r.instruction].result;
        out += "  |";
        size_t v = 0;
        simt::ForEachLane(r.active & selection_.lanes, [&](uint32_t lane) {
          out += " l" + std::to_string(lane) + "=";
          if (result.leaf_sizes.size() > 1) out += "(";
          for (size_t k = 0; k < result.leaf_sizes.size() && v < r.values.size(); ++k, ++v) {
            if (k != 0) out += ",";
            out += FormatValue(r.values[v], result.leaf_sizes[k], result.is_float);
          }
          if (result.leaf_sizes.size() > 1) out += ")";
        });
      }
      for (const Access& a : r.accesses) out += FormatAccess(a);
      out += "\n";
    }
    if (t.dropped != 0) {
      std::snprintf(head, sizeof head, "wg(%u,%u,%u) warp %u  ... %" PRIu64 " more instructions not kept\n", key.x,
                    key.y, key.z, key.warp, t.dropped);
      out += head;
    }
  }
  return out;
}

bool ParseWarpKey(std::string_view text, WarpKey& key) {
  const size_t colon = text.find(':');
  if (colon == std::string_view::npos) return false;
  uint32_t v[4] = {0, 0, 0, 0};
  std::string_view group = text.substr(0, colon);
  for (int i = 0; i < 3; ++i) {
    const size_t comma = group.find(',');
    const std::string_view part = group.substr(0, comma);
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v[i]);
    if (part.empty() || ec != std::errc() || end != part.data() + part.size()) return false;
    if (comma == std::string_view::npos) {
      group = {};
      break;
    }
    group = group.substr(comma + 1);
    if (i == 2) return false;
  }
  if (!group.empty()) return false;
  const std::string_view warp = text.substr(colon + 1);
  const auto [end, ec] = std::from_chars(warp.data(), warp.data() + warp.size(), v[3]);
  if (warp.empty() || ec != std::errc() || end != warp.data() + warp.size()) return false;
  key = WarpKey{v[2], v[1], v[0], v[3]};
  return true;
}

}  // namespace vksim::trace
