// A draw's rasterization, fragment batches and per-fragment operations (see draw.h).
#include "graphics/draw.h"

#include <atomic>
#include <bit>
#include <memory>

namespace vksim::graphics {

uint32_t FragmentBatch::CoveredMask() const {
  uint32_t mask = 0;
  for (uint32_t q = 0; q < quad_count; ++q) mask |= uint32_t{quad[q].coverage} << (4 * q);
  return mask;
}

namespace {

// Per-tile batching: gathers quads, fills lanes, shades, and runs the fragment operations.
class TileBatcher {
 public:
  TileBatcher(const DrawInput& input, const DrawTargets& targets, FragmentStage& stage)
      : input_(input), targets_(targets), stage_(stage) {
    batch_.varying_count = static_cast<uint32_t>(input.varyings.size());
    batch_.varyings.resize(size_t{kLanesPerBatch} * batch_.varying_count);
    batch_.color_count = static_cast<uint32_t>(targets.color.size());
    batch_.color.resize(size_t{kLanesPerBatch} * batch_.color_count);
    batch_.color1.resize(batch_.color.size());
  }

  bool Add(const RasterTriangle& triangle, std::span<const Quad> quads) {
    for (const Quad& quad : quads) {
      Prepare(triangle, quad);
      if (batch_.quad_count == kQuadsPerBatch && !Flush()) return false;
    }
    return true;
  }

  bool Flush() {
    if (batch_.quad_count == 0) return true;
    const uint32_t covered = batch_.CoveredMask();
    batch_.kept = covered;
    const bool ok = stage_.Shade(batch_);
    ++counters_.fragment_batches;
    counters_.fragment_invocations += static_cast<uint64_t>(std::popcount(covered));
    counters_.helper_invocations +=
        static_cast<uint64_t>(std::popcount(batch_.LaunchedMask() & ~covered));
    if (ok) WriteFragments(covered);
    batch_.quad_count = 0;
    return ok;
  }

  const DrawCounters& counters() const { return counters_; }

 private:
  void Prepare(const RasterTriangle& triangle, const Quad& quad) {
    const uint32_t q = batch_.quad_count++;
    batch_.quad[q] = quad;
    batch_.triangle[q] = &triangle;
    for (uint32_t pixel = 0; pixel < 4; ++pixel) {
      const uint32_t lane = 4 * q + pixel;
      const int32_t x = quad.x + static_cast<int32_t>(pixel & 1),
                    y = quad.y + static_cast<int32_t>(pixel >> 1);
      const Barycentrics b =
          BarycentricsAt(triangle.setup, triangle.interpolants, PixelCentre(x), PixelCentre(y));
      FragmentLane& l = batch_.lane[lane];
      l.frag_coord = {static_cast<float>(x + 0.5), static_cast<float>(y + 0.5),
                      static_cast<float>(b.z), static_cast<float>(b.inv_w)};
      l.front_facing = triangle.setup.front_facing;
      l.helper = ((quad.coverage >> pixel) & 1) == 0;
      l.primitive_id = triangle.primitive_id;
      uint32_t* out = batch_.varyings.data() + size_t{lane} * batch_.varying_count;
      for (uint32_t c = 0; c < batch_.varying_count; ++c) {
        const VaryingSource& source = input_.varyings[c];
        std::array<uint32_t, 3> values{};
        for (size_t k = 0; k < 3; ++k) {
          values[k] = input_.vertex_words[size_t{triangle.vertex[k]} * input_.words_per_vertex +
                                          source.vertex_word];
        }
        out[c] = InterpolateComponent(source.mode, values, triangle.provoking, b);
      }
    }
  }

  void WriteFragments(uint32_t covered) {
    const bool writes_depth = stage_.WritesDepth();
    for (uint32_t q = 0; q < batch_.quad_count; ++q) {
      const Quad& quad = batch_.quad[q];
      for (uint32_t pixel = 0; pixel < 4; ++pixel) {
        const uint32_t lane = 4 * q + pixel;
        if (((covered >> lane) & 1) == 0) continue;
        if (((batch_.kept >> lane) & 1) == 0) {
          ++counters_.discarded;
          continue;
        }
        const uint32_t x = static_cast<uint32_t>(quad.x) + (pixel & 1),
                       y = static_cast<uint32_t>(quad.y) + (pixel >> 1);
        if (targets_.depth) {
          const double z = writes_depth ? static_cast<double>(batch_.frag_depth[lane])
                                        : static_cast<double>(batch_.lane[lane].frag_coord[2]);
          if (!TestAndWriteDepth(*targets_.depth, x, y, z)) {
            ++counters_.depth_failed;
            continue;
          }
        }
        for (uint32_t t = 0; t < batch_.color_count; ++t) {
          const size_t at = size_t{lane} * batch_.color_count + t;
          WriteColorFragment(targets_.color[t], x, y, batch_.color[at], batch_.color1[at],
                             targets_.blend_constants);
        }
      }
    }
  }

  const DrawInput& input_;
  const DrawTargets& targets_;
  FragmentStage& stage_;
  FragmentBatch batch_;
  DrawCounters counters_;
};

void Accumulate(DrawCounters& total, const DrawCounters& part) {
  total.fragment_batches += part.fragment_batches;
  total.fragment_invocations += part.fragment_invocations;
  total.helper_invocations += part.helper_invocations;
  total.depth_failed += part.depth_failed;
  total.discarded += part.discarded;
}

}  // namespace

bool RasterizeDraw(const DrawInput& input, const DrawTargets& targets, FragmentStage& stage,
                   const DrawOptions& options, DrawCounters& counters) {
  std::vector<RasterTriangle> triangles;
  SetUpTriangles(input.raster, input.vertices, input.primitives, triangles, counters.setup);
  const TileGrid grid = MakeTileGrid(ClipRectangle(input.raster));
  const std::vector<std::vector<uint32_t>> bins = BinTriangles(grid, triangles);
  // One batcher per tile, made when the tile's first quads arrive and flushed when the tile is
  // done (the loop runs a tile's triangles in order on one thread).
  std::vector<std::unique_ptr<TileBatcher>> batchers(grid.Count());
  std::atomic<bool> faulted{false};
  RunTiles(
      grid, triangles, bins, options.max_threads, options.skip_whole_tiles,
      [&](uint32_t tile, const RasterTriangle& triangle, std::span<const Quad> quads) {
        if (faulted.load(std::memory_order_relaxed)) return;
        std::unique_ptr<TileBatcher>& batcher = batchers[tile];
        if (!batcher) batcher = std::make_unique<TileBatcher>(input, targets, stage);
        if (!batcher->Add(triangle, quads)) faulted = true;
      },
      counters.tiles,
      [&](uint32_t tile) {
        if (batchers[tile] && !faulted.load(std::memory_order_relaxed) &&
            !batchers[tile]->Flush()) {
          faulted = true;
        }
      });
  for (const std::unique_ptr<TileBatcher>& batcher : batchers) {
    if (batcher) Accumulate(counters, batcher->counters());
  }
  return !faulted.load();
}

}  // namespace vksim::graphics
