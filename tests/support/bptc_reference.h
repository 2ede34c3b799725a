// BC7 and BC6H texels as the Khronos Data Format Specification's "BPTC Compressed Texture Image
// Formats" states them, written for the tests independently of graphics/bptc_decoder.cpp and
// deliberately differently: the block becomes a string of 128 '0'/'1' characters (bit i of the
// block at position i), fields are cut from it by position, the partition tables are the spec's
// digit grids as strings, BC6H's "Block formats" are the spec's strings read into named variables
// ("r0", "g2", ...), and half floats are decoded by their formula. Shared by
// tests/graphics/bptc_decoder_test.cpp and tests/vulkan/image_bc_test.cpp.
//
// The rules taken from outside the Data Format Specification's text (which leaves them implicit)
// are the Direct3D 11 ones: BC7's shared P-bit is one per subset (mode 1 needs exactly two), the
// 6-bit mix is ((64 - w) e0 + w e1 + 32) >> 6, BC6H modes 0 and 2 end with b3[3], and the
// reserved BC7 mode decodes to (0, 0, 0, 0).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>

namespace vksim::test::bptc {

using Rgba = std::array<double, 4>;

// "Partition table for BPTC 2 subset" / "3 subset": partition p's rows (y = 0..3), x across.
inline const char* const kPartitions2[64] = {
    "0011 0011 0011 0011",  // 0
    "0001 0001 0001 0001",  // 1
    "0111 0111 0111 0111",  // 2
    "0001 0011 0011 0111",  // 3
    "0000 0001 0001 0011",  // 4
    "0011 0111 0111 1111",  // 5
    "0001 0011 0111 1111",  // 6
    "0000 0001 0011 0111",  // 7
    "0000 0000 0001 0011",  // 8
    "0011 0111 1111 1111",  // 9
    "0000 0001 0111 1111",  // 10
    "0000 0000 0001 0111",  // 11
    "0001 0111 1111 1111",  // 12
    "0000 0000 1111 1111",  // 13
    "0000 1111 1111 1111",  // 14
    "0000 0000 0000 1111",  // 15
    "0000 1000 1110 1111",  // 16
    "0111 0001 0000 0000",  // 17
    "0000 0000 1000 1110",  // 18
    "0111 0011 0001 0000",  // 19
    "0011 0001 0000 0000",  // 20
    "0000 1000 1100 1110",  // 21
    "0000 0000 1000 1100",  // 22
    "0111 0011 0011 0001",  // 23
    "0011 0001 0001 0000",  // 24
    "0000 1000 1000 1100",  // 25
    "0110 0110 0110 0110",  // 26
    "0011 0110 0110 1100",  // 27
    "0001 0111 1110 1000",  // 28
    "0000 1111 1111 0000",  // 29
    "0111 0001 1000 1110",  // 30
    "0011 1001 1001 1100",  // 31
    "0101 0101 0101 0101",  // 32
    "0000 1111 0000 1111",  // 33
    "0101 1010 0101 1010",  // 34
    "0011 0011 1100 1100",  // 35
    "0011 1100 0011 1100",  // 36
    "0101 0101 1010 1010",  // 37
    "0110 1001 0110 1001",  // 38
    "0101 1010 1010 0101",  // 39
    "0111 0011 1100 1110",  // 40
    "0001 0011 1100 1000",  // 41
    "0011 0010 0100 1100",  // 42
    "0011 1011 1101 1100",  // 43
    "0110 1001 1001 0110",  // 44
    "0011 1100 1100 0011",  // 45
    "0110 0110 1001 1001",  // 46
    "0000 0110 0110 0000",  // 47
    "0100 1110 0100 0000",  // 48
    "0010 0111 0010 0000",  // 49
    "0000 0010 0111 0010",  // 50
    "0000 0100 1110 0100",  // 51
    "0110 1100 1001 0011",  // 52
    "0011 0110 1100 1001",  // 53
    "0110 0011 1001 1100",  // 54
    "0011 1001 1100 0110",  // 55
    "0110 1100 1100 1001",  // 56
    "0110 0011 0011 1001",  // 57
    "0111 1110 1000 0001",  // 58
    "0001 1000 1110 0111",  // 59
    "0000 1111 0011 0011",  // 60
    "0011 0011 1111 0000",  // 61
    "0010 0010 1110 1110",  // 62
    "0100 0100 0111 0111",  // 63
};
inline const char* const kPartitions3[64] = {
    "0011 0011 0221 2222",  // 0
    "0001 0011 2211 2221",  // 1
    "0000 2001 2211 2211",  // 2
    "0222 0022 0011 0111",  // 3
    "0000 0000 1122 1122",  // 4
    "0011 0011 0022 0022",  // 5
    "0022 0022 1111 1111",  // 6
    "0011 0011 2211 2211",  // 7
    "0000 0000 1111 2222",  // 8
    "0000 1111 1111 2222",  // 9
    "0000 1111 2222 2222",  // 10
    "0012 0012 0012 0012",  // 11
    "0112 0112 0112 0112",  // 12
    "0122 0122 0122 0122",  // 13
    "0011 0112 1122 1222",  // 14
    "0011 2001 2200 2220",  // 15
    "0001 0011 0112 1122",  // 16
    "0111 0011 2001 2200",  // 17
    "0000 1122 1122 1122",  // 18
    "0022 0022 0022 1111",  // 19
    "0111 0111 0222 0222",  // 20
    "0001 0001 2221 2221",  // 21
    "0000 0011 0122 0122",  // 22
    "0000 1100 2210 2210",  // 23
    "0122 0122 0011 0000",  // 24
    "0012 0012 1122 2222",  // 25
    "0110 1221 1221 0110",  // 26
    "0000 0110 1221 1221",  // 27
    "0022 1102 1102 0022",  // 28
    "0110 0110 2002 2222",  // 29
    "0011 0122 0122 0011",  // 30
    "0000 2000 2211 2221",  // 31
    "0000 0002 1122 1222",  // 32
    "0222 0022 0012 0011",  // 33
    "0011 0012 0022 0222",  // 34
    "0120 0120 0120 0120",  // 35
    "0000 1111 2222 0000",  // 36
    "0120 1201 2012 0120",  // 37
    "0120 2012 1201 0120",  // 38
    "0011 2200 1122 0011",  // 39
    "0011 1122 2200 0011",  // 40
    "0101 0101 2222 2222",  // 41
    "0000 0000 2121 2121",  // 42
    "0022 1122 0022 1122",  // 43
    "0022 0011 0022 0011",  // 44
    "0220 1221 0220 1221",  // 45
    "0101 2222 2222 0101",  // 46
    "0000 2121 2121 2121",  // 47
    "0101 0101 0101 2222",  // 48
    "0222 0111 0222 0111",  // 49
    "0002 1112 0002 1112",  // 50
    "0000 2112 2112 2112",  // 51
    "0222 0111 0111 0222",  // 52
    "0002 1112 1112 0002",  // 53
    "0110 0110 0110 2222",  // 54
    "0000 0000 2112 2112",  // 55
    "0110 0110 2222 2222",  // 56
    "0022 0011 0011 0022",  // 57
    "0022 1122 1122 0022",  // 58
    "0000 0000 0000 2112",  // 59
    "0002 0001 0002 0001",  // 60
    "0222 1222 0222 1222",  // 61
    "0101 2222 2222 2222",  // 62
    "0111 2011 2201 2220",  // 63
};
// The anchor tables, "Values run right, then down", as the spec's 8x8 grids.
inline const int kAnchor2[8][8] = {{15, 15, 15, 15, 15, 15, 15, 15}, {15, 15, 15, 15, 15, 15, 15, 15},
                                   {15, 2, 8, 2, 2, 8, 8, 15},       {2, 8, 2, 2, 8, 8, 2, 2},
                                   {15, 15, 6, 8, 2, 8, 15, 15},     {2, 8, 2, 2, 2, 15, 15, 6},
                                   {6, 2, 6, 8, 15, 15, 2, 2},       {15, 15, 15, 15, 15, 2, 2, 15}};
inline const int kAnchor32[8][8] = {{3, 3, 15, 15, 8, 3, 15, 15},  {8, 8, 6, 6, 6, 5, 3, 3},
                                    {3, 3, 8, 15, 3, 3, 6, 10},    {5, 8, 8, 6, 8, 5, 15, 15},
                                    {8, 15, 3, 5, 6, 10, 8, 15},   {15, 3, 15, 5, 15, 15, 15, 15},
                                    {3, 15, 5, 5, 5, 8, 5, 10},    {5, 10, 8, 13, 15, 12, 3, 3}};
inline const int kAnchor33[8][8] = {{15, 8, 8, 3, 15, 15, 3, 8},    {15, 15, 15, 15, 15, 15, 15, 8},
                                    {15, 8, 15, 3, 15, 8, 15, 8},   {3, 15, 6, 10, 15, 15, 10, 8},
                                    {15, 3, 15, 10, 10, 8, 9, 10},  {6, 15, 8, 15, 3, 6, 6, 8},
                                    {15, 3, 15, 15, 15, 15, 15, 15}, {15, 15, 15, 15, 3, 15, 15, 8}};

// Subset of texel (x, y) = texel index t in partition p.
inline int SubsetOf(int subsets, int p, int t) {
  if (subsets == 1) return 0;
  const char* rows = subsets == 2 ? kPartitions2[p] : kPartitions3[p];
  return rows[(t / 4) * 5 + t % 4] - '0';  // "0011 0011 ...": 4 digits and a space per row
}
inline int AnchorOf(int subsets, int p, int subset) {
  if (subset == 0) return 0;
  if (subsets == 2) return kAnchor2[p / 8][p % 8];
  return subset == 1 ? kAnchor32[p / 8][p % 8] : kAnchor33[p / 8][p % 8];
}

inline std::string BitString(const uint8_t* block) {
  std::string bits;
  for (int i = 0; i < 128; ++i) bits += ((block[i / 8] >> (i % 8)) & 1) ? '1' : '0';
  return bits;
}
// `count` bits of `bits` from `start`, the first the lowest.
inline int64_t Cut(const std::string& bits, int start, int count) {
  int64_t v = 0;
  for (int i = count - 1; i >= 0; --i) v = v * 2 + (bits[static_cast<size_t>(start + i)] - '0');
  return v;
}

inline int WeightOf(int index_bits, int index) {
  static const int w2[] = {0, 21, 43, 64};
  static const int w3[] = {0, 9, 18, 27, 37, 46, 55, 64};
  static const int w4[] = {0, 4, 9, 13, 17, 21, 26, 30, 34, 38, 43, 47, 51, 55, 60, 64};
  return index_bits == 2 ? w2[index] : index_bits == 3 ? w3[index] : w4[index];
}
inline int64_t Mix(int64_t a, int64_t b, int w) { return ((64 - w) * a + w * b + 32) >> 6; }

// Where texel t's index starts among indices of `index_bits` bits (anchors one shorter) that
// begin at `start`; also its width.
inline int IndexStart(int start, int index_bits, int subsets, int p, int t, int& width) {
  int at = start;
  for (int u = 0;; ++u) {
    const bool anchor = AnchorOf(subsets, p, SubsetOf(subsets, p, u)) == u;
    width = anchor ? index_bits - 1 : index_bits;
    if (u == t) return at;
    at += width;
  }
}

inline double SrgbEotf(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

// ---- BC7 ----

inline Rgba Bc7Texel(const uint8_t* block, int t, bool srgb) {
  const std::string bits = BitString(block);
  const size_t first_one = bits.find('1');
  if (first_one >= 8) return {0, 0, 0, 0};  // low byte 0: reserved
  const int mode = static_cast<int>(first_one);
  //                          NS PB RB ISB CB AB EPB SPB IB IB2   ("Mode-dependent BPTC parameters")
  static const int table[8][10] = {{3, 4, 0, 0, 4, 0, 1, 0, 3, 0}, {2, 6, 0, 0, 6, 0, 0, 1, 3, 0},
                                   {3, 6, 0, 0, 5, 0, 0, 0, 2, 0}, {2, 6, 0, 0, 7, 0, 1, 0, 2, 0},
                                   {1, 0, 2, 1, 5, 6, 0, 0, 2, 3}, {1, 0, 2, 0, 7, 8, 0, 0, 2, 2},
                                   {1, 0, 0, 0, 7, 7, 1, 0, 4, 0}, {2, 6, 0, 0, 5, 5, 1, 0, 2, 0}};
  const int ns = table[mode][0], pb = table[mode][1], rb = table[mode][2], isb = table[mode][3];
  const int cb = table[mode][4], ab = table[mode][5], epb = table[mode][6], spb = table[mode][7];
  const int ib = table[mode][8], ib2 = table[mode][9];
  int at = mode + 1;
  const int p = static_cast<int>(Cut(bits, at, pb));
  at += pb;
  const int rotation = static_cast<int>(Cut(bits, at, rb));
  at += rb;
  const int selection = static_cast<int>(Cut(bits, at, isb));
  at += isb;
  const int color_start = at;
  const int alpha_start = color_start + 3 * 2 * ns * cb;
  const int pbit_start = alpha_start + 2 * ns * ab;
  const int index_start = pbit_start + 2 * ns * epb + ns * spb;
  const int index2_start = index_start + 16 * ib - ns;
  const int s = SubsetOf(ns, p, t);
  // Endpoint e of subset s, channel c, as a byte.
  auto endpoint = [&](int c, int e) -> int64_t {
    if (c == 3 && ab == 0) return 255;
    const int width = c < 3 ? cb : ab;
    const int field = c < 3 ? color_start + (c * 2 * ns + 2 * s + e) * cb : alpha_start + (2 * s + e) * ab;
    int64_t v = Cut(bits, field, width);
    int n = width;
    if (epb) v = v * 2 + Cut(bits, pbit_start + 2 * s + e, 1), ++n;
    if (spb) v = v * 2 + Cut(bits, pbit_start + s, 1), ++n;
    return (v << (8 - n)) | (v >> (2 * n - 8));  // top 8 - n bits replicated below
  };
  int width = 0;
  const int i1_at = IndexStart(index_start, ib, ns, p, t, width);
  const int index1 = static_cast<int>(Cut(bits, i1_at, width)), bits1 = ib;
  int index2 = 0;
  if (ib2) {
    const int i2_width = t == 0 ? ib2 - 1 : ib2;
    index2 = static_cast<int>(Cut(bits, index2_start + (t == 0 ? 0 : t * ib2 - 1), i2_width));
  }
  const bool color_from_2 = isb && selection == 1;
  const bool alpha_from_2 = ib2 && (!isb || selection == 0);
  const int wc = color_from_2 ? WeightOf(ib2, index2) : WeightOf(bits1, index1);
  const int wa = alpha_from_2 ? WeightOf(ib2, index2) : WeightOf(bits1, index1);
  int64_t rgba[4];
  for (int c = 0; c < 4; ++c) rgba[c] = Mix(endpoint(c, 0), endpoint(c, 1), c < 3 ? wc : wa);
  if (rotation == 1) std::swap(rgba[0], rgba[3]);
  if (rotation == 2) std::swap(rgba[1], rgba[3]);
  if (rotation == 3) std::swap(rgba[2], rgba[3]);
  Rgba out{};
  for (int c = 0; c < 4; ++c) out[c] = static_cast<double>(rgba[c]) / 255.0;
  if (srgb) {
    for (int c = 0; c < 3; ++c) out[c] = SrgbEotf(out[c]);
  }
  return out;
}

// ---- BC6H ----

// A half float's value from its bits: sign, 5-bit exponent, 10-bit mantissa.
inline double HalfValue(int bits) {
  const int sign = bits >> 15, exponent = (bits >> 10) & 31, mantissa = bits & 1023;
  double magnitude;
  if (exponent == 0) magnitude = std::ldexp(mantissa, -24);
  else if (exponent == 31) magnitude = mantissa ? NAN : INFINITY;
  else magnitude = std::ldexp(1024 + mantissa, exponent - 25);
  return sign ? -magnitude : magnitude;
}

struct Bc6hModeText {
  int mode;
  bool transformed;
  int partition_bits, endpoint_bits, delta[3];
  const char* format;  // the spec's "Block format", mode bits included
};

inline const Bc6hModeText kBc6hModeTexts[14] = {
    {0, true, 5, 10, {5, 5, 5},
     "m[1:0], g2[4], b2[4], b3[4], r0[9:0], g0[9:0], b0[9:0], r1[4:0], g3[4], g2[3:0], g1[4:0], b3[0], g3[3:0], "
     "b1[4:0], b3[1], b2[3:0], r2[4:0], b3[2], r3[4:0], b3[3]"},
    {1, true, 5, 7, {6, 6, 6},
     "m[1:0], g2[5], g3[4], g3[5], r0[6:0], b3[0], b3[1], b2[4], g0[6:0], b2[5], b3[2], g2[4], b0[6:0], b3[3], "
     "b3[5], b3[4], r1[5:0], g2[3:0], g1[5:0], g3[3:0], b1[5:0], b2[3:0], r2[5:0], r3[5:0]"},
    {2, true, 5, 11, {5, 4, 4},
     "m[4:0], r0[9:0], g0[9:0], b0[9:0], r1[4:0], r0[10], g2[3:0], g1[3:0], g0[10], b3[0], g3[3:0], b1[3:0], "
     "b0[10], b3[1], b2[3:0], r2[4:0], b3[2], r3[4:0], b3[3]"},
    {6, true, 5, 11, {4, 5, 4},
     "m[4:0], r0[9:0], g0[9:0], b0[9:0], r1[3:0], r0[10], g3[4], g2[3:0], g1[4:0], g0[10], g3[3:0], b1[3:0], "
     "b0[10], b3[1], b2[3:0], r2[3:0], b3[0], b3[2], r3[3:0], g2[4], b3[3]"},
    {10, true, 5, 11, {4, 4, 5},
     "m[4:0], r0[9:0], g0[9:0], b0[9:0], r1[3:0], r0[10], b2[4], g2[3:0], g1[3:0], g0[10], b3[0], g3[3:0], "
     "b1[4:0], b0[10], b2[3:0], r2[3:0], b3[1], b3[2], r3[3:0], b3[4], b3[3]"},
    {14, true, 5, 9, {5, 5, 5},
     "m[4:0], r0[8:0], b2[4], g0[8:0], g2[4], b0[8:0], b3[4], r1[4:0], g3[4], g2[3:0], g1[4:0], b3[0], g3[3:0], "
     "b1[4:0], b3[1], b2[3:0], r2[4:0], b3[2], r3[4:0], b3[3]"},
    {18, true, 5, 8, {6, 5, 5},
     "m[4:0], r0[7:0], g3[4], b2[4], g0[7:0], b3[2], g2[4], b0[7:0], b3[3], b3[4], r1[5:0], g2[3:0], g1[4:0], "
     "b3[0], g3[3:0], b1[4:0], b3[1], b2[3:0], r2[5:0], r3[5:0]"},
    {22, true, 5, 8, {5, 6, 5},
     "m[4:0], r0[7:0], b3[0], b2[4], g0[7:0], g2[5], g2[4], b0[7:0], g3[5], b3[4], r1[4:0], g3[4], g2[3:0], "
     "g1[5:0], g3[3:0], b1[4:0], b3[1], b2[3:0], r2[4:0], b3[2], r3[4:0], b3[3]"},
    {26, true, 5, 8, {5, 5, 6},
     "m[4:0], r0[7:0], b3[1], b2[4], g0[7:0], b2[5], g2[4], b0[7:0], b3[5], b3[4], r1[4:0], g3[4], g2[3:0], "
     "g1[4:0], b3[0], g3[3:0], b1[5:0], b2[3:0], r2[4:0], b3[2], r3[4:0], b3[3]"},
    {30, false, 5, 6, {6, 6, 6},
     "m[4:0], r0[5:0], g3[4], b3[0], b3[1], b2[4], g0[5:0], g2[5], b2[5], b3[2], g2[4], b0[5:0], g3[5], b3[3], "
     "b3[5], b3[4], r1[5:0], g2[3:0], g1[5:0], g3[3:0], b1[5:0], b2[3:0], r2[5:0], r3[5:0]"},
    {3, false, 0, 10, {10, 10, 10}, "m[4:0], r0[9:0], g0[9:0], b0[9:0], r1[9:0], g1[9:0], b1[9:0]"},
    {7, true, 0, 11, {9, 9, 9}, "m[4:0], r0[9:0], g0[9:0], b0[9:0], r1[8:0], r0[10], g1[8:0], g0[10], b1[8:0], b0[10]"},
    {11, true, 0, 12, {8, 8, 8},
     "m[4:0], r0[9:0], g0[9:0], b0[9:0], r1[7:0], r0[10:11], g1[7:0], g0[10:11], b1[7:0], b0[10:11]"},
    {15, true, 0, 16, {4, 4, 4},
     "m[4:0], r0[9:0], g0[9:0], b0[9:0], r1[3:0], r0[10:15], g1[3:0], g0[10:15], b1[3:0], b0[10:15]"},
};

inline int64_t SignExtendTo(int64_t v, int bits) {
  const int64_t sign = int64_t{1} << (bits - 1);
  v &= (int64_t{1} << bits) - 1;
  return v >= sign ? v - 2 * sign : v;
}

inline Rgba Bc6hTexel(const uint8_t* block, int t, bool is_signed) {
  const std::string bits = BitString(block);
  int mode = static_cast<int>(Cut(bits, 0, 2));
  if (mode >= 2) mode = static_cast<int>(Cut(bits, 0, 5));
  const Bc6hModeText* m = nullptr;
  for (const Bc6hModeText& candidate : kBc6hModeTexts) {
    if (candidate.mode == mode) m = &candidate;
  }
  if (m == nullptr) return {0, 0, 0, 1};  // reserved mode
  // The format string, element by element: "v[a:b]" takes the next |a - b| + 1 bits into
  // v's bits b, b -/+ 1, ..., a.
  std::map<std::string, int64_t> v;
  const std::string format = m->format;
  int at = 0;
  size_t i = 0;
  while (i < format.size()) {
    const size_t open = format.find('[', i), close = format.find(']', i);
    std::string name = format.substr(i, open - i);
    while (!name.empty() && (name[0] == ' ' || name[0] == ',')) name.erase(0, 1);
    const std::string range = format.substr(open + 1, close - open - 1);
    const size_t colon = range.find(':');
    const int a = std::stoi(range.substr(0, colon));
    const int b = colon == std::string::npos ? a : std::stoi(range.substr(colon + 1));
    const int count = std::abs(a - b) + 1;
    for (int k = 0; k < count; ++k) {
      const int target = a >= b ? b + k : b - k;
      v[name] |= Cut(bits, at++, 1) << target;
    }
    i = close + 1;
  }
  const int two = m->partition_bits != 0;
  const int p = static_cast<int>(Cut(bits, at, m->partition_bits));
  at += m->partition_bits;
  const int epb = m->endpoint_bits;
  const char* channel_names = "rgb";
  int64_t e[4][3];
  for (int c = 0; c < 3; ++c) {
    for (int k = 0; k < 4; ++k) e[k][c] = v[std::string(1, channel_names[c]) + std::to_string(k)];
    if (is_signed) e[0][c] = SignExtendTo(e[0][c], epb);
    for (int k = 1; k < (two ? 4 : 2); ++k) {
      if (is_signed || m->transformed) e[k][c] = SignExtendTo(e[k][c], m->delta[c]);
      if (m->transformed) {
        e[k][c] = (e[0][c] + e[k][c]) & ((int64_t{1} << epb) - 1);
        if (is_signed) e[k][c] = SignExtendTo(e[k][c], epb);
      }
    }
  }
  auto unquantize = [&](int64_t x) -> int64_t {
    if (!is_signed) {
      if (epb >= 15) return x;
      if (x == 0) return 0;
      if (x == (int64_t{1} << epb) - 1) return 0xFFFF;
      return ((x << 15) + 0x4000) >> (epb - 1);
    }
    if (epb >= 16) return x;
    const int64_t magnitude = x < 0 ? -x : x;
    int64_t u = 0;
    if (magnitude == 0) u = 0;
    else if (magnitude >= (int64_t{1} << (epb - 1)) - 1) u = 0x7FFF;
    else u = ((magnitude << 15) + 0x4000) >> (epb - 1);
    return x < 0 ? -u : u;
  };
  const int ns = two ? 2 : 1, ib = two ? 3 : 4;
  int width = 0;
  const int index_at = IndexStart(at, ib, ns, p, t, width);
  const int w = WeightOf(ib, static_cast<int>(Cut(bits, index_at, width)));
  const int s = SubsetOf(ns, p, t);
  Rgba out{0, 0, 0, 1};
  for (int c = 0; c < 3; ++c) {
    const int64_t mixed = Mix(unquantize(e[2 * s][c]), unquantize(e[2 * s + 1][c]), w);
    int half;
    if (!is_signed) half = static_cast<int>(mixed * 31 / 64);
    else half = mixed < 0 ? static_cast<int>((-mixed) * 31 / 32) | 0x8000 : static_cast<int>(mixed * 31 / 32);
    out[c] = HalfValue(half);
  }
  return out;
}

// ---- Making test blocks ----

// Replaces bits [start, start + count) of block `b` by `value`.
inline void SetBits(uint8_t* b, int start, int count, uint64_t value) {
  for (int i = 0; i < count; ++i) {
    const int bit = start + i;
    b[bit / 8] = static_cast<uint8_t>((b[bit / 8] & ~(1 << (bit % 8))) | (((value >> i) & 1) << (bit % 8)));
  }
}

inline const int kBc7PartitionBits[8] = {4, 6, 6, 6, 0, 0, 0, 6};

// Turns the (random) block `b` into one of BC7 mode `mode` with partition `partition` (taken
// modulo the mode's partition count).
inline void SetBc7Mode(uint8_t* b, int mode, int partition) {
  SetBits(b, 0, mode + 1, uint64_t{1} << mode);
  SetBits(b, mode + 1, kBc7PartitionBits[mode], static_cast<uint64_t>(partition % (1 << kBc7PartitionBits[mode])));
}

// Turns `b` into a BC6H block of kBc6hModeTexts[mode_index]'s mode with partition `partition`
// (modulo 32; stored after the 77 bits of mode and endpoints) when it has two subsets.
inline void SetBc6hMode(uint8_t* b, int mode_index, int partition) {
  const Bc6hModeText& m = kBc6hModeTexts[mode_index];
  SetBits(b, 0, m.mode < 2 ? 2 : 5, static_cast<uint64_t>(m.mode));
  if (m.partition_bits != 0) SetBits(b, 77, 5, static_cast<uint64_t>(partition % 32));
}

}  // namespace vksim::test::bptc
