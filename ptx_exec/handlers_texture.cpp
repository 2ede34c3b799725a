// PTX's texture and surface instructions (PTX ISA 9.0, 9.7.10 and 9.7.11) on the machine's
// texture unit (simt/texture_unit.h), the same image objects the SPIR-V executor's OpImage*
// handlers call, so both paths filter, convert and bound-check texels with one piece of code.
//
// Handles: a texture, sampler or surface operand is a .u64 register holding a root index of the
// launch (root << 48, like a buffer pointer) whose RootView names a simt::TextureObject; any
// other value faults the warp (kInvalidHandle), so a kernel can never make the executor follow a
// pointer it invented. A handle of a null descriptor names an object without an image: its
// reads give zeros and its writes are dropped, as on the SPIR-V path.
//
// What each instruction asks of the image:
//   tex with .f32 coordinates: a filtered sample. No lod modifier or .base: level 0 (there are no
//     derivatives in compute); .level: the lod operand; .grad: dPdx and dPdy. The optional offset
//     vector e and depth-compare value f are passed on. Array geometries take the layer as the
//     first, unsigned integer, element of c; cube geometries take a direction.
//   tex with .s32 coordinates: one texel, unfiltered (CUDA's tex1Dfetch; Vulkan's OpImageFetch),
//     at level 0 or tex.level's (integer) lod, plus the offset; outside the image it reads zero.
//   tld4.comp: the component of the four footprint texels (OpImageGather order: (i0,j1), (i1,j1),
//     (i1,j0), (i0,j0), counter-clockwise from the lower left as PTX defines it).
//   txq / suq: width, height, depth (of txq.level's level, else level 0), array_size (the view's
//     layers), num_mipmap_levels, num_samples.
//   suld.b / sust.b: the raw bytes of one texel; x is a byte offset (a multiple of the access
//     size), y and z are texel rows and slices. The access size must be the view's texel size
//     (an rgba8 surface is read with .b32, an rgba32f one with .v4.b32): another size faults,
//     never reinterprets. Out of range: .trap faults, .zero reads zero and drops the write,
//     .clamp moves to the nearest texel.
#include <algorithm>
#include <bit>
#include <cstdio>
#include <cmath>
#include <cstring>
#include <string>

#include "ptx_exec/program_internal.h"
#include "simt/texture_unit.h"

namespace vksim::ptx_exec {
namespace {

using simt::Instr;
using simt::Warp;

uint32_t Word(const Warp& w, uint32_t reg, uint32_t lane) {
  uint32_t v;
  std::memcpy(&v, w.regs + reg + size_t{lane} * 4, 4);
  return v;
}
float Float(const Warp& w, uint32_t reg, uint32_t lane) { return std::bit_cast<float>(Word(w, reg, lane)); }
int32_t Int(const Warp& w, uint32_t reg, uint32_t lane) { return static_cast<int32_t>(Word(w, reg, lane)); }

// The object a handle register names for `lane`, or null (the warp has faulted) when the value
// is not a handle of this launch.
const simt::TextureObject* Handle(Warp& w, uint32_t reg, uint32_t lane, const char* what) {
  uint64_t bits;
  std::memcpy(&bits, w.regs + reg + size_t{lane} * 8, 8);
  const uint64_t root = bits >> simt::kRootShift;
  if ((bits & simt::kOffsetMask) == 0 && root < w.root_count && w.roots[root].texture != nullptr) {
    return w.roots[root].texture;
  }
  char detail[128];
  std::snprintf(detail, sizeof(detail), "lane %u: the %s operand 0x%llx is not a handle of this launch", lane, what,
                static_cast<unsigned long long>(bits));
  simt::RaiseFault(w, w.program->code[w.pc - 1], simt::FaultKind::kInvalidHandle, lane, detail);
  return nullptr;
}

bool IsArrayed(TextureGeometry g) {
  return g == TextureGeometry::kA1d || g == TextureGeometry::kA2d || g == TextureGeometry::kACube;
}
uint32_t Dimensions(TextureGeometry g) {
  switch (g) {
    case TextureGeometry::k1d: case TextureGeometry::kA1d: return 1;
    case TextureGeometry::k2d: case TextureGeometry::kA2d: case TextureGeometry::k2dms: case TextureGeometry::kA2dms: return 2;
    case TextureGeometry::k3d: case TextureGeometry::kCube: case TextureGeometry::kACube: return 3;
    case TextureGeometry::kNone: return 0;
  }
  return 0;
}

void WriteWords(Warp& w, const TextureOp& t, uint32_t lane, const simt::TexelWords& texel) {
  for (uint32_t i = 0; i < t.value_count; ++i) {
    if (!t.sink[i]) std::memcpy(w.regs + t.values[i] + size_t{lane} * 4, &texel.words[i], 4);
  }
}

// The lane's sampling request: coordinates after the array index, the layer, lod, offsets, dref.
simt::SampleRequest RequestOf(const TextureOp& t, const Warp& w, uint32_t lane) {
  simt::SampleRequest req;
  const bool arrayed = IsArrayed(t.geometry);
  const uint32_t first = arrayed ? 1 : 0;
  const uint32_t dims = Dimensions(t.geometry);
  for (uint32_t d = 0; d < dims; ++d) req.coord[d] = Float(w, t.coords[first + d], lane);
  if (arrayed) req.array_layer = static_cast<float>(Word(w, t.coords[0], lane));
  if (t.has_offset) {
    for (uint32_t d = 0; d < std::min(dims, t.offset_count); ++d) req.offset[d] = Int(w, t.offset[d], lane);
  }
  if (t.has_dref) {
    req.has_dref = true;
    req.dref = Float(w, t.dref, lane);
  }
  if (t.has_lod) {
    req.lod_source = simt::LodSource::kExplicit;
    req.lod = Float(w, t.lod_reg, lane);
  } else if (t.has_gradients) {
    req.lod_source = simt::LodSource::kGradients;
    for (uint32_t d = 0; d < std::min(dims, t.grad_count); ++d) {
      req.ddx[d] = Float(w, t.grad_x[d], lane);
      req.ddy[d] = Float(w, t.grad_y[d], lane);
    }
  }
  return req;
}

// Integer texel coordinates and layer of a fetch (tex .s32) or a surface access (x in texels).
void TexelOf(const TextureOp& t, const Warp& w, uint32_t lane, std::array<int32_t, 3>& texel, int32_t& layer) {
  const bool arrayed = IsArrayed(t.geometry);
  const uint32_t first = arrayed ? 1 : 0;
  texel = {0, 0, 0};
  for (uint32_t d = 0; d < Dimensions(t.geometry); ++d) texel[d] = Int(w, t.coords[first + d], lane);
  layer = arrayed ? static_cast<int32_t>(std::min<uint32_t>(Word(w, t.coords[0], lane), INT32_MAX)) : 0;
}

bool Texture(const Instr& in, Warp& w) {
  const TextureOp& t = ProgramOf(w).textures[in.aux];
  bool ok = true;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    if (!ok) return;
    const simt::TextureObject* object = Handle(w, t.handle, l, "texture");
    const simt::TextureObject* sampler_object = object;
    if (object != nullptr && t.has_sampler) sampler_object = Handle(w, t.sampler, l, "sampler");
    if (object == nullptr || sampler_object == nullptr) {
      ok = false;
      return;
    }
    simt::TexelWords result;
    if (t.integer_coordinates) {
      std::array<int32_t, 3> texel;
      int32_t layer;
      TexelOf(t, w, l, texel, layer);
      if (t.has_offset) {
        for (uint32_t d = 0; d < std::min(Dimensions(t.geometry), t.offset_count); ++d) texel[d] += Int(w, t.offset[d], l);
      }
      if (object->image != nullptr) result = object->image->Load(texel, layer, t.has_lod ? Int(w, t.lod_reg, l) : 0);
    } else if (object->image != nullptr && sampler_object->sampler != nullptr) {
      const simt::SampleRequest req = RequestOf(t, w, l);
      result = t.operation == Operation::kTld4 ? object->image->Gather(*sampler_object->sampler, req, t.component)
                                               : object->image->Sample(*sampler_object->sampler, req);
    }
    WriteWords(w, t, l, result);
  });
  return ok;
}

bool Query(const Instr& in, Warp& w) {
  const TextureOp& t = ProgramOf(w).textures[in.aux];
  bool ok = true;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    if (!ok) return;
    const simt::TextureObject* object = Handle(w, t.handle, l, t.operation == Operation::kSuq ? "surface" : "texture");
    if (object == nullptr) {
      ok = false;
      return;
    }
    uint32_t value = 0;
    if (object->image != nullptr) {
      const simt::ImageExtent size = object->image->Size(t.has_lod ? Int(w, t.lod_reg, l) : 0);
      switch (t.query) {
        case TextureQuery::kWidth: value = size.width; break;
        case TextureQuery::kHeight: value = size.height; break;
        case TextureQuery::kDepth: value = size.depth; break;
        case TextureQuery::kArraySize: value = size.layers; break;
        case TextureQuery::kNumMipmapLevels: value = object->image->Levels(); break;
        case TextureQuery::kNumSamples: value = object->image->Samples(); break;
        case TextureQuery::kNone: break;
      }
    }
    std::memcpy(w.regs + t.values[0] + size_t{l} * 4, &value, 4);
  });
  return ok;
}

// suld.b / sust.b: the texel's bytes, or null (the warp may have faulted: `ok` says).
std::byte* SurfaceTexel(Warp& w, const TextureOp& t, uint32_t lane, uint32_t bytes, bool& ok) {
  const simt::TextureObject* object = Handle(w, t.handle, lane, "surface");
  if (object == nullptr) {
    ok = false;
    return nullptr;
  }
  if (object->image == nullptr) return nullptr;
  const simt::ShaderImage& image = *object->image;
  const uint32_t texel_bytes = image.RawTexelBytes();
  if (texel_bytes != bytes) {
    ok = simt::RaiseFault(w, w.program->code[w.pc - 1], simt::FaultKind::kOutOfBoundsAccess, lane,
                          "a " + std::to_string(bytes) + "-byte surface access to an image of " +
                              (texel_bytes == 0 ? std::string("texels that are not raw bytes")
                                                : std::to_string(texel_bytes) + "-byte texels"));
    return nullptr;
  }
  std::array<int32_t, 3> texel;
  int32_t layer;
  TexelOf(t, w, lane, texel, layer);
  const bool aligned = texel[0] % static_cast<int32_t>(bytes) == 0;
  texel[0] = texel[0] >= 0 ? texel[0] / static_cast<int32_t>(bytes) : -1;
  if (t.clamp == SurfaceClamp::kClamp) {
    const simt::ImageExtent size = image.Size(0);
    const uint32_t extent[3] = {size.width, size.height, size.depth};
    for (uint32_t d = 0; d < 3; ++d) texel[d] = std::clamp<int32_t>(texel[d], 0, static_cast<int32_t>(extent[d]) - 1);
    layer = std::clamp<int32_t>(layer, 0, static_cast<int32_t>(size.layers) - 1);
  }
  std::byte* address = aligned ? image.RawTexel(texel, layer) : nullptr;
  if (address == nullptr && t.clamp == SurfaceClamp::kTrap) {
    ok = simt::RaiseFault(w, w.program->code[w.pc - 1], simt::FaultKind::kOutOfBoundsAccess, lane,
                          "lane " + std::to_string(lane) + ": surface coordinates outside the image (.trap)");
  }
  return address;
}

bool SurfaceLoad(const Instr& in, Warp& w) {
  const TextureOp& t = ProgramOf(w).textures[in.aux];
  const uint32_t bytes = t.value_bytes * t.value_count;
  bool ok = true;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    if (!ok) return;
    const std::byte* texel = SurfaceTexel(w, t, l, bytes, ok);
    if (!ok) return;
    for (uint32_t i = 0; i < t.value_count; ++i) {
      uint64_t value = 0;
      if (texel != nullptr) std::memcpy(&value, texel + i * t.value_bytes, t.value_bytes);
      if (!t.sink[i]) std::memcpy(w.regs + t.values[i] + size_t{l} * t.value_bytes, &value, t.value_bytes);
    }
  });
  return ok;
}

bool SurfaceStore(const Instr& in, Warp& w) {
  const TextureOp& t = ProgramOf(w).textures[in.aux];
  const uint32_t bytes = t.value_bytes * t.value_count;
  bool ok = true;
  simt::ForEachLane(w.active & w.may_store, [&](uint32_t l) {
    if (!ok) return;
    std::byte* texel = SurfaceTexel(w, t, l, bytes, ok);
    if (!ok || texel == nullptr) return;  // out of range (.zero): dropped
    for (uint32_t i = 0; i < t.value_count; ++i) {
      std::memcpy(texel + i * t.value_bytes, w.regs + t.values[i] + size_t{l} * t.value_bytes, t.value_bytes);
    }
  });
  return ok;
}

}  // namespace

simt::Handler PickTexture(Operation op) {
  if (op == Operation::kTex || op == Operation::kTld4) return &Texture;
  if (op == Operation::kTxq || op == Operation::kSuq) return &Query;
  if (op == Operation::kSuld) return &SurfaceLoad;
  if (op == Operation::kSust) return &SurfaceStore;
  return nullptr;
}

}  // namespace vksim::ptx_exec
