// The machine's texture unit: what a shader lane may ask of an image or a sampler, as plain
// requests and results, so that any executor (SPIR-V's OpImage* instructions today, PTX's
// tex/tld4/suld/sust later) reaches images the same way without knowing formats, filtering or
// the API that created them. The ICD hands concrete images and samplers (graphics/texture_unit.h
// implements them with the format table and the sampling functions) to the executor with the
// descriptors it binds; the executor calls them per lane, from any worker thread, so every
// implementation is immutable once created.
//
// Results and stored values are four 32-bit words: float bits for float-class formats (UNORM,
// SNORM, SFLOAT, sRGB, ...), integers for UINT/SINT ones (SINT sign-extended), as a shader's
// 32-bit sampled type reads them (Vulkan spec, "Texel Input Operations" / "Texel Output
// Operations"). Robust image access (robustImageAccess): a load outside the image, its layers or
// its levels reads zero (0, 0, 0, 0 here), a store there is dropped, and neither touches memory
// outside the image.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace vksim::simt {

struct TexelWords {
  std::array<uint32_t, 4> words{};
};

// How a sample's level of detail is found.
enum class LodSource : uint8_t {
  kZero,       // ImplicitLod where there are no derivatives (compute): LOD 0, plus any bias
  kExplicit,   // the Lod operand
  kGradients,  // the Grad operands' derivatives
};

// One lane's sampling request (OpImageSample*, OpImageGather, OpImageQueryLod). The executor
// has already divided by q for Proj variants and split the array layer off the coordinates.
struct SampleRequest {
  std::array<float, 3> coord{};     // s, t, r (normalized unless the sampler is unnormalized)
  float array_layer = 0;            // arrayed views: the unrounded layer coordinate
  std::array<int32_t, 3> offset{};  // Offset / ConstOffset operands (0 when absent)
  LodSource lod_source = LodSource::kZero;
  float lod = 0;                    // kExplicit: the Lod operand
  float bias = 0;                   // the Bias operand (0 when absent)
  float min_lod = 0;                // the MinLod operand (0 when absent)
  std::array<float, 3> ddx{}, ddy{};  // kGradients
  bool has_dref = false;            // Dref variants: compare against `dref`
  float dref = 0;
};

// Width, height, depth and array layers of one level (1 where the view has no such dimension).
struct ImageExtent {
  uint32_t width = 1, height = 1, depth = 1, layers = 1;
};

// A sampler as the texture unit sees it; its contents are the implementation's.
class ShaderSampler {
 public:
  virtual ~ShaderSampler() = default;
};

// An image view or a texel-buffer view as a shader sees it. Texel coordinates are signed so
// that out-of-range requests arrive unchanged and are answered by the robustness rule above.
class ShaderImage {
 public:
  virtual ~ShaderImage() = default;

  // OpImageSample*: filtered, converted, swizzled RGBA (or the compare result in word 0).
  virtual TexelWords Sample(const ShaderSampler& sampler, const SampleRequest& request) const = 0;
  // OpImageGather / OpImageDrefGather: `component` of the four footprint texels at level 0.
  virtual TexelWords Gather(const ShaderSampler& sampler, const SampleRequest& request,
                            uint32_t component) const = 0;
  // OpImageQueryLod: (the level the sampler would access, the LOD before clamping to levels).
  virtual std::array<float, 2> QueryLod(const ShaderSampler& sampler,
                                        const SampleRequest& request) const = 0;
  // OpImageFetch (any level) and OpImageRead (level 0): one texel, unfiltered.
  virtual TexelWords Load(std::array<int32_t, 3> texel, int32_t layer, int32_t level) const = 0;
  // OpImageWrite: encodes `value` into one texel of level 0.
  virtual void Store(std::array<int32_t, 3> texel, int32_t layer, const TexelWords& value) const = 0;
  // OpImageTexelPointer: the 4-byte texel an image atomic works on (R32_UINT / R32_SINT views),
  // or null when the texel is outside the image (the atomic then does nothing and returns 0).
  virtual std::byte* AtomicTexel(std::array<int32_t, 3> texel, int32_t layer) const = 0;
  // PTX's suld.b / sust.b move texels unformatted: the bytes of one texel of the view's
  // uncompressed format (0 for formats whose texels are not one run of bytes: compressed,
  // combined depth/stencil), and the texel's address in level 0, or null outside the image.
  virtual uint32_t RawTexelBytes() const = 0;
  virtual std::byte* RawTexel(std::array<int32_t, 3> texel, int32_t layer) const = 0;
  // OpImageQuerySize(Lod), OpImageQueryLevels, OpImageQuerySamples.
  virtual ImageExtent Size(int32_t level) const = 0;
  virtual uint32_t Levels() const = 0;
  virtual uint32_t Samples() const = 0;
};

// What a PTX texture or surface handle names (a .u64 kernel parameter of a texture object, in
// CUDA's terms): an image, with the sampler that filters it for tex/tld4 (null for surfaces and
// for images sampled through a separate sampler handle); a handle of a sampler alone has no
// image. The launch owns these; a handle register holds the root that points at one
// (simt/warp.h RootView::texture), so an invalid handle is caught, never dereferenced.
struct TextureObject {
  const ShaderImage* image = nullptr;
  const ShaderSampler* sampler = nullptr;
};

}  // namespace vksim::simt
