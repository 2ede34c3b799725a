// The write log and its comparison (write_log.h).
#include "trace/write_log.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace vksim::trace {

bool WordWrite::Matches(const WordWrite& other) const {
  if (!(target == other.target) || offset != other.offset || bytes != other.bytes || atomic != other.atomic) return false;
  return atomic || value == other.value;
}

WriteLog::WriteLog(BindingOf binding_of, uint64_t max_words) : binding_of_(std::move(binding_of)), max_words_(max_words) {}

void WriteLog::OnMemoryAccess(const simt::WarpId& warp, uint32_t instruction, const simt::MemoryAccess& access) {
  if (access.kind == simt::MemoryAccessKind::kLoad || access.space != simt::MemorySpace::kGlobal) return;
  if (access.root == simt::kMixedRoots) return;
  const std::optional<BindingName> target = binding_of_(access.root);
  if (!target) return;
  const bool atomic = access.kind == simt::MemoryAccessKind::kAtomic;
  std::lock_guard<std::mutex> lock(mutex_);
  if (truncated_) return;
  std::vector<std::vector<WordWrite>>& lanes = lanes_[WarpKey::Of(warp)];
  const simt::LaneMask inside = access.lanes & ~access.out_of_bounds;
  simt::ForEachLane(inside, [&](uint32_t l) {
    if (lanes.size() <= l) lanes.resize(l + 1);
    for (uint32_t at = 0; at < access.bytes_per_lane; at += 4) {
      if (words_ >= max_words_) {
        truncated_ = true;
        return;
      }
      WordWrite w;
      w.instruction = instruction;
      w.target = *target;
      w.offset = access.offsets[l] + at;
      w.bytes = static_cast<uint8_t>(std::min<uint32_t>(4, access.bytes_per_lane - at));
      w.atomic = atomic;
      if (!atomic && ((access.valued >> l) & 1) != 0) {
        std::memcpy(&w.value, access.values.data() + size_t{l} * access.bytes_per_lane + at, w.bytes);
      }
      lanes[l].push_back(w);
      ++words_;
    }
  });
}

std::optional<WriteDifference> FirstWriteDifference(const WriteLog& first, const WriteLog& second) {
  static const std::vector<std::vector<WordWrite>> kNone;
  static const std::vector<WordWrite> kNoWords;
  // Every warp either log knows, in order.
  std::vector<WarpKey> warps;
  for (const auto& [key, lanes] : first.lanes()) warps.push_back(key);
  for (const auto& [key, lanes] : second.lanes()) warps.push_back(key);
  std::sort(warps.begin(), warps.end());
  warps.erase(std::unique(warps.begin(), warps.end()), warps.end());
  for (const WarpKey& key : warps) {
    const auto a_it = first.lanes().find(key), b_it = second.lanes().find(key);
    const auto& a = a_it != first.lanes().end() ? a_it->second : kNone;
    const auto& b = b_it != second.lanes().end() ? b_it->second : kNone;
    for (size_t lane = 0; lane < std::max(a.size(), b.size()); ++lane) {
      const std::vector<WordWrite>& x = lane < a.size() ? a[lane] : kNoWords;
      const std::vector<WordWrite>& y = lane < b.size() ? b[lane] : kNoWords;
      for (size_t k = 0; k < std::max(x.size(), y.size()); ++k) {
        if (k < x.size() && k < y.size() && x[k].Matches(y[k])) continue;
        WriteDifference d;
        d.warp = key;
        d.lane = static_cast<uint32_t>(lane);
        d.position = k;
        if (k < x.size()) d.first = x[k];
        if (k < y.size()) d.second = y[k];
        return d;
      }
    }
  }
  return std::nullopt;
}

namespace {

std::string Describe(const std::optional<WordWrite>& w, const ProgramListing& listing, const std::string& name) {
  if (!w) return name + " wrote no more words";
  char text[160];
  if (w->atomic) {
    std::snprintf(text, sizeof text, "%s: atomic on set %u binding %u offset %llu", name.c_str(), w->target.set,
                  w->target.binding, static_cast<unsigned long long>(w->offset));
  } else {
    std::snprintf(text, sizeof text, "%s wrote 0x%0*x to set %u binding %u offset %llu", name.c_str(), 2 * w->bytes,
                  w->value, w->target.set, w->target.binding, static_cast<unsigned long long>(w->offset));
  }
  std::string out = text;
  if (w->instruction < listing.instructions.size()) {
    const spirv_exec::InstructionDescription& in = listing.instructions[w->instruction];
    out += " at instruction " + std::to_string(w->instruction);
    if (in.location.known()) {
      std::string line(listing.source.LineText(in.location));
      line.erase(0, line.find_first_not_of(" \t"));
      out += " (line " + std::to_string(in.location.line) + ": " + line + ")";
    } else if (!in.text.empty()) {
      out += " (" + in.text + ")";
    }
  }
  return out;
}

}  // namespace

std::string FormatWriteDifference(const WriteDifference& difference, const ProgramListing& first_listing,
                                  const std::string& first_name, const ProgramListing& second_listing,
                                  const std::string& second_name) {
  const WarpKey& k = difference.warp;
  return "first different write: workgroup (" + std::to_string(k.x) + "," + std::to_string(k.y) + "," +
         std::to_string(k.z) + ") warp " + std::to_string(k.warp) + " lane " + std::to_string(difference.lane) +
         ", its word write #" + std::to_string(difference.position) + ": " +
         Describe(difference.first, first_listing, first_name) + "; " +
         Describe(difference.second, second_listing, second_name);
}

}  // namespace vksim::trace
