// Where two runs of one shader first wrote different memory (issue 16: an instruction-level diff
// of the two paths). A WriteLog observes one run and keeps, per warp and lane, the sequence of
// 4-byte words that lane wrote to buffer bindings, each with the instruction that wrote it; two
// logs of the same dispatch (the SPIR-V executor's and the PTX path's, or two builds) are
// compared lane by lane in program order, and the first position where they disagree names
// the lane, the binding and offset, both values and both instructions. Stores are compared by
// address and value; atomics by address only (their new value depends on the order in which
// warps ran). Workgroup memory is left out (each executor lays it out its own way), and so are
// device-address accesses (their addresses are each run's own host addresses).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "simt/observer.h"
#include "trace/report.h"
#include "trace/statistics.h"

namespace vksim::trace {

struct BindingName {
  uint32_t set = 0, binding = 0;
  friend bool operator==(const BindingName&, const BindingName&) = default;
};

// One 4-byte word a lane wrote (the last word of a write may be shorter: `bytes`).
struct WordWrite {
  uint32_t instruction = 0;  // the executor's instruction index
  BindingName target;
  uint64_t offset = 0;       // of the word in the binding
  uint32_t value = 0;        // the bytes written (stores), little-endian; 0 for atomics
  uint8_t bytes = 4;
  bool atomic = false;
  bool Matches(const WordWrite& other) const;
};

class WriteLog : public simt::Observer {
 public:
  // `binding_of(root)`: the binding an executor's memory root is, or nullopt (not a binding).
  using BindingOf = std::function<std::optional<BindingName>(uint32_t root)>;
  // Recording stops after `max_words` words (a diff is for small dispatches); truncated() says so.
  WriteLog(BindingOf binding_of, uint64_t max_words = uint64_t{1} << 22);

  void OnInstruction(const simt::WarpId&, uint32_t, simt::LaneMask) override {}
  bool WantsInstructionBatches() const override { return true; }
  void OnInstructions(const simt::WarpId&, std::span<const simt::InstructionEvent>) override {}
  bool WantsMemoryValues() const override { return true; }
  void OnMemoryAccess(const simt::WarpId& warp, uint32_t instruction, const simt::MemoryAccess& access) override;
  void OnBarrier(const simt::WarpId&, uint32_t) override {}
  void OnDivergence(const simt::WarpId&, uint32_t, simt::LaneMask, std::span<const simt::LaneMask>) override {}
  void OnReconvergence(const simt::WarpId&, uint32_t, simt::LaneMask) override {}

  // Per warp, per lane: the words in the order the lane wrote them.
  const std::map<WarpKey, std::vector<std::vector<WordWrite>>>& lanes() const { return lanes_; }
  bool truncated() const { return truncated_; }
  uint64_t words() const { return words_; }

 private:
  BindingOf binding_of_;
  uint64_t max_words_;
  std::mutex mutex_;
  std::map<WarpKey, std::vector<std::vector<WordWrite>>> lanes_;
  uint64_t words_ = 0;
  bool truncated_ = false;
};

struct WriteDifference {
  WarpKey warp;
  uint32_t lane = 0;
  size_t position = 0;                // the index in the lane's sequence of words
  std::optional<WordWrite> first, second;  // nullopt: that run wrote no more words
};

// The first difference in warp order, then lane, then position; nullopt when the logs agree.
std::optional<WriteDifference> FirstWriteDifference(const WriteLog& first, const WriteLog& second);

// "workgroup (x,y,z) warp w lane l, word #k: <name_a> wrote ... at <instruction>; <name_b> ...",
// the instructions described from each run's listing (source line, or disassembly).
std::string FormatWriteDifference(const WriteDifference& difference, const ProgramListing& first_listing,
                                  const std::string& first_name, const ProgramListing& second_listing,
                                  const std::string& second_name);

}  // namespace vksim::trace
