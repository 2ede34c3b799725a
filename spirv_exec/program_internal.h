// The decoded SPIR-V Program (private to spirv_exec): the machine's Kernel (simt/kernel.h)
// plus what only the SPIR-V handlers read (memory layouts of SPIR-V types, access chains,
// the entry point's ProgramInfo). A Program is immutable after BuildComputeProgram and shared
// by every warp.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "simt/kernel.h"
#include "simt/machine_config.h"
#include "simt/warp.h"
#include "spirv_exec/program.h"
#include "spirv_exec/resources.h"

namespace vksim::spirv_exec {

// The machine's vocabulary, used unqualified by the decoder and the handlers.
using simt::ApplyBinary;
using simt::ApplyTernary;
using simt::ApplyUnary;
using simt::Ballot;
using simt::Blend;
using simt::CallSite;
using simt::CopyValue;
using simt::ExpandMask;
using simt::LaneAddress;
using simt::LaneRoot;
using simt::LeavesItsRoot;
using simt::RaiseFault;
using simt::Edge;
using simt::FunctionInfo;
using simt::Handler;
using simt::Instr;
using simt::kElementOffsetMask;
using simt::kElementShift;
using simt::kOffsetMask;
using simt::kOutOfRangeOffset;
using simt::kPhysicalRoot;
using simt::kRootShift;
using simt::LaneMask;
using simt::PhiCopy;
using simt::RegLayout;
using simt::RootInfo;
using simt::RootKind;
using simt::RootView;
using simt::SourceRef;
using simt::SwitchTable;
using simt::Warp;
using simt::WarpState;

// One scalar of a value in memory, in register leaf order.
struct MemLeaf {
  uint32_t mem_offset;  // bytes from the pointer
  uint32_t reg_prefix;  // register offset = reg_prefix * width
  uint32_t size;        // bytes (1, 2, 4 or 8)
};

struct MemLayout {
  uint32_t extent = 0;  // bytes from the pointer to the end of the last leaf
  std::vector<MemLeaf> leaves;
  bool contiguous = false;  // a single leaf, or leaves packed exactly like registers
};

struct AccessStep {
  uint32_t index_reg;  // register of the index
  uint32_t index_bytes;  // 4 or 8 (or 2/1)
  bool index_signed;
  uint64_t stride;
  bool may_be_negative = false;  // the element operand of OpPtrAccessChain
};

struct AccessChain {
  uint64_t constant_offset = 0;
  std::vector<AccessStep> steps;
  // Arrayed descriptors: the first index selects the element (into the offset's element bits).
  bool selects_element = false;
  AccessStep element_step{};
};

// One image instruction's operands (select_image.cpp): register offsets of its values, or
// kNoOperand when the instruction does not have that operand.
struct ImageOperation {
  static constexpr uint32_t kNoOperand = ~0u;
  uint32_t image = kNoOperand;       // the image, or the sampled image (leaf 0 image, leaf 1 sampler)
  uint32_t coord = kNoOperand;
  uint32_t coord_components = 0;
  uint32_t dims = 2;                 // coordinates addressing a texel (1, 2 or 3)
  bool arrayed = false;              // one more coordinate: the array layer
  bool cube = false;                 // Dim Cube: sampling takes a direction (dims 3); texel
                                     // access and size queries see faces as layers (dims 2)
  bool proj = false;                 // one more coordinate: q, which divides the others
  uint32_t dref = kNoOperand;
  uint32_t bias = kNoOperand, lod = kNoOperand, min_lod = kNoOperand;
  uint32_t grad_x = kNoOperand, grad_y = kNoOperand;
  uint32_t offset = kNoOperand;      // Offset / ConstOffset (dims ints)
  std::array<std::array<int32_t, 2>, 4> const_offsets{};  // ConstOffsets (gathers)
  bool has_const_offsets = false;
  uint32_t component = kNoOperand;   // gathers: which component
  uint32_t texel = kNoOperand;       // OpImageWrite: the value
  uint32_t texel_components = 4;
  uint32_t result_components = 4;
  bool implicit_lod = false;         // ImplicitLod: derivatives from the fragment quad (else LOD 0)
  bool fragment = false;
  bool subpass = false;              // Dim SubpassData: coordinates are relative to the pixel
};

class Program : public simt::Kernel {
 public:
  ProgramInfo info;
  simt::Precision precision = simt::Precision::kPrecise;

  std::vector<MemLayout> mem_layouts;
  std::vector<AccessChain> access_chains;
  std::vector<ImageOperation> image_ops;
  // Fragment programs that read input attachments: a pointer to each lane's FragCoord (an
  // input slot of its own, ProgramBuilder::AddSubpassFragCoord), 0 otherwise.
  uint64_t subpass_frag_coord = 0;
  // The module as decoded (after specialization and optimizer passes): SourceRef word offsets
  // point into it (introspection.h).
  std::vector<uint32_t> words;
};

// The SPIR-V Program a warp runs (warps of spirv_exec run only Programs).
inline const Program& ProgramOf(const Warp& w) { return static_cast<const Program&>(*w.program); }

}  // namespace vksim::spirv_exec
