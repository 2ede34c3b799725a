// Binning and the parallel tile loop (see tiles.h).
#include "graphics/tiles.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <bit>

#include "simt/grid_scheduler.h"

namespace vksim::graphics {

namespace {

int32_t FloorToTile(int32_t p) {
  return p >= 0 ? p / kTileSize : -((-p + kTileSize - 1) / kTileSize);
}

}  // namespace

TileGrid MakeTileGrid(const PixelRect& area) {
  TileGrid grid;
  grid.area = area;
  if (area.Empty()) return grid;
  grid.tiles_x = FloorToTile(area.x1 - 1) - FloorToTile(area.x0) + 1;
  grid.tiles_y = FloorToTile(area.y1 - 1) - FloorToTile(area.y0) + 1;
  return grid;
}

PixelRect TileGrid::Tile(uint32_t index) const {
  const int32_t tx = static_cast<int32_t>(index % static_cast<uint32_t>(tiles_x));
  const int32_t ty = static_cast<int32_t>(index / static_cast<uint32_t>(tiles_x));
  const int32_t x0 = (FloorToTile(area.x0) + tx) * kTileSize;
  const int32_t y0 = (FloorToTile(area.y0) + ty) * kTileSize;
  return Intersect(PixelRect{x0, y0, x0 + kTileSize, y0 + kTileSize}, area);
}

std::vector<std::vector<uint32_t>> BinTriangles(const TileGrid& grid,
                                                std::span<const RasterTriangle> triangles) {
  std::vector<std::vector<uint32_t>> bins(grid.Count());
  if (grid.Count() == 0) return bins;
  const int32_t origin_x = FloorToTile(grid.area.x0), origin_y = FloorToTile(grid.area.y0);
  for (uint32_t t = 0; t < triangles.size(); ++t) {
    const PixelRect b = Intersect(triangles[t].setup.bounds, grid.area);
    if (b.Empty()) continue;
    const int32_t tx0 = FloorToTile(b.x0) - origin_x, tx1 = FloorToTile(b.x1 - 1) - origin_x;
    const int32_t ty0 = FloorToTile(b.y0) - origin_y, ty1 = FloorToTile(b.y1 - 1) - origin_y;
    for (int32_t ty = ty0; ty <= ty1; ++ty) {
      for (int32_t tx = tx0; tx <= tx1; ++tx) {
        bins[static_cast<size_t>(ty) * static_cast<size_t>(grid.tiles_x) + static_cast<size_t>(tx)]
            .push_back(t);
      }
    }
  }
  return bins;
}

void RunTiles(const TileGrid& grid, std::span<const RasterTriangle> triangles,
              const std::vector<std::vector<uint32_t>>& bins, uint32_t max_threads,
              bool skip_whole_tiles, const QuadSink& sink, TileCounters& counters,
              const TileDone& tile_done, const SamplePattern& pattern) {
  std::atomic<uint64_t> empty{0}, pairs{0}, rejected{0}, covered{0}, quads{0}, pixels{0};
  auto run_tile = [&](uint32_t tile) {
    const std::vector<uint32_t>& bin = bins[tile];
    if (bin.empty()) {
      empty.fetch_add(1, std::memory_order_relaxed);
      return;
    }
    const PixelRect tile_rect = grid.Tile(tile);
    std::vector<Quad> tile_quads;
    uint64_t local_rejected = 0, local_covered = 0, local_quads = 0, local_pixels = 0;
    for (uint32_t index : bin) {
      const RasterTriangle& triangle = triangles[index];
      const PixelRect region = Intersect(tile_rect, triangle.setup.bounds);
      if (region.Empty()) continue;
      const RegionCoverage coverage = ClassifyRegion(triangle.setup, region, pattern);
      bool whole = false;
      switch (coverage) {
        case RegionCoverage::kNone:
          ++local_rejected;
          if (skip_whole_tiles) continue;
          break;
        case RegionCoverage::kPartial:
          break;
        case RegionCoverage::kFull:
          ++local_covered;
          whole = skip_whole_tiles;
          break;
      }
      tile_quads.clear();
      CoverQuads(triangle.setup, region, whole, pattern, tile_quads);
      if (tile_quads.empty()) continue;
      local_quads += tile_quads.size();
      for (const Quad& q : tile_quads)
        local_pixels += static_cast<uint64_t>(std::popcount(q.coverage));
      sink(tile, triangle, tile_quads);
    }
    if (tile_done) tile_done(tile);
    pairs.fetch_add(bin.size(), std::memory_order_relaxed);
    rejected.fetch_add(local_rejected, std::memory_order_relaxed);
    covered.fetch_add(local_covered, std::memory_order_relaxed);
    quads.fetch_add(local_quads, std::memory_order_relaxed);
    pixels.fetch_add(local_pixels, std::memory_order_relaxed);
  };
  const uint32_t tile_count = grid.Count();
  auto loop = [&] {
    tbb::parallel_for(tbb::blocked_range<uint32_t>(0, tile_count, 1),
                      [&](const tbb::blocked_range<uint32_t>& r) {
                        for (uint32_t t = r.begin(); t != r.end(); ++t) run_tile(t);
                      });
  };
  if (max_threads == 1 || tile_count <= 1) {
    for (uint32_t t = 0; t < tile_count; ++t) run_tile(t);
  } else {
    simt::RunInArena(max_threads, loop);
  }
  counters.tiles += tile_count;
  counters.tiles_empty += empty.load();
  counters.tile_triangle_pairs += pairs.load();
  counters.tile_rejected_whole += rejected.load();
  counters.tile_covered_whole += covered.load();
  counters.quads += quads.load();
  counters.covered_pixels += pixels.load();
}

}  // namespace vksim::graphics
