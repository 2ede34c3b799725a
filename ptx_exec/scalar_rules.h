// The scalar rules of PTX instructions that C++ leaves undefined or that SPIR-V defines
// differently, as plain functions the PTX handlers apply lane by lane (PTX ISA 9.0, sections
// named below). Rules both executors share (division by zero, shifts past the width, float to
// integer saturation, NaN in min/max) come from simt/scalar_semantics.h and are not repeated;
// what is here is PTX's own:
//   - add/sub .sat.s32 clamp to the int32 range (9.7.1.1, 9.7.1.2)
//   - mul/mad .hi: the upper half of the double-width product; .wide: all of it (9.7.1.5-6)
//   - mul24/mad24 on 24-bit operands (9.7.1.7-8); sad (9.7.1.9)
//   - bfe and bfi, position and length from the low 8 bits, clamped to the width, bfe's sign
//     fill for signed types (9.7.1.18-19); bfind (9.7.1.15)
//   - prmt's default mode: byte selectors with optional sign replication (9.7.9.7)
//   - setp comparisons, ordered and unordered, and the .and/.or/.xor combination (9.7.5.1)
//   - cvt between integer types: truncation or extension, .sat clamping (9.7.9.21)
//   - shfl.sync's source lane and in-range predicate from b and the packed c operand (9.7.9.6)
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "ptx_exec/instruction.h"

namespace vksim::ptx_exec {

// add.sat.s32 / sub.sat.s32: the exact result clamped to [INT32_MIN, INT32_MAX].
constexpr int32_t ClampToInt32(int64_t value) {
  return static_cast<int32_t>(std::clamp<int64_t>(value, std::numeric_limits<int32_t>::min(),
                                                  std::numeric_limits<int32_t>::max()));
}
constexpr int32_t AddSaturate(int32_t a, int32_t b) { return ClampToInt32(int64_t{a} + b); }
constexpr int32_t SubSaturate(int32_t a, int32_t b) { return ClampToInt32(int64_t{a} - b); }

// mul.hi: the upper half of the double-width product, signed or unsigned.
template <typename T>
constexpr T MulHigh(T a, T b) {
  static_assert(std::is_integral_v<T>);
  constexpr int kBits = sizeof(T) * 8;
  if constexpr (sizeof(T) < 8) {
    using Wide = std::conditional_t<std::is_signed_v<T>, int64_t, uint64_t>;
    return static_cast<T>((static_cast<Wide>(a) * static_cast<Wide>(b)) >> kBits);
  } else if constexpr (std::is_signed_v<T>) {
    return static_cast<T>((static_cast<__int128>(a) * static_cast<__int128>(b)) >> kBits);
  } else {
    return static_cast<T>((static_cast<unsigned __int128>(a) * b) >> kBits);
  }
}

// mul.wide: the full product of two 16- or 32-bit operands, in the double-width type.
template <typename T>
constexpr auto MulWide(T a, T b) {
  static_assert(std::is_integral_v<T> && (sizeof(T) == 2 || sizeof(T) == 4));
  using Wide = std::conditional_t<
      sizeof(T) == 4, std::conditional_t<std::is_signed_v<T>, int64_t, uint64_t>,
      std::conditional_t<std::is_signed_v<T>, int32_t, uint32_t>>;
  return static_cast<Wide>(static_cast<Wide>(a) * static_cast<Wide>(b));
}

// mul24.lo/.hi: the 48-bit product of each operand's low 24 bits (sign-extended for .s32);
// .lo is bits 0..31 of it, .hi bits 16..47.
template <typename T>
constexpr T Mul24(T a, T b, bool high) {
  static_assert(std::is_same_v<T, int32_t> || std::is_same_v<T, uint32_t>);
  int64_t x = static_cast<int64_t>(static_cast<uint32_t>(a) & 0xffffffu);
  int64_t y = static_cast<int64_t>(static_cast<uint32_t>(b) & 0xffffffu);
  if constexpr (std::is_signed_v<T>) {
    if (x & 0x800000) x -= 0x1000000;
    if (y & 0x800000) y -= 0x1000000;
  }
  const uint64_t product = static_cast<uint64_t>(x * y);
  return static_cast<T>(static_cast<uint32_t>(high ? product >> 16 : product));
}

// sad: c + |a - b|, with the difference taken exactly.
template <typename T>
constexpr T Sad(T a, T b, T c) {
  using U = std::make_unsigned_t<T>;
  const U difference = a < b ? static_cast<U>(static_cast<U>(b) - static_cast<U>(a))
                             : static_cast<U>(static_cast<U>(a) - static_cast<U>(b));
  return static_cast<T>(static_cast<U>(static_cast<U>(c) + difference));
}

// bfe (9.7.1.18): msb = width - 1, pos = b & 0xff, len = c & 0xff; sbit = 0 for unsigned types
// or len 0, else a[min(pos + len - 1, msb)]; d[i] = (i < len && pos + i <= msb) ? a[pos + i]
// : sbit.
template <typename T>
constexpr T BitFieldExtract(T a, uint32_t b, uint32_t c) {
  using U = std::make_unsigned_t<T>;
  constexpr uint32_t kMsb = sizeof(T) * 8 - 1;
  const uint32_t pos = b & 0xff, len = c & 0xff;
  const U bits = static_cast<U>(a);
  const U sbit = (!std::is_signed_v<T> || len == 0) ? U{0}
                                                    : static_cast<U>((bits >> std::min(pos + len - 1, kMsb)) & 1u);
  U d = 0;
  for (uint32_t i = 0; i <= kMsb; ++i) {
    const U bit = (i < len && pos + i <= kMsb) ? static_cast<U>((bits >> (pos + i)) & 1u) : sbit;
    d = static_cast<U>(d | static_cast<U>(bit << i));
  }
  return static_cast<T>(d);
}

// bfi (9.7.1.19): f = b; for (i = 0; i < len && pos + i <= msb; ++i) f[pos + i] = a[i], with
// pos = c & 0xff and len = d & 0xff.
template <typename T>
constexpr T BitFieldInsert(T a, T b, uint32_t c, uint32_t d) {
  static_assert(std::is_unsigned_v<T>);
  constexpr uint32_t kMsb = sizeof(T) * 8 - 1;
  const uint32_t pos = c & 0xff, len = d & 0xff;
  T f = b;
  for (uint32_t i = 0; i < len && pos + i <= kMsb; ++i) {
    const T mask = static_cast<T>(T{1} << (pos + i));
    f = static_cast<T>(((a >> i) & 1u) != 0 ? (f | mask) : (f & static_cast<T>(~mask)));
  }
  return f;
}

// bfind (9.7.1.15): the bit position of the most significant non-sign bit (for signed types:
// the first bit that differs from the sign), 0xffffffff when there is none; .shiftamt gives
// the left shift that would move it to the msb instead.
template <typename T>
constexpr uint32_t FindMostSignificantBit(T a, bool shift_amount) {
  using U = std::make_unsigned_t<T>;
  constexpr int kBits = sizeof(T) * 8;
  U bits = static_cast<U>(a);
  if constexpr (std::is_signed_v<T>) {
    if (a < 0) bits = static_cast<U>(~bits);
  }
  if (bits == 0) return 0xffffffffu;
  int msb = kBits - 1;
  while (((bits >> msb) & 1u) == 0) --msb;
  return shift_amount ? static_cast<uint32_t>(kBits - 1 - msb) : static_cast<uint32_t>(msb);
}

// prmt.b32 d, a, b, c (default mode): the 8 bytes {b, a} (a is bytes 0-3), result byte n
// chosen by c's nibble n: its low 3 bits pick a byte, bit 3 replicates that byte's sign bit.
constexpr uint32_t Permute(uint32_t a, uint32_t b, uint32_t c) {
  const uint64_t bytes = (uint64_t{b} << 32) | a;
  uint32_t d = 0;
  for (uint32_t n = 0; n < 4; ++n) {
    const uint32_t selector = (c >> (4 * n)) & 0xf;
    uint32_t byte = static_cast<uint32_t>(bytes >> (8 * (selector & 7))) & 0xff;
    if ((selector & 8) != 0) byte = (byte & 0x80) != 0 ? 0xff : 0x00;
    d |= byte << (8 * n);
  }
  return d;
}

// setp's comparison (9.7.5.1). Integers: signed ops (eq ne lt le gt ge) on signed types and
// unsigned ops (lo ls hi hs) on any; for unsigned types lt/le/gt/ge mean lo/ls/hi/hs. Floats:
// the ordered ops are false when either operand is NaN, the unordered ones (..u) true; num: both
// are numbers; nan: either is NaN.
template <typename T>
constexpr bool Compare(CompareOp op, T a, T b) {
  if constexpr (std::is_floating_point_v<T>) {
    const bool unordered = a != a || b != b;
    switch (op) {
      case CompareOp::kEq: return !unordered && a == b;
      case CompareOp::kNe: return !unordered && a != b;
      case CompareOp::kLt: return !unordered && a < b;
      case CompareOp::kLe: return !unordered && a <= b;
      case CompareOp::kGt: return !unordered && a > b;
      case CompareOp::kGe: return !unordered && a >= b;
      case CompareOp::kEqu: return unordered || a == b;
      case CompareOp::kNeu: return unordered || a != b;
      case CompareOp::kLtu: return unordered || a < b;
      case CompareOp::kLeu: return unordered || a <= b;
      case CompareOp::kGtu: return unordered || a > b;
      case CompareOp::kGeu: return unordered || a >= b;
      case CompareOp::kNum: return !unordered;
      case CompareOp::kNan: return unordered;
      case CompareOp::kNone:
      case CompareOp::kLo:
      case CompareOp::kLs:
      case CompareOp::kHi:
      case CompareOp::kHs: return false;  // the decoder refuses these on floats
    }
    return false;
  } else {
    using U = std::make_unsigned_t<T>;
    const U ua = static_cast<U>(a), ub = static_cast<U>(b);
    switch (op) {
      case CompareOp::kEq: return a == b;
      case CompareOp::kNe: return a != b;
      case CompareOp::kLt: return a < b;
      case CompareOp::kLe: return a <= b;
      case CompareOp::kGt: return a > b;
      case CompareOp::kGe: return a >= b;
      case CompareOp::kLo: return ua < ub;
      case CompareOp::kLs: return ua <= ub;
      case CompareOp::kHi: return ua > ub;
      case CompareOp::kHs: return ua >= ub;
      case CompareOp::kNone:
      case CompareOp::kEqu:
      case CompareOp::kNeu:
      case CompareOp::kLtu:
      case CompareOp::kLeu:
      case CompareOp::kGtu:
      case CompareOp::kGeu:
      case CompareOp::kNum:
      case CompareOp::kNan: return false;  // the decoder refuses these on integers
    }
    return false;
  }
}

// setp.cmp.bool: the comparison combined with a third predicate.
constexpr bool Combine(BoolOp op, bool comparison, bool c) {
  switch (op) {
    case BoolOp::kNone: return comparison;
    case BoolOp::kAnd: return comparison && c;
    case BoolOp::kOr: return comparison || c;
    case BoolOp::kXor: return comparison != c;
  }
  return comparison;
}

// cvt between integer types (9.7.9.21): without .sat a narrower destination truncates and a
// wider one sign- (signed source) or zero-extends; with .sat the value is clamped to the
// destination's range first.
template <typename To, typename From>
constexpr To ConvertInteger(From value, bool saturate) {
  static_assert(std::is_integral_v<To> && std::is_integral_v<From>);
  if (saturate) {
    if constexpr (std::is_signed_v<From>) {
      if (value < 0) {
        if constexpr (std::is_unsigned_v<To>) return 0;
        else if (static_cast<int64_t>(value) < static_cast<int64_t>(std::numeric_limits<To>::min()))
          return std::numeric_limits<To>::min();
        return static_cast<To>(value);
      }
    }
    if (static_cast<uint64_t>(value) > static_cast<uint64_t>(std::numeric_limits<To>::max())) {
      return std::numeric_limits<To>::max();
    }
  }
  return static_cast<To>(value);
}

// shfl.sync (9.7.9.6) for lane `lane` of a 32-lane warp: c packs the clamp value (bits 0-4)
// and the segment mask (bits 8-12). Returns the source lane j and whether it is in range (the
// predicate result); out of range, a lane keeps its own value.
struct ShuffleSource {
  uint32_t lane;
  bool in_range;
};
constexpr ShuffleSource ShuffleSourceLane(ShuffleMode mode, uint32_t lane, uint32_t b,
                                          uint32_t c) {
  const uint32_t clamp = c & 0x1f;
  const uint32_t segment_mask = (c >> 8) & 0x1f;
  const uint32_t max_lane = (lane & segment_mask) | (clamp & ~segment_mask);
  const uint32_t min_lane = lane & segment_mask;
  uint32_t j = 0;
  bool in_range = false;
  switch (mode) {
    case ShuffleMode::kUp:
      j = lane - (b & 0x1f);
      in_range = static_cast<int32_t>(j) >= static_cast<int32_t>(max_lane);
      break;
    case ShuffleMode::kDown:
      j = lane + (b & 0x1f);
      in_range = j <= max_lane;
      break;
    case ShuffleMode::kBfly:
      j = lane ^ (b & 0x1f);
      in_range = j <= max_lane;
      break;
    case ShuffleMode::kIdx:
      j = min_lane | ((b & 0x1f) & ~segment_mask);
      in_range = j <= max_lane;
      break;
    case ShuffleMode::kNone:
      break;
  }
  if (!in_range) j = lane;
  return {j, in_range};
}

}  // namespace vksim::ptx_exec
