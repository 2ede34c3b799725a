// Sampling (sampling.h), step by step as the spec's "Image Operations" chapter orders it:
// level-of-detail and level selection, scaling to texel space with offsets, the wrapping
// operation per address mode, texel replacement by the border color, per-texel depth compare,
// then nearest or linear filtering within a level and between two levels, and the view's
// component swizzle last.
#include "graphics/sampling.h"

#include <algorithm>
#include <cmath>

#include "graphics/cube_map.h"

namespace vksim::graphics {
namespace {

int64_t Mirror(int64_t a) { return a >= 0 ? a : -(1 + a); }

int64_t PositiveModulo(int64_t a, int64_t n) {
  const int64_t r = a % n;
  return r < 0 ? r + n : r;
}

Texel BorderTexel(BorderColor border) {
  Texel t;
  const double alpha = border == BorderColor::kTransparentBlack ? 0.0 : 1.0;
  const double rgb = border == BorderColor::kOpaqueWhite ? 1.0 : 0.0;
  t.f = {rgb, rgb, rgb, alpha};
  t.i = {static_cast<uint64_t>(rgb), static_cast<uint64_t>(rgb), static_cast<uint64_t>(rgb),
         static_cast<uint64_t>(alpha)};
  return t;
}

Texel ApplySwizzle(const SampledImage& image, const Texel& t) {
  Texel out;
  for (size_t c = 0; c < 4; ++c) {
    switch (image.swizzle[c]) {
      case Swizzle::kZero: out.f[c] = 0; out.i[c] = 0; break;
      case Swizzle::kOne: out.f[c] = 1; out.i[c] = 1; break;
      case Swizzle::kR: out.f[c] = t.f[0]; out.i[c] = t.i[0]; break;
      case Swizzle::kG: out.f[c] = t.f[1]; out.i[c] = t.i[1]; break;
      case Swizzle::kB: out.f[c] = t.f[2]; out.i[c] = t.i[2]; break;
      case Swizzle::kA: out.f[c] = t.f[3]; out.i[c] = t.i[3]; break;
    }
  }
  return out;
}

SubresourceView LevelOfLayer(const SampledImage& image, uint32_t level, uint32_t layer) {
  SubresourceView view = image.levels[level];
  view.data += layer * image.layer_pitch;
  return view;
}

// The texel at wrapped integer coordinates, or the border color when a coordinate lies outside
// (CLAMP_TO_BORDER), depth-compared when `dref` is given. Cube views ignore the address modes:
// `seamless` (linear filtering, gathers) reads past a face's edge from the neighbouring face,
// otherwise coordinates clamp to the face.
struct Lookup {
  const SamplerState& sampler;
  const SampledImage& image;
  uint32_t level;
  uint32_t layer;  // cube views: the selected face's layer
  std::optional<double> dref;
  bool seamless = false;

  SubresourceView View() const { return LevelOfLayer(image, level, layer); }

  Texel At(int64_t i, int64_t j, int64_t k) const {
    Texel t = image.cube ? OnCube(i, j) : Wrapped(i, j, k);
    if (dref) {
      double reference = *dref;
      const bool unorm_depth = image.format->channels[0].numeric == NumericFormat::kUnorm;
      if (unorm_depth) reference = std::clamp(reference, 0.0, 1.0);
      t.f = {Compare(sampler.compare_op, reference, t.f[0]) ? 1.0 : 0.0, 0.0, 0.0, 1.0};
    }
    return t;
  }

 private:
  Texel Wrapped(int64_t i, int64_t j, int64_t k) const {
    const SubresourceView view = View();
    const std::array<int64_t, 3> size{view.width, view.height, view.depth};
    std::array<int64_t, 3> c{i, j, k};
    bool border = false;
    for (uint32_t d = 0; d < 3; ++d) {
      if (d >= image.dimensions) {
        c[d] = 0;
        continue;
      }
      c[d] = WrapTexel(c[d], size[d], sampler.address[d]);
      if (c[d] < 0 || c[d] >= size[d]) border = true;
    }
    return border ? BorderTexel(sampler.border)
                  : ReadTexel(view, static_cast<uint32_t>(c[0]), static_cast<uint32_t>(c[1]),
                              static_cast<uint32_t>(c[2]), image.aspect);
  }

  Texel FaceTexel(uint32_t face, int64_t i, int64_t j) const {
    const uint32_t cube_layer = layer - layer % kCubeFaces;
    return ReadTexel(LevelOfLayer(image, level, cube_layer + face), static_cast<uint32_t>(i),
                     static_cast<uint32_t>(j), 0, image.aspect);
  }

  Texel OnCube(int64_t i, int64_t j) const {
    const SubresourceView view = View();
    const int64_t size = view.width;  // cube faces are square
    if (size <= 0) return BorderTexel(sampler.border);
    const uint32_t face = layer % kCubeFaces;
    const int64_t ci = std::clamp<int64_t>(i, 0, size - 1), cj = std::clamp<int64_t>(j, 0, size - 1);
    const bool out_i = ci != i, out_j = cj != j;
    if (!seamless || (!out_i && !out_j)) return FaceTexel(face, ci, cj);
    if (out_i != out_j) {
      const graphics::CubeTexel across = AcrossCubeEdge(face, i, j, size);
      return FaceTexel(across.face, across.i, across.j);
    }
    // A corner: the average of the three texels that meet at the cube's corner.
    const graphics::CubeTexel across_i = AcrossCubeEdge(face, i, cj, size);
    const graphics::CubeTexel across_j = AcrossCubeEdge(face, ci, j, size);
    const std::array<Texel, 3> three{FaceTexel(face, ci, cj), FaceTexel(across_i.face, across_i.i, across_i.j),
                                     FaceTexel(across_j.face, across_j.i, across_j.j)};
    Texel average = three[0];
    for (size_t c = 0; c < 4; ++c) {
      average.f[c] = (three[0].f[c] + three[1].f[c] + three[2].f[c]) / 3;
      average.i[c] = (three[0].i[c] + three[1].i[c] + three[2].i[c]) / 3;
    }
    return average;
  }
};

Texel Weighted(const Texel& a, const Texel& b, double w) {
  Texel out = w < 0.5 ? a : b;  // integer components come from the nearer texel
  for (size_t c = 0; c < 4; ++c) out.f[c] = a.f[c] + (b.f[c] - a.f[c]) * w;
  return out;
}

// Texel-space coordinate of dimension d at `level`.
double Scaled(const SamplerState& sampler, const SubresourceView& view, const SampleCoordinates& at,
              uint32_t d) {
  const double size = d == 0 ? view.width : d == 1 ? view.height : view.depth;
  const double u = sampler.unnormalized ? at.coord[d] : at.coord[d] * size;
  return u + at.offset[d];
}

Texel SampleLevel(const SamplerState& sampler, const SampledImage& image, const SampleCoordinates& at,
                  uint32_t level, uint32_t layer, Filter filter, std::optional<double> dref) {
  const Lookup lookup{sampler, image, level, layer, dref, filter == Filter::kLinear};
  const SubresourceView view = lookup.View();
  std::array<double, 3> u{};
  for (uint32_t d = 0; d < image.dimensions; ++d) u[d] = Scaled(sampler, view, at, d);
  if (filter == Filter::kNearest) {
    return lookup.At(static_cast<int64_t>(std::floor(u[0])), static_cast<int64_t>(std::floor(u[1])),
                     static_cast<int64_t>(std::floor(u[2])));
  }
  std::array<int64_t, 3> i0{};
  std::array<double, 3> frac{};
  for (uint32_t d = 0; d < image.dimensions; ++d) {
    const double shifted = u[d] - 0.5;
    i0[d] = static_cast<int64_t>(std::floor(shifted));
    frac[d] = shifted - std::floor(shifted);
  }
  auto row = [&](int64_t j, int64_t k) {
    return Weighted(lookup.At(i0[0], j, k), lookup.At(i0[0] + 1, j, k), frac[0]);
  };
  if (image.dimensions == 1) return row(0, 0);
  auto plane = [&](int64_t k) { return Weighted(row(i0[1], k), row(i0[1] + 1, k), frac[1]); };
  if (image.dimensions == 2) return plane(0);
  return Weighted(plane(i0[2]), plane(i0[2] + 1), frac[2]);
}

uint32_t RoundedLayer(double a, uint32_t count) {
  const double rounded = std::nearbyint(a);  // round to nearest even
  return static_cast<uint32_t>(std::clamp(rounded, 0.0, static_cast<double>(count - 1)));
}

// Where a sample reads: the layer, and the coordinates within it (for cube views the selected
// face's layer and face coordinates).
struct Placed {
  SampleCoordinates at;
  uint32_t layer;
};

Placed Place(const SampledImage& image, const SampleCoordinates& at) {
  if (!image.cube) return {at, RoundedLayer(at.array_layer, image.layer_count)};
  const CubeFaceCoordinates face = SelectCubeFace(at.coord);
  const uint32_t cube = RoundedLayer(at.array_layer, std::max(1u, image.layer_count / kCubeFaces));
  SampleCoordinates on_face;
  on_face.coord = {face.s, face.t, 0};
  return {on_face, cube * kCubeFaces + face.face};
}

}  // namespace

int64_t WrapTexel(int64_t i, int64_t size, AddressMode mode) {
  // A level without texels in this dimension (a zero-element texel buffer's view, say) has no
  // texel to wrap onto: the coordinate stays outside, and the lookup reads the border.
  if (size <= 0) return -1;
  switch (mode) {
    case AddressMode::kRepeat:
      return PositiveModulo(i, size);
    case AddressMode::kMirroredRepeat:
      return (size - 1) - Mirror(PositiveModulo(i, 2 * size) - size);
    case AddressMode::kClampToEdge:
      return std::clamp<int64_t>(i, 0, size - 1);
    case AddressMode::kClampToBorder:
      return std::clamp<int64_t>(i, -1, size);
    case AddressMode::kMirrorClampToEdge:
      return std::clamp<int64_t>(Mirror(i), 0, size - 1);
  }
  return 0;
}

bool Compare(CompareOp op, double reference, double texel) {
  switch (op) {
    case CompareOp::kNever: return false;
    case CompareOp::kLess: return reference < texel;
    case CompareOp::kEqual: return reference == texel;
    case CompareOp::kLessOrEqual: return reference <= texel;
    case CompareOp::kGreater: return reference > texel;
    case CompareOp::kNotEqual: return reference != texel;
    case CompareOp::kGreaterOrEqual: return reference >= texel;
    case CompareOp::kAlways: return true;
  }
  return false;
}

double LodFromGradients(const SampledImage& image, const std::array<double, 3>& coord,
                        std::array<double, 3> ddx, std::array<double, 3> ddy) {
  if (image.cube) {
    const uint32_t face = SelectCubeFace(coord).face;
    const std::array<double, 2> dx = CubeFaceDerivative(face, coord, ddx);
    const std::array<double, 2> dy = CubeFaceDerivative(face, coord, ddy);
    ddx = {dx[0], dx[1], 0};
    ddy = {dy[0], dy[1], 0};
  }
  const std::array<double, 3> size{static_cast<double>(image.levels[0].width),
                                   static_cast<double>(image.levels[0].height),
                                   static_cast<double>(image.levels[0].depth)};
  double rx = 0, ry = 0;
  for (uint32_t d = 0; d < image.dimensions; ++d) {
    rx += (ddx[d] * size[d]) * (ddx[d] * size[d]);
    ry += (ddy[d] * size[d]) * (ddy[d] * size[d]);
  }
  const double rho = std::max(std::sqrt(rx), std::sqrt(ry));
  return std::log2(rho);  // rho == 0 gives -inf: magnification
}

Texel Sample(const SamplerState& sampler, const SampledImage& image, const SampleCoordinates& at,
             double lod, std::optional<double> dref) {
  if (image.level_count == 0) return BorderTexel(BorderColor::kTransparentBlack);
  const Placed placed = Place(image, at);
  const uint32_t layer = placed.layer;
  if (!sampler.compare_enable) dref.reset();
  if (sampler.unnormalized) {
    return ApplySwizzle(image, SampleLevel(sampler, image, placed.at, 0, layer, sampler.mag_filter, dref));
  }
  double lambda = lod + sampler.mip_lod_bias;
  if (std::isnan(lambda)) lambda = 0;
  lambda = std::clamp(lambda, sampler.min_lod, sampler.max_lod);
  const Filter filter = lambda > 0 ? sampler.min_filter : sampler.mag_filter;
  const double q = image.level_count - 1;
  const double d = std::clamp(lambda, 0.0, q);
  if (sampler.mipmap_mode == MipmapMode::kNearest) {
    const auto level = static_cast<uint32_t>(std::min(q, std::max(0.0, std::ceil(d + 0.5) - 1)));
    return ApplySwizzle(image, SampleLevel(sampler, image, placed.at, level, layer, filter, dref));
  }
  const auto hi = static_cast<uint32_t>(std::floor(d));
  const auto lo = static_cast<uint32_t>(std::min<double>(hi + 1, q));
  const double delta = d - std::floor(d);
  const Texel a = SampleLevel(sampler, image, placed.at, hi, layer, filter, dref);
  if (delta == 0 || lo == hi) return ApplySwizzle(image, a);
  return ApplySwizzle(image, Weighted(a, SampleLevel(sampler, image, placed.at, lo, layer, filter, dref), delta));
}

Texel Gather(const SamplerState& sampler, const SampledImage& image, const SampleCoordinates& at,
             uint32_t component, std::optional<double> dref) {
  if (!sampler.compare_enable) dref.reset();
  if (image.level_count == 0) return BorderTexel(BorderColor::kTransparentBlack);
  const Placed placed = Place(image, at);
  const Lookup lookup{sampler, image, 0, placed.layer, dref, true};
  const SubresourceView view = lookup.View();
  const int64_t i0 = static_cast<int64_t>(std::floor(Scaled(sampler, view, placed.at, 0) - 0.5));
  const int64_t j0 = static_cast<int64_t>(std::floor(Scaled(sampler, view, placed.at, 1) - 0.5));
  const std::array<std::array<int64_t, 2>, 4> order{{{i0, j0 + 1}, {i0 + 1, j0 + 1}, {i0 + 1, j0}, {i0, j0}}};
  Texel out;
  for (size_t n = 0; n < 4; ++n) {
    const Texel t = ApplySwizzle(image, lookup.At(order[n][0], order[n][1], 0));
    const size_t c = dref ? 0 : component;
    out.f[n] = t.f[c];
    out.i[n] = t.i[c];
  }
  return out;
}

Texel Fetch(const SampledImage& image, std::array<int64_t, 3> texel, int64_t layer, int64_t level) {
  Texel zero;
  zero.f = {0, 0, 0, 0};
  zero.i = {0, 0, 0, 0};
  if (level < 0 || level >= image.level_count || layer < 0 || layer >= image.layer_count) return zero;
  const SubresourceView view = LevelOfLayer(image, static_cast<uint32_t>(level), static_cast<uint32_t>(layer));
  const std::array<int64_t, 3> size{view.width, view.height, view.depth};
  for (uint32_t d = 0; d < 3; ++d) {
    if (d >= image.dimensions) texel[d] = 0;
    if (texel[d] < 0 || texel[d] >= size[d]) return zero;
  }
  return ApplySwizzle(image, ReadTexel(view, static_cast<uint32_t>(texel[0]), static_cast<uint32_t>(texel[1]),
                                       static_cast<uint32_t>(texel[2]), image.aspect));
}

}  // namespace vksim::graphics
