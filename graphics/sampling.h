// Texel sampling as pure functions of plain data (Vulkan spec, "Image Operations": "Texel
// Coordinate Systems", "Wrapping Operation", "Texel Replacement", "Depth Compare Operation",
// "Texel Filtering", "Level-of-Detail Operation", "Image Level(s) Selection", "Texel Gathering").
// The ICD fills a SamplerState from a VkSampler and a SampledImage from a view; shader image
// instructions (and later the rasterizer) call Sample/Gather/Fetch with coordinates per lane.
//
// Precision: coordinates, weights and LOD are computed in double, so filtering weights carry far
// more than the advertised subTexelPrecisionBits (8) and mipmapPrecisionBits (8).
// Cube views (SampledImage::cube) take a direction as coordinates: it selects a face and face
// coordinates (cube_map.h); nearest filtering clamps to the face's edges and linear filtering
// reads across them into the neighbouring faces, corners averaging the three texels that meet
// there ("Cube Map Edge Handling"); the sampler's address modes do not apply.
// Not here: anisotropy, which vksim does not advertise.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "graphics/format.h"
#include "graphics/image_access.h"

namespace vksim::graphics {

enum class Filter : uint8_t { kNearest, kLinear };
enum class MipmapMode : uint8_t { kNearest, kLinear };
enum class AddressMode : uint8_t { kRepeat, kMirroredRepeat, kClampToEdge, kClampToBorder, kMirrorClampToEdge };
enum class BorderColor : uint8_t { kTransparentBlack, kOpaqueBlack, kOpaqueWhite };
enum class CompareOp : uint8_t { kNever, kLess, kEqual, kLessOrEqual, kGreater, kNotEqual, kGreaterOrEqual, kAlways };
// VkComponentSwizzle's values after IDENTITY is resolved.
enum class Swizzle : uint8_t { kZero, kOne, kR, kG, kB, kA };

struct SamplerState {
  Filter mag_filter = Filter::kNearest;
  Filter min_filter = Filter::kNearest;
  MipmapMode mipmap_mode = MipmapMode::kNearest;
  std::array<AddressMode, 3> address{AddressMode::kRepeat, AddressMode::kRepeat, AddressMode::kRepeat};
  double mip_lod_bias = 0, min_lod = 0, max_lod = 1000;
  bool compare_enable = false;
  CompareOp compare_op = CompareOp::kNever;
  BorderColor border = BorderColor::kTransparentBlack;
  bool unnormalized = false;
};

constexpr uint32_t kMaxLevels = 16;

// One view as sampling sees it: its levels (level 0 = the view's base level) and layers.
struct SampledImage {
  const FormatInfo* format = nullptr;
  uint32_t aspect = kAspectColor;  // which aspect a depth/stencil view reads
  uint32_t dimensions = 2;         // 1, 2 or 3 coordinates address a texel (arrays add a layer)
  bool cube = false;               // a cube or cube-array view: six layers (faces) per cube
  uint32_t level_count = 1, layer_count = 1;
  // Level l of layer a: levels[l] with data advanced by a * layer_pitch.
  std::array<SubresourceView, kMaxLevels> levels{};
  size_t layer_pitch = 0;
  std::array<Swizzle, 4> swizzle{Swizzle::kR, Swizzle::kG, Swizzle::kB, Swizzle::kA};
};

struct SampleCoordinates {
  std::array<double, 3> coord{};      // s, t, r (normalized unless the sampler says otherwise);
                                      // cube views: the direction
  double array_layer = 0;             // unrounded layer coordinate of arrayed views (cube
                                      // arrays: the cube)
  std::array<int32_t, 3> offset{};    // ConstOffset / Offset operands
};

// The level of detail before clamping: an explicit Lod, or log2 of the scale factor from
// gradients (spec: rho = max of the lengths of the scaled derivative vectors). For cube views
// the gradients are the direction's, at `coord` (they become the face coordinates' first).
double LodFromGradients(const SampledImage& image, const std::array<double, 3>& coord,
                        std::array<double, 3> ddx, std::array<double, 3> ddy);

// Filtered, converted, swizzled RGBA at `at` with level of detail `lod` (before bias and
// clamps; the shader's Bias operand is added by the caller). With `dref`, returns the
// filtered depth-compare results in component 0.
Texel Sample(const SamplerState& sampler, const SampledImage& image, const SampleCoordinates& at,
             double lod, std::optional<double> dref = std::nullopt);

// OpImageGather / OpImageDrefGather: the four texels of the bilinear footprint at level 0
// (i0j1, i1j1, i1j0, i0j0 order), component `component` of each (or compare results).
Texel Gather(const SamplerState& sampler, const SampledImage& image, const SampleCoordinates& at,
             uint32_t component, std::optional<double> dref = std::nullopt);

// OpImageFetch / OpImageRead: texel (i, j, k) of `level` and `layer`, converted and swizzled,
// unfiltered. Out of bounds (any coordinate, the layer or the level) it reads (0, 0, 0, 0), one
// of the two results robustImageAccess allows, and never touches memory outside the image.
Texel Fetch(const SampledImage& image, std::array<int64_t, 3> texel, int64_t layer, int64_t level);

// Helpers exposed for tests: the wrapping operation (a dimension of size 0 wraps every
// coordinate to -1, outside) and the compare.
int64_t WrapTexel(int64_t i, int64_t size, AddressMode mode);
bool Compare(CompareOp op, double reference, double texel);

}  // namespace vksim::graphics
