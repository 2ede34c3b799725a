// TextureImage and TextureSampler (texture_unit.h): the texture unit's requests answered by the
// sampling functions (sampling.h) and the format table, results converted to the 32-bit words a
// shader reads (Vulkan spec, "Texel Input Operations": float-class formats give floats, integer
// formats integers) and stored words converted back ("Texel Output Operations": the format's
// encode clamps, rounds and saturates). Every access outside the view reads zero or is dropped
// (robustImageAccess) and computes no address outside the image.
#include "graphics/texture_unit.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace vksim::graphics {
namespace {

const SamplerState& StateOf(const simt::ShaderSampler& sampler) {
  return static_cast<const TextureSampler&>(sampler).state();  // the only kind (texture_unit.h)
}

SampleCoordinates CoordinatesOf(const simt::SampleRequest& request) {
  SampleCoordinates at;
  for (size_t d = 0; d < 3; ++d) {
    at.coord[d] = request.coord[d];
    at.offset[d] = request.offset[d];
  }
  at.array_layer = request.array_layer;
  return at;
}

// The sampler with the request's MinLod operand applied (it raises the sampler's minLod).
SamplerState WithMinLod(const SamplerState& state, const simt::SampleRequest& request) {
  SamplerState s = state;
  s.min_lod = std::max<double>(s.min_lod, request.min_lod);
  s.max_lod = std::max(s.max_lod, s.min_lod);
  return s;
}

}  // namespace

TextureImage TextureImage::TexelBuffer(const FormatInfo& format, std::byte* data, uint32_t elements) {
  SampledImage image;
  image.format = &format;
  image.aspect = kAspectColor;
  image.dimensions = 1;
  image.level_count = 1;
  image.layer_count = 1;
  image.levels[0] = {&format, data, elements, 1, 1, size_t{elements} * format.texel_bytes,
                     size_t{elements} * format.texel_bytes};
  return TextureImage(image);
}

simt::TexelWords TextureImage::ToWords(const Texel& texel) const {
  simt::TexelWords out;
  const TexelClass texel_class = image_.format->texel_class(image_.aspect);
  for (size_t c = 0; c < 4; ++c) {
    out.words[c] = texel_class == TexelClass::kFloat
                       ? std::bit_cast<uint32_t>(static_cast<float>(texel.f[c]))
                       : static_cast<uint32_t>(texel.i[c]);
  }
  return out;
}

Texel TextureImage::FromWords(const simt::TexelWords& words) const {
  Texel t;
  const TexelClass texel_class = image_.format->texel_class(image_.aspect);
  for (size_t c = 0; c < 4; ++c) {
    switch (texel_class) {
      case TexelClass::kFloat: t.f[c] = std::bit_cast<float>(words.words[c]); break;
      case TexelClass::kUint: t.i[c] = words.words[c]; break;
      case TexelClass::kSint:
        t.i[c] = static_cast<uint64_t>(int64_t{static_cast<int32_t>(words.words[c])});
        break;
    }
  }
  return t;
}

double TextureImage::RequestedLod(const simt::SampleRequest& request) const {
  double lod = 0;
  switch (request.lod_source) {
    case simt::LodSource::kZero: lod = 0; break;
    case simt::LodSource::kExplicit: lod = request.lod; break;
    case simt::LodSource::kGradients: {
      const std::array<double, 3> coord{request.coord[0], request.coord[1], request.coord[2]};
      const std::array<double, 3> ddx{request.ddx[0], request.ddx[1], request.ddx[2]};
      const std::array<double, 3> ddy{request.ddy[0], request.ddy[1], request.ddy[2]};
      lod = LodFromGradients(image_, coord, ddx, ddy);
      break;
    }
  }
  return lod + request.bias;
}

simt::TexelWords TextureImage::Sample(const simt::ShaderSampler& sampler,
                                      const simt::SampleRequest& request) const {
  const SamplerState state = WithMinLod(StateOf(sampler), request);
  std::optional<double> dref;
  if (request.has_dref) dref = request.dref;
  return ToWords(graphics::Sample(state, image_, CoordinatesOf(request), RequestedLod(request), dref));
}

simt::TexelWords TextureImage::Gather(const simt::ShaderSampler& sampler,
                                      const simt::SampleRequest& request, uint32_t component) const {
  std::optional<double> dref;
  if (request.has_dref) dref = request.dref;
  return ToWords(graphics::Gather(StateOf(sampler), image_, CoordinatesOf(request), component & 3u, dref));
}

std::array<float, 2> TextureImage::QueryLod(const simt::ShaderSampler& sampler,
                                            const simt::SampleRequest& request) const {
  // Spec, "Level-of-Detail Operation" / OpImageQueryLod: x is the level accessed (after bias and
  // clamps, within the view's levels), y the LOD relative to the base level before that clamp.
  const SamplerState& state = StateOf(sampler);
  double lambda = RequestedLod(request) + state.mip_lod_bias;
  if (std::isnan(lambda)) lambda = 0;
  lambda = std::clamp(lambda, state.min_lod, state.max_lod);
  double accessed = std::clamp(lambda, 0.0, static_cast<double>(image_.level_count - 1));
  if (state.mipmap_mode == MipmapMode::kNearest) accessed = std::max(0.0, std::ceil(accessed + 0.5) - 1);
  return {static_cast<float>(accessed), static_cast<float>(lambda)};
}

simt::TexelWords TextureImage::Load(std::array<int32_t, 3> texel, int32_t layer, int32_t level) const {
  return ToWords(Fetch(image_, {texel[0], texel[1], texel[2]}, layer, level));
}

std::byte* TextureImage::TexelAddress(std::array<int32_t, 3> texel, int32_t layer) const {
  if (layer < 0 || static_cast<uint32_t>(layer) >= image_.layer_count) return nullptr;
  const SubresourceView& view = image_.levels[0];
  if (view.format->compressed()) return nullptr;  // compressed formats are never stored
  const std::array<int64_t, 3> size{view.width, view.height, view.depth};
  for (uint32_t d = 0; d < 3; ++d) {
    if (d >= image_.dimensions) texel[d] = 0;
    if (texel[d] < 0 || texel[d] >= size[d]) return nullptr;
  }
  return view.BlockAt(static_cast<uint32_t>(texel[0]), static_cast<uint32_t>(texel[1]),
                      static_cast<uint32_t>(texel[2])) +
         static_cast<size_t>(layer) * image_.layer_pitch;
}

void TextureImage::Store(std::array<int32_t, 3> texel, int32_t layer, const simt::TexelWords& value) const {
  std::byte* address = TexelAddress(texel, layer);
  if (address == nullptr) return;  // robustImageAccess: dropped
  EncodeTexel(*image_.format, FromWords(value), address, image_.aspect);
}

std::byte* TextureImage::AtomicTexel(std::array<int32_t, 3> texel, int32_t layer) const {
  const FormatId id = image_.format->id;
  if (id != FormatId::kR32_UINT && id != FormatId::kR32_SINT) return nullptr;
  return TexelAddress(texel, layer);
}

uint32_t TextureImage::RawTexelBytes() const {
  const FormatInfo& format = *image_.format;
  // A combined depth/stencil texel is not one run of bytes of the view's aspect.
  if (format.compressed() || (format.has_depth() && format.has_stencil())) return 0;
  return format.texel_bytes;
}

std::byte* TextureImage::RawTexel(std::array<int32_t, 3> texel, int32_t layer) const {
  return RawTexelBytes() != 0 ? TexelAddress(texel, layer) : nullptr;
}

simt::ImageExtent TextureImage::Size(int32_t level) const {
  if (level < 0 || static_cast<uint32_t>(level) >= image_.level_count) return {0, 0, 0, 0};
  const SubresourceView& view = image_.levels[static_cast<size_t>(level)];
  simt::ImageExtent extent;
  extent.width = view.width;
  extent.height = image_.dimensions >= 2 ? view.height : 1;
  extent.depth = image_.dimensions >= 3 ? view.depth : 1;
  extent.layers = image_.layer_count;
  return extent;
}

}  // namespace vksim::graphics
