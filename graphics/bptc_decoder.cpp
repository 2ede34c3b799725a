// BC6H and BC7 texels by the Khronos Data Format Specification's BPTC rules (see bptc_decoder.h).
// A block is 128 bits, little-endian: bit i is bit (i % 8) of byte i / 8; fields are read from
// bit 0 up, each field's first bit being its lowest (or, for a reversed BC6H field v[a:b] with
// a < b, its bit b).
#include "graphics/bptc_decoder.h"

#include <array>
#include <bit>
#include <cstdint>
#include <string_view>

#include "graphics/texel_conversion.h"

namespace vksim::graphics {
namespace {

// Reads a 128-bit block's fields from bit 0 upwards.
class BlockBits {
 public:
  explicit BlockBits(const std::byte* block) {
    for (unsigned i = 0; i < 8; ++i) {
      low_ |= std::to_integer<uint64_t>(block[i]) << (8 * i);
      high_ |= std::to_integer<uint64_t>(block[8 + i]) << (8 * i);
    }
  }
  unsigned Bit(unsigned position) const {
    const uint64_t word = position < 64 ? low_ : high_;
    return static_cast<unsigned>(word >> (position % 64)) & 1u;
  }
  // The next `count` bits (up to 32), the first read as the lowest.
  uint32_t Read(unsigned count) {
    uint32_t value = 0;
    for (unsigned i = 0; i < count; ++i) value |= Bit(position_++) << i;
    return value;
  }
  void Skip(unsigned count) { position_ += count; }
  unsigned position() const { return position_; }

 private:
  uint64_t low_ = 0, high_ = 0;
  unsigned position_ = 0;
};

// "Partition table for BPTC 2 subset": bit t is the subset of texel t.
constexpr std::array<uint16_t, 64> kTwoSubsetPartitions = {
    0xcccc, 0x8888, 0xeeee, 0xecc8, 0xc880, 0xfeec, 0xfec8, 0xec80,
    0xc800, 0xffec, 0xfe80, 0xe800, 0xffe8, 0xff00, 0xfff0, 0xf000,
    0xf710, 0x008e, 0x7100, 0x08ce, 0x008c, 0x7310, 0x3100, 0x8cce,
    0x088c, 0x3110, 0x6666, 0x366c, 0x17e8, 0x0ff0, 0x718e, 0x399c,
    0xaaaa, 0xf0f0, 0x5a5a, 0x33cc, 0x3c3c, 0x55aa, 0x9696, 0xa55a,
    0x73ce, 0x13c8, 0x324c, 0x3bdc, 0x6996, 0xc33c, 0x9966, 0x0660,
    0x0272, 0x04e4, 0x4e40, 0x2720, 0xc936, 0x936c, 0x39c6, 0x639c,
    0x9336, 0x9cc6, 0x817e, 0xe718, 0xccf0, 0x0fcc, 0x7744, 0xee22,
};
// "Partition table for BPTC 3 subset": bits 2t, 2t + 1 are the subset of texel t.
constexpr std::array<uint32_t, 64> kThreeSubsetPartitions = {
    0xaa685050, 0x6a5a5040, 0x5a5a4200, 0x5450a0a8, 0xa5a50000, 0xa0a05050,
    0x5555a0a0, 0x5a5a5050, 0xaa550000, 0xaa555500, 0xaaaa5500, 0x90909090,
    0x94949494, 0xa4a4a4a4, 0xa9a59450, 0x2a0a4250, 0xa5945040, 0x0a425054,
    0xa5a5a500, 0x55a0a0a0, 0xa8a85454, 0x6a6a4040, 0xa4a45000, 0x1a1a0500,
    0x0050a4a4, 0xaaa59090, 0x14696914, 0x69691400, 0xa08585a0, 0xaa821414,
    0x50a4a450, 0x6a5a0200, 0xa9a58000, 0x5090a0a8, 0xa8a09050, 0x24242424,
    0x00aa5500, 0x24924924, 0x24499224, 0x50a50a50, 0x500aa550, 0xaaaa4444,
    0x66660000, 0xa5a0a5a0, 0x50a050a0, 0x69286928, 0x44aaaa44, 0x66666600,
    0xaa444444, 0x54a854a8, 0x95809580, 0x96969600, 0xa85454a8, 0x80959580,
    0xaa141414, 0x96960000, 0xaaaa1414, 0xa05050a0, 0xa0a5a5a0, 0x96000000,
    0x40804080, 0xa9a8a9a8, 0xaaaaaa44, 0x2a4a5254,
};
// "BPTC anchor index values for the second subset of two-subset partitioning".
constexpr std::array<uint8_t, 64> kTwoSubsetAnchors = {
    15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 2,  8, 2,  2, 8,
    8,  15, 2,  8,  2,  2,  8,  8,  2,  2,  15, 15, 6,  8,  2,  8,  15, 15, 2, 8,  2, 2,
    2,  15, 15, 6,  6,  2,  6,  8,  15, 15, 2,  2,  15, 15, 15, 15, 15, 2,  2, 15};
// "... for the second subset of three-subset partitioning" and "... for the third subset".
constexpr std::array<uint8_t, 64> kThreeSubsetSecondAnchors = {
    3, 3,  15, 15, 8,  3, 15, 15, 8,  8, 6,  6,  6, 5,  3,  3,  3,  3,  8,  15, 3, 3,
    6, 10, 5,  8,  8,  6, 8,  5,  15, 15, 8, 15, 3, 5,  6,  10, 8,  15, 15, 3,  15, 5,
    15, 15, 15, 15, 3, 15, 5,  5,  5, 8,  5, 10, 5, 10, 8,  13, 15, 12, 3,  3};
constexpr std::array<uint8_t, 64> kThreeSubsetThirdAnchors = {
    15, 8,  8,  3,  15, 15, 3,  8,  15, 15, 15, 15, 15, 15, 15, 8,  15, 8,  15, 3,  15, 8,
    15, 8,  3,  15, 6,  10, 15, 15, 10, 8,  15, 3,  15, 10, 10, 8,  9,  10, 6,  15, 8,  15,
    3,  6,  6,  8,  15, 3,  15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 3,  15, 15, 8};

// "BPTC interpolation factors" by index bits (2, 3, 4).
constexpr std::array<uint8_t, 4> kWeights2 = {0, 21, 43, 64};
constexpr std::array<uint8_t, 8> kWeights3 = {0, 9, 18, 27, 37, 46, 55, 64};
constexpr std::array<uint8_t, 16> kWeights4 = {0, 4, 9, 13, 17, 21, 26, 30, 34, 38, 43, 47, 51, 55, 60, 64};

int Weight(unsigned index_bits, unsigned index) {
  switch (index_bits) {
    case 2: return kWeights2[index];
    case 3: return kWeights3[index];
    default: return kWeights4[index];
  }
}

// Both formats' endpoint mix (signed BC6H values too: >> rounds towards minus infinity).
int64_t Interpolate(int64_t e0, int64_t e1, int64_t weight) { return ((64 - weight) * e0 + weight * e1 + 32) >> 6; }

struct Partitioning {
  unsigned subset_of_texel[16];
  unsigned anchors[3];  // the anchor texel of each subset (subset 0: texel 0)
};

Partitioning PartitioningOf(unsigned subsets, unsigned partition) {
  Partitioning p{{}, {0, 0, 0}};
  for (unsigned t = 0; t < 16; ++t) {
    if (subsets == 2) p.subset_of_texel[t] = (kTwoSubsetPartitions[partition] >> t) & 1u;
    if (subsets == 3) p.subset_of_texel[t] = (kThreeSubsetPartitions[partition] >> (2 * t)) & 3u;
  }
  if (subsets == 2) p.anchors[1] = kTwoSubsetAnchors[partition];
  if (subsets == 3) {
    p.anchors[1] = kThreeSubsetSecondAnchors[partition];
    p.anchors[2] = kThreeSubsetThirdAnchors[partition];
  }
  return p;
}

// The index of `texel` among 16 indices of `bits` bits each, anchors one bit shorter: the
// indices before it are skipped.
unsigned ReadIndex(BlockBits& bits, unsigned index_bits, const Partitioning& p, unsigned subsets, unsigned texel) {
  unsigned index = 0;
  for (unsigned t = 0; t <= texel; ++t) {
    bool anchor = false;
    for (unsigned s = 0; s < subsets; ++s) anchor = anchor || p.anchors[s] == t;
    const unsigned width = index_bits - (anchor ? 1u : 0u);
    index = bits.Read(width);
  }
  return index;
}

// ---- BC7 ----

// "Mode-dependent BPTC parameters".
struct Bc7Mode {
  uint8_t subsets, partition_bits, rotation_bits, index_selection_bits, color_bits, alpha_bits;
  uint8_t endpoint_pbits, shared_pbits, index_bits, secondary_index_bits;
};
constexpr std::array<Bc7Mode, 8> kBc7Modes = {{
    {3, 4, 0, 0, 4, 0, 1, 0, 3, 0},
    {2, 6, 0, 0, 6, 0, 0, 1, 3, 0},
    {3, 6, 0, 0, 5, 0, 0, 0, 2, 0},
    {2, 6, 0, 0, 7, 0, 1, 0, 2, 0},
    {1, 0, 2, 1, 5, 6, 0, 0, 2, 3},
    {1, 0, 2, 0, 7, 8, 0, 0, 2, 2},
    {1, 0, 0, 0, 7, 7, 1, 0, 4, 0},
    {2, 6, 0, 0, 5, 5, 1, 0, 2, 0},
}};

// A stored endpoint value of `bits` bits (the P-bit below it when `pbit` >= 0) as a byte: the
// high bits, with the top bits replicated into the rest.
int ExpandEndpoint(uint32_t stored, unsigned bits, int pbit) {
  if (pbit >= 0) stored = (stored << 1) | static_cast<uint32_t>(pbit), ++bits;
  const uint32_t high = stored << (8 - bits);
  return static_cast<int>((high | (high >> bits)) & 0xFFu);
}

}  // namespace

Texel DecodeBc7Texel(const std::byte* block, unsigned texel, bool srgb) {
  Texel out;
  const auto low_byte = std::to_integer<unsigned>(block[0]);
  if (low_byte == 0) {  // reserved mode
    out.f = {0, 0, 0, 0};
    return out;
  }
  const unsigned mode_number = static_cast<unsigned>(std::countr_zero(low_byte));
  const Bc7Mode& mode = kBc7Modes[mode_number];
  BlockBits bits(block);
  bits.Skip(mode_number + 1);
  const unsigned partition = bits.Read(mode.partition_bits);
  const unsigned rotation = bits.Read(mode.rotation_bits);
  const unsigned index_selection = bits.Read(mode.index_selection_bits);
  const unsigned subsets = mode.subsets;
  // stored[channel][subset][endpoint], channels R, G, B, A.
  uint32_t stored[4][3][2] = {};
  for (unsigned c = 0; c < 4; ++c) {
    const unsigned width = c < 3 ? mode.color_bits : mode.alpha_bits;
    for (unsigned s = 0; s < subsets; ++s) {
      for (unsigned e = 0; e < 2; ++e) stored[c][s][e] = bits.Read(width);
    }
  }
  int pbits[3][2] = {{-1, -1}, {-1, -1}, {-1, -1}};
  for (unsigned s = 0; s < subsets; ++s) {
    for (unsigned e = 0; e < 2 && mode.endpoint_pbits != 0; ++e) pbits[s][e] = static_cast<int>(bits.Read(1));
  }
  for (unsigned s = 0; s < subsets && mode.shared_pbits != 0; ++s) {
    pbits[s][0] = pbits[s][1] = static_cast<int>(bits.Read(1));
  }
  const Partitioning p = PartitioningOf(subsets, partition);
  const unsigned subset = p.subset_of_texel[texel];
  const unsigned indices_start = bits.position();
  const unsigned primary = ReadIndex(bits, mode.index_bits, p, subsets, texel);
  unsigned secondary = 0;
  if (mode.secondary_index_bits != 0) {
    BlockBits second(block);
    second.Skip(indices_start + 16 * mode.index_bits - subsets);
    const Partitioning one_subset = PartitioningOf(1, 0);
    secondary = ReadIndex(second, mode.secondary_index_bits, one_subset, 1, texel);
  }
  // Colour from the secondary indices when the selection bit is 1; alpha from them when there
  // are any and the bit is not 1.
  const bool has_secondary = mode.secondary_index_bits != 0;
  const bool color_secondary = index_selection == 1;
  const bool alpha_secondary = has_secondary && index_selection == 0;
  const int color_weight = color_secondary ? Weight(mode.secondary_index_bits, secondary)
                                           : Weight(mode.index_bits, primary);
  const int alpha_weight = alpha_secondary ? Weight(mode.secondary_index_bits, secondary)
                                           : Weight(mode.index_bits, primary);
  std::array<int, 4> rgba{};
  for (unsigned c = 0; c < 4; ++c) {
    int e[2];
    for (unsigned k = 0; k < 2; ++k) {
      if (c == 3 && mode.alpha_bits == 0) {
        e[k] = 255;
      } else {
        e[k] = ExpandEndpoint(stored[c][subset][k], c < 3 ? mode.color_bits : mode.alpha_bits, pbits[subset][k]);
      }
    }
    rgba[c] = static_cast<int>(Interpolate(e[0], e[1], c < 3 ? color_weight : alpha_weight));
  }
  if (rotation != 0) std::swap(rgba[3], rgba[rotation - 1]);  // "BPTC Rotation bits"
  for (unsigned c = 0; c < 4; ++c) out.f[c] = rgba[c] / 255.0;
  if (srgb) {
    for (unsigned c = 0; c < 3; ++c) out.f[c] = SrgbToLinear(out.f[c]);
  }
  return out;
}

namespace {

// ---- BC6H ----

// "Endpoint and partition parameters for BPTC block modes" with the mode's "Block format" after
// its mode bits (m[1:0] or m[4:0]), as the spec writes it; b3[3] ends modes 0 and 2 (header).
struct Bc6hMode {
  unsigned number;
  bool transformed;
  unsigned partition_bits, endpoint_bits;
  std::array<unsigned, 3> delta_bits;
  std::string_view fields;
};
constexpr std::array<Bc6hMode, 14> kBc6hModes = {{
    {0, true, 5, 10, {5, 5, 5},
     "g2[4], b2[4], b3[4], r0[9:0], g0[9:0], b0[9:0], r1[4:0], g3[4], g2[3:0], g1[4:0], b3[0], "
     "g3[3:0], b1[4:0], b3[1], b2[3:0], r2[4:0], b3[2], r3[4:0], b3[3]"},
    {1, true, 5, 7, {6, 6, 6},
     "g2[5], g3[4], g3[5], r0[6:0], b3[0], b3[1], b2[4], g0[6:0], b2[5], b3[2], g2[4], b0[6:0], "
     "b3[3], b3[5], b3[4], r1[5:0], g2[3:0], g1[5:0], g3[3:0], b1[5:0], b2[3:0], r2[5:0], r3[5:0]"},
    {2, true, 5, 11, {5, 4, 4},
     "r0[9:0], g0[9:0], b0[9:0], r1[4:0], r0[10], g2[3:0], g1[3:0], g0[10], b3[0], g3[3:0], "
     "b1[3:0], b0[10], b3[1], b2[3:0], r2[4:0], b3[2], r3[4:0], b3[3]"},
    {6, true, 5, 11, {4, 5, 4},
     "r0[9:0], g0[9:0], b0[9:0], r1[3:0], r0[10], g3[4], g2[3:0], g1[4:0], g0[10], g3[3:0], "
     "b1[3:0], b0[10], b3[1], b2[3:0], r2[3:0], b3[0], b3[2], r3[3:0], g2[4], b3[3]"},
    {10, true, 5, 11, {4, 4, 5},
     "r0[9:0], g0[9:0], b0[9:0], r1[3:0], r0[10], b2[4], g2[3:0], g1[3:0], g0[10], b3[0], "
     "g3[3:0], b1[4:0], b0[10], b2[3:0], r2[3:0], b3[1], b3[2], r3[3:0], b3[4], b3[3]"},
    {14, true, 5, 9, {5, 5, 5},
     "r0[8:0], b2[4], g0[8:0], g2[4], b0[8:0], b3[4], r1[4:0], g3[4], g2[3:0], g1[4:0], b3[0], "
     "g3[3:0], b1[4:0], b3[1], b2[3:0], r2[4:0], b3[2], r3[4:0], b3[3]"},
    {18, true, 5, 8, {6, 5, 5},
     "r0[7:0], g3[4], b2[4], g0[7:0], b3[2], g2[4], b0[7:0], b3[3], b3[4], r1[5:0], g2[3:0], "
     "g1[4:0], b3[0], g3[3:0], b1[4:0], b3[1], b2[3:0], r2[5:0], r3[5:0]"},
    {22, true, 5, 8, {5, 6, 5},
     "r0[7:0], b3[0], b2[4], g0[7:0], g2[5], g2[4], b0[7:0], g3[5], b3[4], r1[4:0], g3[4], "
     "g2[3:0], g1[5:0], g3[3:0], b1[4:0], b3[1], b2[3:0], r2[4:0], b3[2], r3[4:0], b3[3]"},
    {26, true, 5, 8, {5, 5, 6},
     "r0[7:0], b3[1], b2[4], g0[7:0], b2[5], g2[4], b0[7:0], b3[5], b3[4], r1[4:0], g3[4], "
     "g2[3:0], g1[4:0], b3[0], g3[3:0], b1[5:0], b2[3:0], r2[4:0], b3[2], r3[4:0], b3[3]"},
    {30, false, 5, 6, {6, 6, 6},
     "r0[5:0], g3[4], b3[0], b3[1], b2[4], g0[5:0], g2[5], b2[5], b3[2], g2[4], b0[5:0], g3[5], "
     "b3[3], b3[5], b3[4], r1[5:0], g2[3:0], g1[5:0], g3[3:0], b1[5:0], b2[3:0], r2[5:0], r3[5:0]"},
    {3, false, 0, 10, {10, 10, 10}, "r0[9:0], g0[9:0], b0[9:0], r1[9:0], g1[9:0], b1[9:0]"},
    {7, true, 0, 11, {9, 9, 9},
     "r0[9:0], g0[9:0], b0[9:0], r1[8:0], r0[10], g1[8:0], g0[10], b1[8:0], b0[10]"},
    {11, true, 0, 12, {8, 8, 8},
     "r0[9:0], g0[9:0], b0[9:0], r1[7:0], r0[10:11], g1[7:0], g0[10:11], b1[7:0], b0[10:11]"},
    {15, true, 0, 16, {4, 4, 4},
     "r0[9:0], g0[9:0], b0[9:0], r1[3:0], r0[10:15], g1[3:0], g0[10:15], b1[3:0], b0[10:15]"},
}};

unsigned ParseNumber(std::string_view text, size_t& at) {
  unsigned value = 0;
  while (at < text.size() && text[at] >= '0' && text[at] <= '9') value = value * 10 + unsigned(text[at++] - '0');
  return value;
}

// Fills endpoints[e][channel] from the mode's fields ("g2[4]", "r0[9:0]", "r0[10:15]": bits a
// down to b, or b down to a reversed, the block's next bit going to bit b first).
void ReadFields(const Bc6hMode& mode, BlockBits& bits, std::array<std::array<int64_t, 3>, 4>& endpoints) {
  const std::string_view text = mode.fields;
  size_t at = 0;
  while (at < text.size()) {
    while (text[at] == ',' || text[at] == ' ') ++at;
    const char channel_name = text[at++];
    const unsigned channel = channel_name == 'r' ? 0u : channel_name == 'g' ? 1u : 2u;
    const unsigned endpoint = ParseNumber(text, at);
    ++at;  // '['
    const unsigned a = ParseNumber(text, at);
    unsigned b = a;
    if (text[at] == ':') b = ParseNumber(text, ++at);
    ++at;  // ']'
    const int step = a >= b ? 1 : -1;
    for (int bit = static_cast<int>(b);; bit += step) {
      endpoints[endpoint][channel] |= int64_t{bits.Read(1)} << bit;
      if (bit == static_cast<int>(a)) break;
    }
  }
}

int64_t UnquantizeUnsigned(int64_t x, unsigned epb) {
  if (epb >= 15) return x;
  if (x == 0) return 0;
  if (x == (int64_t{1} << epb) - 1) return 0xFFFF;
  return ((x << 15) + 0x4000) >> (epb - 1);
}

int64_t UnquantizeSigned(int64_t x, unsigned epb) {
  if (epb >= 16) return x;
  const bool negative = x < 0;
  if (negative) x = -x;
  int64_t unq;
  if (x == 0) unq = 0;
  else if (x >= (int64_t{1} << (epb - 1)) - 1) unq = 0x7FFF;
  else unq = ((x << 15) + 0x4000) >> (epb - 1);
  return negative ? -unq : unq;
}

}  // namespace

Texel DecodeBc6hTexel(const std::byte* block, unsigned texel, bool is_signed) {
  Texel out;  // (0, 0, 0, 1): also what a reserved mode decodes to
  BlockBits bits(block);
  unsigned mode_number = bits.Read(2);
  if (mode_number >= 2) mode_number |= bits.Read(3) << 2;
  const Bc6hMode* mode = nullptr;
  for (const Bc6hMode& m : kBc6hModes) {
    if (m.number == mode_number) mode = &m;
  }
  if (mode == nullptr) return out;
  std::array<std::array<int64_t, 3>, 4> endpoints{};
  ReadFields(*mode, bits, endpoints);
  const unsigned subsets = mode->partition_bits != 0 ? 2 : 1;
  const unsigned partition = bits.Read(mode->partition_bits);
  const unsigned epb = mode->endpoint_bits;
  for (unsigned c = 0; c < 3; ++c) {
    if (is_signed) endpoints[0][c] = SignExtend(static_cast<uint64_t>(endpoints[0][c]), epb);
    for (unsigned e = 1; e < 2 * subsets; ++e) {
      int64_t& v = endpoints[e][c];
      if (is_signed || mode->transformed) v = SignExtend(static_cast<uint64_t>(v), mode->delta_bits[c]);
      if (mode->transformed) {
        v = (endpoints[0][c] + v) & ((int64_t{1} << epb) - 1);
        if (is_signed) v = SignExtend(static_cast<uint64_t>(v), epb);
      }
    }
  }
  const Partitioning p = PartitioningOf(subsets, partition);
  const unsigned subset = p.subset_of_texel[texel];
  const unsigned index_bits = subsets == 2 ? 3 : 4;
  const unsigned index = ReadIndex(bits, index_bits, p, subsets, texel);
  const int weight = Weight(index_bits, index);
  for (unsigned c = 0; c < 3; ++c) {
    const int64_t e0 = endpoints[2 * subset][c], e1 = endpoints[2 * subset + 1][c];
    const int64_t u0 = is_signed ? UnquantizeSigned(e0, epb) : UnquantizeUnsigned(e0, epb);
    const int64_t u1 = is_signed ? UnquantizeSigned(e1, epb) : UnquantizeUnsigned(e1, epb);
    const int64_t mixed = Interpolate(u0, u1, weight);
    uint16_t half;
    if (!is_signed) half = static_cast<uint16_t>((mixed * 31) >> 6);
    else if (mixed < 0) half = static_cast<uint16_t>((((-mixed) * 31) >> 5) | 0x8000);
    else half = static_cast<uint16_t>((mixed * 31) >> 5);
    out.f[c] = HalfBitsToFloat(half);
  }
  return out;
}

}  // namespace vksim::graphics
