// Texel reads and writes through the format table, and vkCmdBlitImage's scaled copy (spec,
// "Image Copies With Scaling"): each destination texel center maps linearly into the source
// region; the source is sampled there with the blit's filter and clamp-to-edge addressing.
#include "graphics/image_access.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "graphics/astc_decoder.h"
#include "graphics/bc_decoder.h"

namespace vksim::graphics {

Texel ReadTexel(const SubresourceView& view, uint32_t x, uint32_t y, uint32_t z, uint32_t aspect) {
  const FormatInfo& format = *view.format;
  if (format.encoding == Encoding::kAstc) {
    std::vector<Texel> block(format.block_width * format.block_height);
    if (!DecodeAstcBlock(format, view.BlockAt(x, y, z), block)) return Texel{};
    return block[(y % format.block_height) * format.block_width + x % format.block_width];
  }
  if (IsBcEncoding(format.encoding)) return DecodeBcTexel(format, view.BlockAt(x, y, z), x % 4, y % 4);
  return DecodeTexel(format, view.BlockAt(x, y, z), aspect);
}

void WriteTexel(const SubresourceView& view, uint32_t x, uint32_t y, uint32_t z, uint32_t aspect,
                const Texel& value) {
  EncodeTexel(*view.format, value, view.BlockAt(x, y, z), aspect);
}

namespace {

// The source coordinate (in texels, continuous) of destination texel center `d`.
double MapToSource(int32_t d, int32_t dst0, int32_t dst1, int32_t src0, int32_t src1) {
  const double scale = static_cast<double>(src1 - src0) / static_cast<double>(dst1 - dst0);
  return src0 + (d + 0.5 - dst0) * scale;
}

int32_t ClampIndex(int64_t i, uint32_t size) {
  return static_cast<int32_t>(std::clamp<int64_t>(i, 0, static_cast<int64_t>(size) - 1));
}

Texel Mix(const Texel& a, const Texel& b, double weight) {
  Texel out = a;
  for (size_t c = 0; c < 4; ++c) out.f[c] = a.f[c] * (1 - weight) + b.f[c] * weight;
  return out;
}

Texel Sample(const SubresourceView& src, double u, double v, double w, uint32_t aspect,
             BlitFilter filter) {
  if (filter == BlitFilter::kNearest) {
    return ReadTexel(src, ClampIndex(static_cast<int64_t>(std::floor(u)), src.width),
                     ClampIndex(static_cast<int64_t>(std::floor(v)), src.height),
                     ClampIndex(static_cast<int64_t>(std::floor(w)), src.depth), aspect);
  }
  // Linear: the 2x2(x2) texels around (u - 0.5, v - 0.5, w - 0.5), weighted by distance.
  const double fu = u - 0.5, fv = v - 0.5, fw = w - 0.5;
  const int64_t i0 = static_cast<int64_t>(std::floor(fu)), j0 = static_cast<int64_t>(std::floor(fv)),
                k0 = static_cast<int64_t>(std::floor(fw));
  const double a = fu - static_cast<double>(i0), b = fv - static_cast<double>(j0),
               c = fw - static_cast<double>(k0);
  auto at = [&](int64_t i, int64_t j, int64_t k) {
    return ReadTexel(src, ClampIndex(i, src.width), ClampIndex(j, src.height),
                     ClampIndex(k, src.depth), aspect);
  };
  const bool has_depth = src.depth > 1;
  Texel front = Mix(Mix(at(i0, j0, k0), at(i0 + 1, j0, k0), a),
                    Mix(at(i0, j0 + 1, k0), at(i0 + 1, j0 + 1, k0), a), b);
  if (!has_depth) return front;
  Texel back = Mix(Mix(at(i0, j0, k0 + 1), at(i0 + 1, j0, k0 + 1), a),
                   Mix(at(i0, j0 + 1, k0 + 1), at(i0 + 1, j0 + 1, k0 + 1), a), b);
  return Mix(front, back, c);
}

}  // namespace

void BlitRegion(const SubresourceView& src, Offset3 src0, Offset3 src1, const SubresourceView& dst,
                Offset3 dst0, Offset3 dst1, uint32_t aspect, BlitFilter filter) {
  const int32_t x_lo = std::min(dst0.x, dst1.x), x_hi = std::max(dst0.x, dst1.x);
  const int32_t y_lo = std::min(dst0.y, dst1.y), y_hi = std::max(dst0.y, dst1.y);
  const int32_t z_lo = std::min(dst0.z, dst1.z), z_hi = std::max(dst0.z, dst1.z);
  for (int32_t z = z_lo; z < z_hi; ++z) {
    const double w = MapToSource(z, dst0.z, dst1.z, src0.z, src1.z);
    for (int32_t y = y_lo; y < y_hi; ++y) {
      const double v = MapToSource(y, dst0.y, dst1.y, src0.y, src1.y);
      for (int32_t x = x_lo; x < x_hi; ++x) {
        const double u = MapToSource(x, dst0.x, dst1.x, src0.x, src1.x);
        WriteTexel(dst, static_cast<uint32_t>(x), static_cast<uint32_t>(y), static_cast<uint32_t>(z),
                   aspect, Sample(src, u, v, w, aspect, filter));
      }
    }
  }
}

}  // namespace vksim::graphics
