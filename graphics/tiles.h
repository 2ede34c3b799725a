// Screen tiles: triangles binned into 64x64-pixel tiles, and the tile loop that rasterizes the
// tiles in parallel with TBB (ARCHITECTURE.md, "Graphics").
//
// Binning walks the triangles in API order and appends each to every tile its pixel bounds
// touch, so each tile's list is in API order. The loop hands each tile to one host thread, which
// processes that tile's triangles one after another: every pixel sees its triangles in API
// order, and as a tile's fragments write only its own pixels, the image is bit-identical for any
// number of threads. Per (tile, triangle) the triangle's edge functions are first tested against
// the tile's corners: a tile the triangle misses is rejected whole, and one it covers entirely is
// covered whole (no per-pixel edge tests). Tiles no triangle touches are skipped. Each skip is
// counted.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "graphics/rasterizer.h"
#include "graphics/triangle_setup.h"

namespace vksim::graphics {

inline constexpr int32_t kTileSize = 64;

struct TileGrid {
  PixelRect area;  // the pixels tiles cover (the clip rectangle of the draw)
  int32_t tiles_x = 0, tiles_y = 0;
  uint32_t Count() const { return static_cast<uint32_t>(tiles_x) * static_cast<uint32_t>(tiles_y); }
  PixelRect Tile(uint32_t index) const;
};

// Tiles aligned to multiples of kTileSize in framebuffer coordinates, covering `area`.
TileGrid MakeTileGrid(const PixelRect& area);

// bins[t]: indices into the triangle array of the triangles touching tile t, in API order.
std::vector<std::vector<uint32_t>> BinTriangles(const TileGrid& grid,
                                                std::span<const RasterTriangle> triangles);

struct TileCounters {
  uint64_t tiles = 0;
  uint64_t tiles_empty = 0;          // no triangle's bounds touch it
  uint64_t tile_triangle_pairs = 0;  // (tile, triangle) pairs binned
  uint64_t tile_rejected_whole = 0;  // pairs where the triangle covers no pixel of the tile
  uint64_t tile_covered_whole = 0;   // pairs where it covers every pixel of the tile's region
  uint64_t quads = 0;                // quads with at least one covered pixel
  uint64_t covered_pixels = 0;
};

// Called once per (tile, triangle) with that triangle's quads in the tile, in API order within a
// tile; calls for different tiles may run concurrently on different threads.
using QuadSink =
    std::function<void(uint32_t tile, const RasterTriangle& triangle, std::span<const Quad> quads)>;

// Called once after the last triangle of every non-empty tile, on the thread that ran the tile.
using TileDone = std::function<void(uint32_t tile)>;

// Runs the tile loop over at most `max_threads` host threads (0: as many as TBB offers).
// `skip_whole_tiles` = false tests every pixel even where a whole tile is covered or rejected
// (the result is the same; the switch exists to prove that).
// Coverage is per sample of `pattern` (Quad::samples); a pixel counts as covered when any of its
// samples is.
void RunTiles(const TileGrid& grid, std::span<const RasterTriangle> triangles,
              const std::vector<std::vector<uint32_t>>& bins, uint32_t max_threads,
              bool skip_whole_tiles, const QuadSink& sink, TileCounters& counters,
              const TileDone& tile_done = {},
              const SamplePattern& pattern = SingleSamplePattern());

}  // namespace vksim::graphics
