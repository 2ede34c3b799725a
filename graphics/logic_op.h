// Logical operations on color attachments (Vulkan spec, "Framebuffer Operations": "Logical
// Operations").
//
// With logicOpEnable, blending is off for every attachment, and for each attachment of an
// integer or normalized integer format (UINT, SINT, UNORM, SNORM; not float, not sRGB) the
// fragment's output, converted to the attachment's representation as a write would store it
// (EncodeTexel: rounding and clamping for normalized formats, saturation for integers), is
// combined bit by bit with the stored value by `op` (s: source, d: destination):
//   CLEAR 0, AND s&d, AND_REVERSE s&~d, COPY s, AND_INVERTED ~s&d, NO_OP d, XOR s^d, OR s|d,
//   NOR ~(s|d), EQUIVALENT ~(s^d), INVERT ~d, OR_REVERSE s|~d, COPY_INVERTED ~s,
//   OR_INVERTED ~s|d, NAND ~(s&d), SET all ones
// over each channel's bits. Components the write mask clears keep the stored bits.
// Attachments of other formats take the output unmodified (as with blending off).
#pragma once

#include <cstdint>

#include "graphics/attachments.h"

namespace vksim::graphics {

// In VkLogicOp order.
enum class LogicOp : uint8_t {
  kClear,
  kAnd,
  kAndReverse,
  kCopy,
  kAndInverted,
  kNoOp,
  kXor,
  kOr,
  kNor,
  kEquivalent,
  kInvert,
  kOrReverse,
  kCopyInverted,
  kOrInverted,
  kNand,
  kSet,
};

uint64_t ApplyLogicOp(LogicOp op, uint64_t source, uint64_t destination);

// Whether logical operations apply to attachments of `format`.
bool LogicOpApplies(const FormatInfo& format);

// Writes sample `sample` of one fragment at (x, y) with logic op `op` (or, for a format it does
// not apply to, the output itself), under the target's write mask.
void WriteLogicOpFragment(const ColorTarget& target, uint32_t x, uint32_t y, uint32_t sample,
                          const std::array<uint32_t, 4>& output, LogicOp op);

}  // namespace vksim::graphics
