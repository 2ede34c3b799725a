// A draw's rasterization, fragment batches and per-fragment operations (see draw.h).
#include "graphics/draw.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <memory>

#include "graphics/hierarchical_depth.h"
#include "graphics/points.h"

namespace vksim::graphics {

uint32_t FragmentBatch::CoveredMask() const {
  uint32_t mask = 0;
  for (uint32_t q = 0; q < quad_count; ++q) mask |= uint32_t{quad[q].coverage} << (4 * q);
  return mask;
}

namespace {

// What every tile of a draw shares: the targets, the sample pattern and which tests run when.
struct DrawPlan {
  const DrawInput* input = nullptr;
  const DrawTargets* targets = nullptr;
  SamplePattern pattern;
  uint32_t all_samples = 1;  // mask of the pattern's samples
  const DepthTarget* depth = nullptr;
  const StencilTarget* stencil = nullptr;
  DepthRepresentation representation;
  bool writes_depth = false;
  bool early = false;           // tests run before shading
  bool hierarchical = false;    // quads may be rejected by the tile's depth bounds
  bool per_sample = false;      // shading once per sample
  bool skips = true;
  BarycentricNeeds needs;       // the weights the fragment shader's inputs interpolate with
  std::vector<ColorTargetWriter> color_writers;  // one per color target
  bool centre_is_sample_0 = false;  // one sample, at the pixel centre
};

DrawPlan MakePlan(const DrawInput& input, const DrawTargets& targets, const FragmentStage& stage,
                  const DrawOptions& options) {
  DrawPlan plan;
  plan.input = &input;
  plan.targets = &targets;
  plan.pattern = *StandardSamplePattern(input.multisample.samples);
  plan.all_samples = (1u << plan.pattern.count) - 1;
  plan.centre_is_sample_0 = plan.pattern.count == 1 &&
                            plan.pattern.offset[0].x == kSubpixelScale / 2 &&
                            plan.pattern.offset[0].y == kSubpixelScale / 2;
  if (targets.depth) plan.depth = &*targets.depth;
  if (targets.stencil) plan.stencil = &*targets.stencil;
  if (plan.depth) plan.representation = DepthRepresentationOf(*plan.depth->view.format);
  plan.writes_depth = stage.WritesDepth();
  for (const ColorTarget& target : targets.color) plan.color_writers.emplace_back(target);
  plan.skips = options.skips;
  plan.needs = {false, false};
  for (const VaryingSource& v : input.varyings) {
    switch (v.mode) {
      case InterpolationMode::kSmooth: plan.needs.perspective = true; break;
      case InterpolationMode::kNoPerspective: plan.needs.linear = true; break;
      case InterpolationMode::kFlat: break;
    }
  }
  const FragmentShaderInfo& shader = input.fragment_shader;
  const MultisampleState& ms = input.multisample;
  const bool inferred = !plan.writes_depth && !shader.may_discard && !shader.has_side_effects &&
                        !shader.writes_sample_mask && !ms.alpha_to_coverage;
  plan.early = shader.early_fragment_tests || (options.skips && inferred);
  plan.hierarchical = options.skips && plan.depth != nullptr && plan.depth->state.test_enable &&
                      !plan.writes_depth && !shader.has_side_effects &&
                      (plan.stencil == nullptr || StencilFailuresKeepValue(plan.stencil->state));
  plan.per_sample =
      plan.pattern.count > 1 &&
      (shader.per_sample || (ms.sample_shading_enable &&
                             ms.min_sample_shading * static_cast<double>(plan.pattern.count) > 1));
  return plan;
}

// A sample point of pixel (x, y) in sub-pixel units.
int64_t SampleX(const SamplePattern& pattern, int32_t x, uint32_t s) {
  return int64_t{x} * kSubpixelScale + pattern.offset[s].x;
}
int64_t SampleY(const SamplePattern& pattern, int32_t y, uint32_t s) {
  return int64_t{y} * kSubpixelScale + pattern.offset[s].y;
}

// Per-tile batching: gathers quads, runs hierarchical depth and early tests, fills lanes,
// shades, and runs the late tests and the color writes.
class TileBatcher {
 public:
  TileBatcher(const DrawPlan& plan, FragmentStage& stage, const PixelRect& tile)
      : plan_(plan), input_(*plan.input), targets_(*plan.targets), stage_(stage) {
    batch_.varying_count = static_cast<uint32_t>(input_.varyings.size());
    batch_.varyings.resize(size_t{kLanesPerBatch} * batch_.varying_count);
    batch_.color_count = static_cast<uint32_t>(targets_.color.size());
    batch_.color.resize(size_t{kLanesPerBatch} * batch_.color_count);
    batch_.color1.resize(batch_.color.size());
    batch_.per_sample = plan.per_sample;
    if (plan.hierarchical) {
      bounds_ = std::make_unique<TileDepthBounds>(*plan.depth, plan.pattern.count, tile);
    }
  }

  bool Add(const RasterTriangle& triangle, std::span<const Quad> quads) {
    for (const Quad& quad : quads) {
      if (!AddQuad(triangle, quad)) return false;
    }
    return true;
  }

  bool Flush() {
    if (batch_.quad_count == 0) return true;
    const uint32_t covered = batch_.CoveredMask();
    batch_.kept = covered;
    batch_.sample_mask.fill(~0u);
    const bool ok = stage_.Shade(batch_);
    ++counters_.fragment_batches;
    counters_.fragment_invocations += static_cast<uint64_t>(std::popcount(covered));
    counters_.helper_invocations +=
        static_cast<uint64_t>(std::popcount(batch_.LaunchedMask() & ~covered));
    if (ok) WriteFragments(covered);
    batch_.quad_count = 0;
    return ok;
  }

  DrawCounters counters() const {
    DrawCounters c = counters_;
    c.depth_failed += tests_.depth_failed;
    c.depth_bounds_failed += tests_.depth_bounds_failed;
    c.stencil_failed += tests_.stencil_failed;
    if (bounds_) c.hiz_block_reads += bounds_->block_reads();
    return c;
  }

 private:
  // The fragment depth of a sample whose interpolated depth is `z`: rounded to float, as
  // FragCoord holds it, plus the primitive's depth bias.
  static double SampleDepth(const RasterTriangle& triangle, double z) {
    return static_cast<double>(static_cast<float>(z)) + triangle.depth_bias;
  }

  // Sample s of each pixel of `quad`, in sub-pixel units.
  QuadPoints QuadSamplePoints(const Quad& quad, uint32_t s) const {
    QuadPoints points;
    for (uint32_t p = 0; p < 4; ++p) {
      points.x[p] = SampleX(plan_.pattern, quad.x + static_cast<int32_t>(p & 1), s);
      points.y[p] = SampleY(plan_.pattern, quad.y + static_cast<int32_t>(p >> 1), s);
    }
    return points;
  }

  bool AddQuad(const RasterTriangle& triangle, const Quad& raster_quad) {
    const uint32_t sample_mask = input_.multisample.sample_mask & plan_.all_samples;
    std::array<uint32_t, 4> input_samples{};  // per pixel: coverage AND the sample mask
    bool any = false;
    for (uint32_t p = 0; p < 4; ++p) {
      input_samples[p] = PixelSamples(raster_quad.samples, p) & sample_mask;
      any |= input_samples[p] != 0;
    }
    if (!any) {
      ++counters_.quads_sample_masked;
      return true;
    }
    std::array<std::array<double, kMaxSamples>, 4> z{};
    std::array<QuadWeights, kMaxSamples> weights;  // at each sample point, for Prepare too
    for (uint32_t s = 0; s < plan_.pattern.count; ++s) {
      weights[s] = QuadWeightsAt(triangle.setup, QuadSamplePoints(raster_quad, s));
      const std::array<double, kQuadPoints> depth = QuadDepthAt(triangle.interpolants, weights[s]);
      for (uint32_t p = 0; p < 4; ++p) {
        if ((input_samples[p] >> s) & 1) z[p][s] = SampleDepth(triangle, depth[p]);
      }
    }
    if (bounds_ && AllSamplesOccluded(raster_quad, input_samples, z)) {
      ++counters_.quads_hiz_rejected;
      return true;
    }
    std::array<uint32_t, 4> samples = input_samples;  // what survives the early tests
    if (plan_.early) {
      ++counters_.early_tested_quads;
      bool survivors = false;
      for (uint32_t p = 0; p < 4; ++p) {
        if (samples[p] == 0) continue;
        const int32_t x = raster_quad.x + static_cast<int32_t>(p & 1),
                      y = raster_quad.y + static_cast<int32_t>(p >> 1);
        for (uint32_t s = 0; s < plan_.pattern.count; ++s) {
          if (((samples[p] >> s) & 1) == 0) continue;
          if (!Test(x, y, s, z[p][s], triangle.setup.front_facing)) samples[p] &= ~(1u << s);
        }
        if (samples[p] == 0) ++counters_.lanes_early_rejected;
        survivors |= samples[p] != 0;
      }
      if (!survivors) {
        ++counters_.quads_early_rejected;
        return true;
      }
    }
    if (!plan_.per_sample) return Prepare(triangle, raster_quad, kAllSamples, input_samples, samples, z, weights);
    for (uint32_t s = 0; s < plan_.pattern.count; ++s) {
      std::array<uint32_t, 4> in{}, out{};
      bool any_sample = false;
      for (uint32_t p = 0; p < 4; ++p) {
        in[p] = input_samples[p] & (1u << s);
        out[p] = samples[p] & (1u << s);
        any_sample |= out[p] != 0;
      }
      if (any_sample && !Prepare(triangle, raster_quad, s, in, out, z, weights)) return false;
    }
    return true;
  }

  bool AllSamplesOccluded(const Quad& quad, const std::array<uint32_t, 4>& samples,
                          const std::array<std::array<double, kMaxSamples>, 4>& z) {
    const TileDepthBounds::Range range = bounds_->BlockRange(quad.x, quad.y);
    for (uint32_t p = 0; p < 4; ++p) {
      for (uint32_t s = 0; s < plan_.pattern.count; ++s) {
        if (((samples[p] >> s) & 1) == 0) continue;
        const double fragment = DepthToAttachment(plan_.depth->state, plan_.representation, z[p][s]);
        if (!FailsAgainstRange(plan_.depth->state.compare_op, fragment, range.min, range.max)) {
          return false;
        }
      }
    }
    return true;
  }

  bool Test(int32_t x, int32_t y, uint32_t s, double z, bool front_facing) {
    const SampleTestResult r =
        TestSample(plan_.depth, plan_.stencil, plan_.representation, static_cast<uint32_t>(x),
                   static_cast<uint32_t>(y), s, z, front_facing, tests_);
    if (r.depth_written && bounds_) bounds_->MarkWritten(x, y);
    return r.pass;
  }

  static constexpr uint32_t kAllSamples = ~0u;

  // Adds one invocation quad: every covered sample of its pixels (`sample` = kAllSamples), or
  // sample `sample` only. `input_samples` are SampleMaskIn, `samples` what goes on.
  bool Prepare(const RasterTriangle& triangle, const Quad& raster_quad, uint32_t sample,
               const std::array<uint32_t, 4>& input_samples, const std::array<uint32_t, 4>& samples,
               const std::array<std::array<double, kMaxSamples>, 4>& z,
               const std::array<QuadWeights, kMaxSamples>& sample_weights) {
    const uint32_t q = batch_.quad_count++;
    Quad quad{raster_quad.x, raster_quad.y, 0, 0};
    for (uint32_t p = 0; p < 4; ++p) {
      if (samples[p] != 0) {
        quad.coverage = static_cast<uint8_t>(quad.coverage | (1u << p));
        quad.samples = static_cast<uint16_t>(quad.samples | (samples[p] << (kMaxSamples * p)));
      }
    }
    batch_.quad[q] = quad;
    batch_.triangle[q] = &triangle;
    const bool at_sample = sample != kAllSamples;
    // The quad's four points: pixel centres, or sample `sample` of each pixel.
    // The weights there are AddQuad's when its sample points are these (sample shading, or the
    // one sample at the pixel centre).
    QuadPoints points;
    const QuadWeights* weights = nullptr;
    QuadWeights centre_weights;
    if (at_sample) {
      points = QuadSamplePoints(quad, sample);
      weights = &sample_weights[sample];
    } else {
      for (uint32_t p = 0; p < 4; ++p) {
        points.x[p] = PixelCentre(quad.x + static_cast<int32_t>(p & 1));
        points.y[p] = PixelCentre(quad.y + static_cast<int32_t>(p >> 1));
      }
      if (plan_.centre_is_sample_0) {
        weights = &sample_weights[0];
      } else {
        centre_weights = QuadWeightsAt(triangle.setup, points);
        weights = &centre_weights;
      }
    }
    QuadBarycentrics b;
    QuadBarycentricsAt(triangle.interpolants, *weights, plan_.needs, b);
    const FixedPoint offset = plan_.pattern.offset[at_sample ? sample : 0];
    const std::array<float, 2> sample_position = {static_cast<float>(offset.x) / kSubpixelScale,
                                                  static_cast<float>(offset.y) / kSubpixelScale};
    for (uint32_t pixel = 0; pixel < 4; ++pixel) {
      const uint32_t lane = 4 * q + pixel;
      const int64_t px = points.x[pixel], py = points.y[pixel];
      FragmentLane& l = batch_.lane[lane];
      l.frag_coord = {static_cast<float>(static_cast<double>(px) / kSubpixelScale),
                      static_cast<float>(static_cast<double>(py) / kSubpixelScale),
                      static_cast<float>(b.z[pixel]), static_cast<float>(b.inv_w[pixel])};
      l.front_facing = triangle.setup.front_facing;
      l.helper = samples[pixel] == 0;
      l.primitive_id = triangle.primitive_id;
      l.sample_id = at_sample ? sample : 0;
      l.sample_position = sample_position;
      l.sample_mask_in = input_samples[pixel];
      if (triangle.kind == PieceKind::kPoint) {
        l.point_coord = PointCoordAt(triangle, static_cast<double>(px) / kSubpixelScale,
                                     static_cast<double>(py) / kSubpixelScale);
      }
      lane_samples_[lane] = samples[pixel];
      lane_z_[lane] = z[pixel];
    }
    // Each varying from its words at the primitive's three vertices, for the quad's four lanes.
    const size_t words = batch_.varying_count;
    uint32_t* quad_varyings = batch_.varyings.data() + size_t{4 * q} * words;
    for (uint32_t c = 0; c < batch_.varying_count; ++c) {
      const VaryingSource& source = input_.varyings[c];
      std::array<uint32_t, 3> values;
      for (size_t k = 0; k < 3; ++k) {
        values[k] = input_.vertex_words[size_t{triangle.vertex[k]} * input_.words_per_vertex +
                                        source.vertex_word];
      }
      InterpolateQuadComponent(source.mode, values, triangle.provoking, b, quad_varyings + c, words);
    }
    if (batch_.quad_count == kQuadsPerBatch) return Flush();
    return true;
  }

  void WriteFragments(uint32_t covered) {
    const MultisampleState& ms = input_.multisample;
    for (uint32_t q = 0; q < batch_.quad_count; ++q) {
      const Quad& quad = batch_.quad[q];
      for (uint32_t pixel = 0; pixel < 4; ++pixel) {
        const uint32_t lane = 4 * q + pixel;
        if (((covered >> lane) & 1) == 0) continue;
        if (((batch_.kept >> lane) & 1) == 0) {
          ++counters_.discarded;
          continue;
        }
        uint32_t samples = lane_samples_[lane];
        if (input_.fragment_shader.writes_sample_mask) samples &= batch_.sample_mask[lane];
        std::array<uint32_t, 4>* outputs =
            batch_.color_count > 0 ? &batch_.color[size_t{lane} * batch_.color_count] : nullptr;
        if (ms.alpha_to_coverage && outputs != nullptr) {
          uint32_t a2c = AlphaToCoverageMask(std::bit_cast<float>((*outputs)[3]), plan_.pattern.count);
          // A sample-rate invocation's mask bit is its own sample's bit of the pixel mask.
          samples &= a2c;
        }
        if (samples == 0) {
          ++counters_.coverage_removed;
          continue;
        }
        const uint32_t x = static_cast<uint32_t>(quad.x) + (pixel & 1),
                       y = static_cast<uint32_t>(quad.y) + (pixel >> 1);
        const bool front = batch_.lane[lane].front_facing;
        if (!plan_.early) {
          for (uint32_t s = 0; s < plan_.pattern.count; ++s) {
            if (((samples >> s) & 1) == 0) continue;
            const double z = plan_.writes_depth ? static_cast<double>(batch_.frag_depth[lane])
                                                : lane_z_[lane][s];
            if (!Test(static_cast<int32_t>(x), static_cast<int32_t>(y), s, z, front)) {
              samples &= ~(1u << s);
            }
          }
        }
        if (samples == 0) continue;
        if (ms.alpha_to_one) {
          for (uint32_t t = 0; t < batch_.color_count; ++t) {
            outputs[t][3] = std::bit_cast<uint32_t>(1.0f);
          }
        }
        for (uint32_t s = 0; s < plan_.pattern.count; ++s) {
          if (((samples >> s) & 1) == 0) continue;
          for (uint32_t t = 0; t < batch_.color_count; ++t) {
            const size_t at = size_t{lane} * batch_.color_count + t;
            if (targets_.logic_op_enable) {
              WriteLogicOpFragment(targets_.color[t], x, y, s, batch_.color[at], targets_.logic_op);
            } else {
              plan_.color_writers[t].Write(x, y, s, batch_.color[at], batch_.color1[at],
                                           targets_.blend_constants);
            }
          }
        }
      }
    }
  }

  const DrawPlan& plan_;
  const DrawInput& input_;
  const DrawTargets& targets_;
  FragmentStage& stage_;
  FragmentBatch batch_;
  std::array<uint32_t, kLanesPerBatch> lane_samples_{};
  std::array<std::array<double, kMaxSamples>, kLanesPerBatch> lane_z_{};
  std::unique_ptr<TileDepthBounds> bounds_;
  FragmentTestCounters tests_;
  DrawCounters counters_;
};

void Accumulate(DrawCounters& total, const DrawCounters& part) {
  total.fragment_batches += part.fragment_batches;
  total.fragment_invocations += part.fragment_invocations;
  total.helper_invocations += part.helper_invocations;
  total.depth_failed += part.depth_failed;
  total.discarded += part.discarded;
  total.depth_bounds_failed += part.depth_bounds_failed;
  total.stencil_failed += part.stencil_failed;
  total.coverage_removed += part.coverage_removed;
  total.quads_sample_masked += part.quads_sample_masked;
  total.quads_hiz_rejected += part.quads_hiz_rejected;
  total.quads_early_rejected += part.quads_early_rejected;
  total.lanes_early_rejected += part.lanes_early_rejected;
  total.early_tested_quads += part.early_tested_quads;
  total.hiz_block_reads += part.hiz_block_reads;
}

// The depth bias of every triangle of the draw (polygons; the depth target fixes r).
void ApplyDepthBias(const DrawInput& input, const DrawTargets& targets,
                    std::vector<RasterTriangle>& triangles) {
  if (!input.depth_bias.enable || !targets.depth) return;
  const DepthRepresentation representation = DepthRepresentationOf(*targets.depth->view.format);
  for (RasterTriangle& t : triangles) {
    if (!t.biased) continue;
    const double max_abs_z = std::max(
        {std::fabs(t.interpolants.z[0]), std::fabs(t.interpolants.z[1]), std::fabs(t.interpolants.z[2])});
    t.depth_bias = DepthBiasOffset(input.depth_bias, representation,
                                   MaxDepthSlope(t.setup, t.interpolants), max_abs_z);
  }
}

}  // namespace

bool RasterizeDraw(const DrawInput& input, const DrawTargets& targets, FragmentStage& stage,
                   const DrawOptions& options, DrawCounters& counters) {
  if (!StandardSamplePattern(input.multisample.samples)) return false;
  std::vector<RasterTriangle> triangles;
  triangles.reserve(input.primitives.size());  // one each unless clipping splits it
  RasterState raster = input.raster;
  raster.samples = input.multisample.samples;
  SetUpPrimitives(raster, input.vertices, input.primitives, triangles, counters.setup);
  ApplyDepthBias(input, targets, triangles);
  const DrawPlan plan = MakePlan(input, targets, stage, options);
  const TileGrid grid = MakeTileGrid(ClipRectangle(input.raster));
  const std::vector<std::vector<uint32_t>> bins = BinTriangles(grid, triangles);
  // One batcher per tile, made when the tile's first quads arrive and flushed when the tile is
  // done (the loop runs a tile's triangles in order on one thread).
  std::vector<std::unique_ptr<TileBatcher>> batchers(grid.Count());
  std::atomic<bool> faulted{false};
  RunTiles(
      grid, triangles, bins, options.max_threads, options.skips,
      [&](uint32_t tile, const RasterTriangle& triangle, std::span<const Quad> quads) {
        if (faulted.load(std::memory_order_relaxed)) return;
        std::unique_ptr<TileBatcher>& batcher = batchers[tile];
        if (!batcher) batcher = std::make_unique<TileBatcher>(plan, stage, grid.Tile(tile));
        if (!batcher->Add(triangle, quads)) faulted = true;
      },
      counters.tiles,
      [&](uint32_t tile) {
        if (batchers[tile] && !faulted.load(std::memory_order_relaxed) &&
            !batchers[tile]->Flush()) {
          faulted = true;
        }
      },
      plan.pattern);
  for (const std::unique_ptr<TileBatcher>& batcher : batchers) {
    if (batcher) Accumulate(counters, batcher->counters());
  }
  return !faulted.load();
}

}  // namespace vksim::graphics
