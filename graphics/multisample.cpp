// Sample patterns, alpha-to-coverage and resolves (see multisample.h).
#include "graphics/multisample.h"

#include <algorithm>
#include <cmath>

namespace vksim::graphics {

namespace {

SamplePattern MakePattern(std::initializer_list<FixedPoint> offsets) {
  SamplePattern p;
  p.count = static_cast<uint32_t>(offsets.size());
  uint32_t i = 0;
  for (const FixedPoint& o : offsets) p.offset[i++] = o;
  p.min_x = p.min_y = kSubpixelScale;
  p.max_x = p.max_y = 0;
  for (i = 0; i < p.count; ++i) {
    p.min_x = std::min(p.min_x, p.offset[i].x);
    p.min_y = std::min(p.min_y, p.offset[i].y);
    p.max_x = std::max(p.max_x, p.offset[i].x);
    p.max_y = std::max(p.max_y, p.offset[i].y);
  }
  return p;
}

}  // namespace

std::optional<SamplePattern> StandardSamplePattern(uint32_t count) {
  switch (count) {
    case 1:
      return SingleSamplePattern();
    case 2:
      return MakePattern({{192, 192}, {64, 64}});
    case 4:
      return MakePattern({{96, 32}, {224, 96}, {32, 160}, {160, 224}});
    default:
      return std::nullopt;
  }
}

uint32_t AlphaToCoverageMask(float alpha, uint32_t samples) {
  if (!(alpha > 0)) return 0;  // also NaN
  const double clamped = std::min(static_cast<double>(alpha), 1.0);
  const auto n = static_cast<uint32_t>(std::floor(clamped * samples + 0.5));
  return n >= 32 ? ~0u : (1u << n) - 1;
}

SubresourceView SamplePlane(const SubresourceView& view, uint32_t sample) {
  SubresourceView plane = view;
  plane.data = view.data + sample * view.sample_pitch;
  return plane;
}

void ResolveRegion(const SubresourceView& src, uint32_t src_layer, uint32_t samples,
                   const SubresourceView& dst, uint32_t dst_layer, uint32_t x0, uint32_t y0,
                   uint32_t width, uint32_t height, uint32_t aspect, ResolveMode mode) {
  const TexelClass texel_class = src.format->texel_class(aspect);
  if (aspect == kAspectColor) {
    mode = texel_class == TexelClass::kFloat ? ResolveMode::kAverage : ResolveMode::kSampleZero;
  }
  if (aspect == kAspectStencil && mode == ResolveMode::kAverage) mode = ResolveMode::kSampleZero;
  for (uint32_t y = y0; y < y0 + height; ++y) {
    for (uint32_t x = x0; x < x0 + width; ++x) {
      Texel result = ReadTexel(src, x, y, src_layer, aspect);
      for (uint32_t s = 1; s < samples; ++s) {
        const Texel t = ReadTexel(SamplePlane(src, s), x, y, src_layer, aspect);
        for (size_t c = 0; c < 4; ++c) {
          switch (mode) {
            case ResolveMode::kSampleZero:
              break;
            case ResolveMode::kAverage:
              result.f[c] += t.f[c];
              break;
            case ResolveMode::kMin:
              result.f[c] = std::min(result.f[c], t.f[c]);
              result.i[c] = std::min(result.i[c], t.i[c]);
              break;
            case ResolveMode::kMax:
              result.f[c] = std::max(result.f[c], t.f[c]);
              result.i[c] = std::max(result.i[c], t.i[c]);
              break;
          }
        }
      }
      if (mode == ResolveMode::kAverage) {
        for (double& f : result.f) f /= samples;
      }
      WriteTexel(dst, x, y, dst_layer, aspect, result);
    }
  }
}

}  // namespace vksim::graphics
