// Hierarchical depth per tile: conservative bounds of the stored depth over 8x8-pixel blocks of
// one tile, so that a quad whose every covered sample must fail the depth test is dropped before
// it is shaded (ARCHITECTURE.md, "Graphics": occluded quads skipped and counted).
//
// A block's bounds are the minimum and maximum stored depth over every sample of the block's
// pixels inside the tile, read from the attachment when first asked for and again after a depth
// write inside the block marked it stale. Bounds read while earlier fragments of the same tile
// still wait in a batch are stale in a safe direction: within one draw the compare op is fixed,
// and under LESS/LESS_OR_EQUAL a depth write only lowers the stored value (GREATER/
// GREATER_OR_EQUAL only raises it, EQUAL never changes it), so a stale maximum (minimum) is
// never below (above) the true one and a rejection stays right. NOT_EQUAL and ALWAYS reject
// nothing. The caller decides when rejection is allowed at all: no FragDepth, no shader side
// effects, stencil failures that keep the stencil value (stencil.h), and skips on.
#pragma once

#include <cstdint>
#include <vector>

#include "graphics/attachments.h"
#include "graphics/viewport.h"

namespace vksim::graphics {

inline constexpr int32_t kDepthBlockSize = 8;

// Whether a fragment depth `fragment` (converted to the attachment) fails `op` against every
// stored value in [stored_min, stored_max].
bool FailsAgainstRange(CompareOp op, double fragment, double stored_min, double stored_max);

class TileDepthBounds {
 public:
  TileDepthBounds(const DepthTarget& target, uint32_t samples, const PixelRect& tile);

  struct Range {
    double min = 0, max = 0;
  };
  // The bounds of the block holding pixel (x, y) (which lies in the tile).
  Range BlockRange(int32_t x, int32_t y);
  // A depth write at pixel (x, y) made its block's bounds stale.
  void MarkWritten(int32_t x, int32_t y);

  uint64_t block_reads() const { return block_reads_; }

 private:
  size_t BlockIndex(int32_t x, int32_t y) const;

  const DepthTarget& target_;
  bool whole_float_ = false;  // IsWholeFloatDepth: blocks are read as rows of floats
  uint32_t samples_;
  PixelRect tile_;
  int32_t blocks_x_ = 0;
  std::vector<Range> range_;
  std::vector<uint8_t> valid_;
  uint64_t block_reads_ = 0;
};

}  // namespace vksim::graphics
