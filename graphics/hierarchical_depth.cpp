// Per-tile depth bounds (see hierarchical_depth.h).
#include "graphics/hierarchical_depth.h"

#include <algorithm>
#include <cstring>
#include <limits>

#include "graphics/multisample.h"

namespace vksim::graphics {

bool FailsAgainstRange(CompareOp op, double fragment, double stored_min, double stored_max) {
  switch (op) {
    case CompareOp::kNever:
      return true;
    case CompareOp::kLess:
      return fragment >= stored_max;
    case CompareOp::kLessOrEqual:
      return fragment > stored_max;
    case CompareOp::kGreater:
      return fragment <= stored_min;
    case CompareOp::kGreaterOrEqual:
      return fragment < stored_min;
    case CompareOp::kEqual:
      return fragment < stored_min || fragment > stored_max;
    case CompareOp::kNotEqual:
    case CompareOp::kAlways:
      return false;
  }
  return false;
}

TileDepthBounds::TileDepthBounds(const DepthTarget& target, uint32_t samples, const PixelRect& tile)
    : target_(target),
      whole_float_(IsWholeFloatDepth(*target.view.format)),
      samples_(samples),
      tile_(tile) {
  blocks_x_ = (tile.x1 - tile.x0 + kDepthBlockSize - 1) / kDepthBlockSize + 1;
  const int32_t blocks_y = (tile.y1 - tile.y0 + kDepthBlockSize - 1) / kDepthBlockSize + 1;
  range_.resize(static_cast<size_t>(blocks_x_) * static_cast<size_t>(blocks_y));
  valid_.assign(range_.size(), 0);
}

size_t TileDepthBounds::BlockIndex(int32_t x, int32_t y) const {
  // Blocks are aligned to multiples of kDepthBlockSize in framebuffer coordinates (tiles are
  // aligned to multiples of 64, but a tile clipped by the render area may start elsewhere).
  const int32_t bx = x / kDepthBlockSize - tile_.x0 / kDepthBlockSize;
  const int32_t by = y / kDepthBlockSize - tile_.y0 / kDepthBlockSize;
  return static_cast<size_t>(by) * static_cast<size_t>(blocks_x_) + static_cast<size_t>(bx);
}

TileDepthBounds::Range TileDepthBounds::BlockRange(int32_t x, int32_t y) {
  const size_t index = BlockIndex(x, y);
  if (valid_[index]) return range_[index];
  const int32_t bx0 = x / kDepthBlockSize * kDepthBlockSize,
                by0 = y / kDepthBlockSize * kDepthBlockSize;
  const PixelRect block = Intersect(
      PixelRect{bx0, by0, bx0 + kDepthBlockSize, by0 + kDepthBlockSize}, tile_);
  Range r{1e300, -1e300};
  for (uint32_t s = 0; s < samples_; ++s) {
    const SubresourceView plane = SamplePlane(target_.view, s);
    for (int32_t py = block.y0; py < block.y1; ++py) {
      if (whole_float_) {
        // A row of the block is consecutive texels: read it as floats, not texel by texel.
        // Floats convert to doubles exactly and in order, so the float bounds are the bounds.
        const size_t stride = plane.format->texel_bytes;
        const std::byte* row = plane.BlockAt(static_cast<uint32_t>(block.x0),
                                             static_cast<uint32_t>(py), target_.layer);
        float lo = std::numeric_limits<float>::infinity(), hi = -lo;
        for (int32_t px = block.x0; px < block.x1; ++px, row += stride) {
          float stored;
          std::memcpy(&stored, row, sizeof(stored));
          lo = std::min(lo, stored);
          hi = std::max(hi, stored);
        }
        r.min = std::min(r.min, static_cast<double>(lo));
        r.max = std::max(r.max, static_cast<double>(hi));
        continue;
      }
      for (int32_t px = block.x0; px < block.x1; ++px) {
        const double d = ReadDepthTexel(plane, false, static_cast<uint32_t>(px),
                                        static_cast<uint32_t>(py), target_.layer);
        r.min = std::min(r.min, d);
        r.max = std::max(r.max, d);
      }
    }
  }
  ++block_reads_;
  range_[index] = r;
  valid_[index] = 1;
  return r;
}

void TileDepthBounds::MarkWritten(int32_t x, int32_t y) { valid_[BlockIndex(x, y)] = 0; }

}  // namespace vksim::graphics
