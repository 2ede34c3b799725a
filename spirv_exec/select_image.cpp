// Image instructions (SPIR-V 3.42.10, "Image Instructions"; Vulkan spec, "Image Operations"),
// run through the machine's texture unit (simt/texture_unit.h): the executor gathers each lane's
// operands into a plain request and the image object the ICD bound answers it, so no format,
// filter or address mode is known here.
//
// Values: an image or a sampler is one 8-byte register leaf per lane holding the texture unit's
// object (null for a null descriptor, which reads zero and drops stores); a sampled image is two
// leaves, image then sampler. A UniformConstant variable of such a type is a root whose view is
// its descriptor (stage_runner.cpp), so OpLoad, access chains into descriptor arrays and
// non-uniform indices work as they do for buffers.
//
// Level of detail: Explicit Lod and Grad operands are used as given; ImplicitLod takes its
// derivatives from the 2x2 quad in fragment shaders (coarse: the quad's first row and column)
// and is LOD 0 elsewhere (there are no derivatives in compute, and vksim advertises no compute
// derivatives). Bias and MinLod apply in both cases.
//
// Robust image access: coordinates outside the image, its layers or levels read zero and
// writes there are dropped (the texture unit's rule); OpImageTexelPointer gives null for such a
// texel, and atomics on it do nothing and return 0 (select_atomic.cpp).
//
// Cube images: sampling and gathers pass the direction (three coordinates, and the cube for
// cube arrays) and the texture unit selects the face; OpImageRead/Write and image atomics
// address a face as a layer (x, y, 6 * cube + face), and OpImageQuerySize gives (w, h) and the
// number of cubes, as the spec's "Image Query Instructions" define for Dim Cube.
//
// Input attachments (Dim SubpassData): OpImageRead reads the texel at the fragment's own pixel
// plus the coordinate operand (SubpassLoadHandler).
//
// Refused by name: multisampled images (subpassInputMS included), sparse residency, 16-bit or
// 64-bit texel types.
#include <cmath>
#include <cstring>

#include <spirv/unified1/spirv.hpp11>

#include "simt/texture_unit.h"
#include "spirv_exec/program_builder.h"
#include "spirv_exec/program_internal.h"
#include "spirv_exec/types.h"

namespace vksim::spirv_exec {
namespace {

constexpr uint32_t kNo = ImageOperation::kNoOperand;

const simt::ShaderImage* ImageAt(const Warp& w, uint32_t reg, uint32_t lane) {
  const uint64_t bits = *reinterpret_cast<const uint64_t*>(w.regs + reg + lane * 8);
  return reinterpret_cast<const simt::ShaderImage*>(bits);
}

// Leaf 1 of a sampled image: the sampler.
const simt::ShaderSampler* SamplerAt(const Warp& w, uint32_t reg, uint32_t lane) {
  const uint64_t bits = *reinterpret_cast<const uint64_t*>(w.regs + reg + (w.width + lane) * 8);
  return reinterpret_cast<const simt::ShaderSampler*>(bits);
}

float FloatAt(const Warp& w, uint32_t reg, uint32_t component, uint32_t lane) {
  float v;
  std::memcpy(&v, w.regs + reg + (component * w.width + lane) * 4, 4);
  return v;
}

int32_t IntAt(const Warp& w, uint32_t reg, uint32_t component, uint32_t lane) {
  int32_t v;
  std::memcpy(&v, w.regs + reg + (component * w.width + lane) * 4, 4);
  return v;
}

void WriteWords(Warp& w, uint32_t reg, uint32_t components, uint32_t lane, const simt::TexelWords& t) {
  for (uint32_t c = 0; c < components; ++c) {
    std::memcpy(w.regs + reg + (c * w.width + lane) * 4, &t.words[c], 4);
  }
}

const ImageOperation& OperationOf(const Instr& in, const Warp& w) {
  return ProgramOf(w).image_ops[in.aux];
}

// OpLoad of an image, sampler or sampled image variable: the descriptor's objects. r: result,
// a: pointer, n: leaves (1, or 2 for a sampled image), b: 1 when leaf 0 is the sampler.
bool LoadDescriptorHandler(const Instr& in, Warp& w) {
  const uint64_t* ptr = w.Reg<uint64_t>(in.a);
  uint64_t* r = w.Reg<uint64_t>(in.r);
  simt::ForEachLane(w.active, [&](uint32_t l) {
    uint64_t offset = 0;
    const RootView* view = LaneRoot(w, ptr[l], offset);
    const Descriptor* d = view != nullptr && view->base != nullptr && view->size >= sizeof(Descriptor)
                              ? reinterpret_cast<const Descriptor*>(view->base)
                              : nullptr;
    const auto image = reinterpret_cast<uint64_t>(d != nullptr ? d->image : nullptr);
    const auto sampler = reinterpret_cast<uint64_t>(d != nullptr ? d->sampler : nullptr);
    r[l] = in.b != 0 ? sampler : image;
    if (in.n == 2) r[w.width + l] = sampler;
  });
  return true;
}

// OpSampledImage: r leaf 0 = image a, leaf 1 = sampler b.
bool SampledImageHandler(const Instr& in, Warp& w) {
  uint64_t* r = w.Reg<uint64_t>(in.r);
  const uint64_t* image = w.Reg<uint64_t>(in.a);
  const uint64_t* sampler = w.Reg<uint64_t>(in.b);
  simt::ForEachLane(w.active, [&](uint32_t l) {
    r[l] = image[l];
    r[w.width + l] = sampler[l];
  });
  return true;
}

// OpImage: leaf 0 of a sampled image.
bool ImageOfHandler(const Instr& in, Warp& w) {
  uint64_t* r = w.Reg<uint64_t>(in.r);
  const uint64_t* a = w.Reg<uint64_t>(in.a);
  simt::ForEachLane(w.active, [&](uint32_t l) { r[l] = a[l]; });
  return true;
}

// The lane's sampling request: coordinates (divided by q for Proj), layer, offsets, LOD source.
simt::SampleRequest RequestOf(const ImageOperation& op, const Warp& w, uint32_t lane) {
  simt::SampleRequest req;
  float q = 1.0f;
  if (op.proj) q = FloatAt(w, op.coord, op.dims + (op.arrayed ? 1 : 0), lane);
  for (uint32_t d = 0; d < op.dims; ++d) req.coord[d] = FloatAt(w, op.coord, d, lane) / q;
  if (op.arrayed) req.array_layer = FloatAt(w, op.coord, op.dims, lane);
  if (op.offset != kNo) {
    for (uint32_t d = 0; d < op.dims; ++d) req.offset[d] = IntAt(w, op.offset, d, lane);
  }
  if (op.dref != kNo) {
    req.has_dref = true;
    req.dref = FloatAt(w, op.dref, 0, lane) / q;
  }
  if (op.bias != kNo) req.bias = FloatAt(w, op.bias, 0, lane);
  if (op.min_lod != kNo) req.min_lod = FloatAt(w, op.min_lod, 0, lane);
  if (op.lod != kNo) {
    req.lod_source = simt::LodSource::kExplicit;
    req.lod = FloatAt(w, op.lod, 0, lane);
  } else if (op.grad_x != kNo) {
    req.lod_source = simt::LodSource::kGradients;
    for (uint32_t d = 0; d < op.dims; ++d) {
      req.ddx[d] = FloatAt(w, op.grad_x, d, lane);
      req.ddy[d] = FloatAt(w, op.grad_y, d, lane);
    }
  } else if (op.implicit_lod && op.fragment) {
    // Coarse derivatives inside the lane's 2x2 quad (select_fragment.cpp's lane order).
    const uint32_t quad = lane & ~3u;
    req.lod_source = simt::LodSource::kGradients;
    for (uint32_t d = 0; d < op.dims; ++d) {
      auto at = [&](uint32_t l) {
        const float lq = op.proj ? FloatAt(w, op.coord, op.dims + (op.arrayed ? 1 : 0), l) : 1.0f;
        return FloatAt(w, op.coord, d, l) / lq;
      };
      req.ddx[d] = at(quad + 1) - at(quad);
      req.ddy[d] = at(quad + 2) - at(quad);
    }
  }
  return req;
}

// The result of an image instruction, lane by lane: `texel` gives the words of each active lane
// whose image (and sampler, when kSampled) is bound; every other lane gets zeros (a null
// descriptor). The first `components` words are written to register in.r.
template <bool kSampled, typename F>
bool TexelPerLane(const Instr& in, Warp& w, const ImageOperation& op, uint32_t components, F texel) {
  simt::ForEachLane(w.active, [&](uint32_t l) {
    const simt::ShaderImage* image = ImageAt(w, op.image, l);
    simt::TexelWords t;
    if constexpr (kSampled) {
      const simt::ShaderSampler* sampler = SamplerAt(w, op.image, l);
      if (image != nullptr && sampler != nullptr) t = texel(*image, *sampler, l);
    } else {
      if (image != nullptr) t = texel(*image, l);
    }
    WriteWords(w, in.r, components, l, t);
  });
  return true;
}

// OpImageSample* (a: sampled image, r: result of result_components words).
bool SampleHandler(const Instr& in, Warp& w) {
  const ImageOperation& op = OperationOf(in, w);
  return TexelPerLane<true>(in, w, op, op.result_components,
                            [&](const simt::ShaderImage& image, const simt::ShaderSampler& sampler, uint32_t l) {
                              return image.Sample(sampler, RequestOf(op, w, l));
                            });
}

// OpImageGather / OpImageDrefGather.
bool GatherHandler(const Instr& in, Warp& w) {
  const ImageOperation& op = OperationOf(in, w);
  return TexelPerLane<true>(
      in, w, op, op.result_components,
      [&](const simt::ShaderImage& image, const simt::ShaderSampler& sampler, uint32_t l) {
        simt::SampleRequest req = RequestOf(op, w, l);
        const uint32_t component = op.component != kNo ? static_cast<uint32_t>(IntAt(w, op.component, 0, l)) : 0;
        if (!op.has_const_offsets) return image.Gather(sampler, req, component);
        // Texel n of the footprint comes from the gather at offset n.
        simt::TexelWords t;
        for (uint32_t n = 0; n < 4; ++n) {
          req.offset = {op.const_offsets[n][0], op.const_offsets[n][1], 0};
          t.words[n] = image.Gather(sampler, req, component).words[n];
        }
        return t;
      });
}

// OpImageQueryLod: (level accessed, LOD computed).
bool QueryLodHandler(const Instr& in, Warp& w) {
  const ImageOperation& op = OperationOf(in, w);
  return TexelPerLane<true>(in, w, op, 2,
                            [&](const simt::ShaderImage& image, const simt::ShaderSampler& sampler, uint32_t l) {
                              const std::array<float, 2> lod = image.QueryLod(sampler, RequestOf(op, w, l));
                              simt::TexelWords t;
                              std::memcpy(&t.words[0], &lod[0], 4);
                              std::memcpy(&t.words[1], &lod[1], 4);
                              return t;
                            });
}

// The lane's integer texel coordinates and layer (OpImageFetch, Read, Write, TexelPointer).
void TexelOf(const ImageOperation& op, const Warp& w, uint32_t lane, std::array<int32_t, 3>& texel,
             int32_t& layer) {
  texel = {0, 0, 0};
  for (uint32_t d = 0; d < op.dims; ++d) texel[d] = IntAt(w, op.coord, d, lane);
  layer = op.arrayed ? IntAt(w, op.coord, op.dims, lane) : 0;
  if (op.offset != kNo) {
    for (uint32_t d = 0; d < op.dims; ++d) texel[d] += IntAt(w, op.offset, d, lane);
  }
}

// OpImageFetch (with its Lod) and OpImageRead (level 0).
bool LoadHandler(const Instr& in, Warp& w) {
  const ImageOperation& op = OperationOf(in, w);
  return TexelPerLane<false>(in, w, op, op.result_components, [&](const simt::ShaderImage& image, uint32_t l) {
    std::array<int32_t, 3> texel;
    int32_t layer;
    TexelOf(op, w, l, texel, layer);
    return image.Load(texel, layer, op.lod != kNo ? IntAt(w, op.lod, 0, l) : 0);
  });
}

// OpImageRead of an input attachment (subpassLoad, Dim SubpassData): the texel at the lane's
// own pixel, floor(FragCoord.xy), plus the coordinate operand (Vulkan spec, "Input
// Attachments"), layer 0. FragCoord comes from the program's own input slot
// (Program::subpass_frag_coord).
bool SubpassLoadHandler(const Instr& in, Warp& w) {
  const ImageOperation& op = OperationOf(in, w);
  const uint64_t frag_coord = ProgramOf(w).subpass_frag_coord;
  return TexelPerLane<false>(in, w, op, op.result_components, [&](const simt::ShaderImage& image, uint32_t l) {
    float xy[2] = {0.0f, 0.0f};
    if (const std::byte* at = LaneAddress(w, frag_coord, l, sizeof(xy), false)) std::memcpy(xy, at, sizeof(xy));
    const std::array<int32_t, 3> texel{static_cast<int32_t>(std::floor(xy[0])) + IntAt(w, op.coord, 0, l),
                                       static_cast<int32_t>(std::floor(xy[1])) + IntAt(w, op.coord, 1, l), 0};
    return image.Load(texel, 0, 0);
  });
}

// OpImageWrite: only lanes that may store (fragment helpers may not).
bool StoreHandler(const Instr& in, Warp& w) {
  const ImageOperation& op = OperationOf(in, w);
  simt::ForEachLane(w.active & w.may_store, [&](uint32_t l) {
    const simt::ShaderImage* image = ImageAt(w, op.image, l);
    if (image == nullptr) return;
    std::array<int32_t, 3> texel;
    int32_t layer;
    TexelOf(op, w, l, texel, layer);
    simt::TexelWords value;
    for (uint32_t c = 0; c < op.texel_components && c < 4; ++c) {
      std::memcpy(&value.words[c], w.regs + op.texel + (c * w.width + l) * 4, 4);
    }
    image->Store(texel, layer, value);
  });
  return true;
}

// OpImageTexelPointer: the texel's host address (null outside the image), which image atomics
// use (select_atomic.cpp). a: pointer to the image variable, r: the address.
bool TexelPointerHandler(const Instr& in, Warp& w) {
  const ImageOperation& op = OperationOf(in, w);
  const uint64_t* ptr = w.Reg<uint64_t>(in.a);
  uint64_t* r = w.Reg<uint64_t>(in.r);
  simt::ForEachLane(w.active, [&](uint32_t l) {
    uint64_t offset = 0;
    const RootView* view = LaneRoot(w, ptr[l], offset);
    const Descriptor* d = view != nullptr && view->base != nullptr && view->size >= sizeof(Descriptor)
                              ? reinterpret_cast<const Descriptor*>(view->base)
                              : nullptr;
    std::byte* address = nullptr;
    if (d != nullptr && d->image != nullptr) {
      std::array<int32_t, 3> texel;
      int32_t layer;
      TexelOf(op, w, l, texel, layer);
      address = d->image->AtomicTexel(texel, layer);
    }
    r[l] = reinterpret_cast<uint64_t>(address);
  });
  return true;
}

// OpImageQuerySize(Lod): width (height, depth) and the layer count for arrayed images.
bool QuerySizeHandler(const Instr& in, Warp& w) {
  const ImageOperation& op = OperationOf(in, w);
  return TexelPerLane<false>(in, w, op, op.result_components, [&](const simt::ShaderImage& image, uint32_t l) {
    const simt::ImageExtent e = image.Size(op.lod != kNo ? IntAt(w, op.lod, 0, l) : 0);
    const std::array<uint32_t, 3> size{e.width, e.height, e.depth};
    simt::TexelWords t;
    for (uint32_t d = 0; d < op.dims; ++d) t.words[d] = size[d];
    if (op.arrayed) t.words[op.dims] = op.cube ? e.layers / 6 : e.layers;
    return t;
  });
}

// OpImageQueryLevels (in.b == 0) and OpImageQuerySamples (in.b == 1).
bool QueryCountHandler(const Instr& in, Warp& w) {
  const ImageOperation& op = OperationOf(in, w);
  return TexelPerLane<false>(in, w, op, 1, [&](const simt::ShaderImage& image, uint32_t) {
    simt::TexelWords t;
    t.words[0] = in.b == 0 ? image.Levels() : image.Samples();
    return t;
  });
}

// --- Decoding ------------------------------------------------------------------------------

// The image type behind a value of image or sampled-image type `type` (0 if none).
uint32_t ImageTypeOf(const TypeTable& types, uint32_t type) {
  const Type& t = types.Get(type);
  if (t.opaque == OpaqueKind::kSampledImage) return t.element;
  return t.opaque == OpaqueKind::kImage ? type : 0;
}

// Checks what vksim cannot do with images of `image_type`, and sets dims/arrayed.
bool DescribeImage(ProgramBuilder& b, const Inst& inst, uint32_t image_type, ImageOperation& op) {
  if (image_type == 0) return b.Fail(inst, "the image operand is not an image");
  const ImageTypeInfo& info = b.types().Get(image_type).image;
  switch (static_cast<spv::Dim>(info.dim)) {
    case spv::Dim::Dim1D: op.dims = 1; break;
    case spv::Dim::Dim2D: op.dims = 2; break;
    case spv::Dim::Dim3D: op.dims = 3; break;
    case spv::Dim::Buffer: op.dims = 1; break;
    case spv::Dim::Cube:
      op.dims = 3;
      op.cube = true;
      break;
    case spv::Dim::SubpassData:
      if (info.multisampled) {
        return b.Unsupported(inst, "on multisampled input attachments (subpassInputMS: vksim's input attachments have one sample)");
      }
      op.dims = 2;
      op.subpass = true;
      break;
    default:
      return b.Unsupported(inst, "on images of dimension " + std::to_string(info.dim));
  }
  if (info.multisampled) return b.Unsupported(inst, "on multisampled images (vksim has none)");
  const Type& sampled = b.types().Get(info.sampled_type);
  if ((sampled.cls != TypeClass::kFloat && sampled.cls != TypeClass::kInt) || sampled.width != 32) {
    return b.Unsupported(inst, "on images of " + b.types().Describe(info.sampled_type) + " texels (only 32-bit)");
  }
  op.arrayed = info.arrayed;
  op.fragment = b.program().info.stage == ShaderStage::kFragment;
  return true;
}

// Texel access (read, write, texel pointer) of a cube image sees its faces as array layers of a 2-D image: (x, y, face) or (x, y, 6 * cube + face).
void FacesAsLayers(ImageOperation& op) {
  if (!op.cube) return;
  op.dims = 2;
  op.arrayed = true;
}

bool IsOpaqueKind(const TypeTable& types, uint32_t type, OpaqueKind kind) {
  return types.Get(type).cls == TypeClass::kOpaque && types.Get(type).opaque == kind;
}

// 32-bit scalar or vector operand check.
bool Is32BitValue(const ProgramBuilder& b, uint32_t id) {
  return b.types().Scalar(b.ValueType(id)).width == 32;
}

// Reads the optional Image Operands from word `first` on (SPIR-V 3.14): their ids follow the
// mask in bit order.
bool ReadImageOperands(ProgramBuilder& b, const Inst& inst, uint32_t first, ImageOperation& op) {
  if (first >= inst.in.count) return true;
  const uint32_t mask = inst.word(first);
  uint32_t next = first + 1;
  auto take = [&]() -> uint32_t { return next < inst.in.count ? inst.word(next++) : 0; };
  using Mask = spv::ImageOperandsMask;
  auto has = [&](Mask bit) { return (mask & static_cast<uint32_t>(bit)) != 0; };
  constexpr uint32_t kKnown = static_cast<uint32_t>(Mask::Bias) | static_cast<uint32_t>(Mask::Lod) |
                              static_cast<uint32_t>(Mask::Grad) | static_cast<uint32_t>(Mask::ConstOffset) |
                              static_cast<uint32_t>(Mask::Offset) | static_cast<uint32_t>(Mask::ConstOffsets) |
                              static_cast<uint32_t>(Mask::MinLod) | static_cast<uint32_t>(Mask::NonPrivateTexel) |
                              static_cast<uint32_t>(Mask::VolatileTexel) | static_cast<uint32_t>(Mask::SignExtend) |
                              static_cast<uint32_t>(Mask::ZeroExtend) | static_cast<uint32_t>(Mask::Nontemporal);
  if ((mask & ~kKnown) != 0) {
    return b.Unsupported(inst, "with image operands 0x" + [&] {
      char text[16];
      std::snprintf(text, sizeof(text), "%x", mask & ~kKnown);
      return std::string(text);
    }() + " (Sample, MakeTexelAvailable/Visible, Offsets)");
  }
  if (has(Mask::Bias)) op.bias = b.Reg(take());
  if (has(Mask::Lod)) op.lod = b.Reg(take());
  if (has(Mask::Grad)) {
    op.grad_x = b.Reg(take());
    op.grad_y = b.Reg(take());
  }
  if (has(Mask::ConstOffset)) op.offset = b.Reg(take());
  if (has(Mask::Offset)) op.offset = b.Reg(take());
  if (has(Mask::ConstOffsets)) {
    // A constant array of four 2-component int vectors: read from the constant image.
    const uint32_t id = take();
    const uint32_t reg = b.Reg(id);
    const std::vector<std::byte>& image = b.program().constant_image;
    for (uint32_t n = 0; n < 4; ++n) {
      for (uint32_t c = 0; c < 2; ++c) {
        // Leaf (n, c) of the array at reg + width * prefix, lane 0.
        const size_t at = reg + static_cast<size_t>(b.width()) * 4 * (n * 2 + c);
        if (at + 4 > image.size()) return b.Fail(inst, "ConstOffsets is not a constant");
        std::memcpy(&op.const_offsets[n][c], image.data() + at, 4);
      }
    }
    op.has_const_offsets = true;
  }
  if (has(Mask::MinLod)) op.min_lod = b.Reg(take());
  return true;
}

Instr& EmitOperation(ProgramBuilder& b, const Inst& inst, Handler handler, const ImageOperation& op) {
  b.program().image_ops.push_back(op);
  Instr& in = b.Emit(handler, inst);
  in.aux = static_cast<uint32_t>(b.program().image_ops.size() - 1);
  return in;
}

uint32_t ResultComponents(const ProgramBuilder& b, const Inst& inst) {
  return b.types().Components(inst.word(1));
}

bool SelectSample(ProgramBuilder& b, const Inst& inst, bool dref, bool proj, bool implicit) {
  ImageOperation op;
  if (!DescribeImage(b, inst, ImageTypeOf(b.types(), b.ValueType(inst.word(3))), op)) return false;
  if (!IsOpaqueKind(b.types(), b.ValueType(inst.word(3)), OpaqueKind::kSampledImage)) {
    return b.Fail(inst, "sampling needs a sampled image");
  }
  if (b.types().Scalar(inst.word(1)).width != 32) return b.Unsupported(inst, "with a result that is not 32-bit");
  op.image = b.Reg(inst.word(3));
  op.coord = b.Reg(inst.word(4));
  op.proj = proj;
  op.implicit_lod = implicit;
  op.result_components = ResultComponents(b, inst);
  uint32_t next = 5;
  if (dref) op.dref = b.Reg(inst.word(next++));
  if (!Is32BitValue(b, inst.word(4))) return b.Unsupported(inst, "with coordinates that are not 32-bit floats");
  if (!ReadImageOperands(b, inst, next, op)) return false;
  Instr& in = EmitOperation(b, inst, SampleHandler, op);
  in.r = b.Reg(inst.word(2));
  return true;
}

bool SelectGather(ProgramBuilder& b, const Inst& inst, bool dref) {
  ImageOperation op;
  if (!DescribeImage(b, inst, ImageTypeOf(b.types(), b.ValueType(inst.word(3))), op)) return false;
  if (op.dims != 2 && !op.cube) return b.Fail(inst, "gathers need a 2-D or cube image");
  op.image = b.Reg(inst.word(3));
  op.coord = b.Reg(inst.word(4));
  op.result_components = ResultComponents(b, inst);
  if (dref) {
    op.dref = b.Reg(inst.word(5));
  } else {
    op.component = b.Reg(inst.word(5));
  }
  if (!ReadImageOperands(b, inst, 6, op)) return false;
  Instr& in = EmitOperation(b, inst, GatherHandler, op);
  in.r = b.Reg(inst.word(2));
  return true;
}

// OpImageFetch, OpImageRead: integer coordinates.
bool SelectLoad(ProgramBuilder& b, const Inst& inst, bool fetch) {
  ImageOperation op;
  const uint32_t image_type = b.ValueType(inst.word(3));
  if (!IsOpaqueKind(b.types(), image_type, OpaqueKind::kImage)) return b.Fail(inst, "the image operand is not an image");
  if (!DescribeImage(b, inst, image_type, op)) return false;
  if (b.types().Scalar(inst.word(1)).width != 32) return b.Unsupported(inst, "with a result that is not 32-bit");
  if (!Is32BitValue(b, inst.word(4))) return b.Unsupported(inst, "with coordinates that are not 32-bit integers");
  if (fetch && op.cube) return b.Fail(inst, "OpImageFetch cannot read a cube image");
  FacesAsLayers(op);
  op.image = b.Reg(inst.word(3));
  op.coord = b.Reg(inst.word(4));
  op.result_components = ResultComponents(b, inst);
  if (!ReadImageOperands(b, inst, 5, op)) return false;
  if (!fetch) op.lod = kNo;  // OpImageRead reads level 0 of the (single-level) storage view
  if (op.bias != kNo || op.grad_x != kNo || op.min_lod != kNo) {
    return b.Fail(inst, "Bias, Grad and MinLod do not apply to fetches and reads");
  }
  if (op.subpass && (fetch || b.program().subpass_frag_coord == 0)) {
    return b.Fail(inst, "input attachments are read with OpImageRead in fragment shaders");
  }
  Instr& in = EmitOperation(b, inst, op.subpass ? SubpassLoadHandler : LoadHandler, op);
  in.r = b.Reg(inst.word(2));
  return true;
}

bool SelectWrite(ProgramBuilder& b, const Inst& inst) {
  ImageOperation op;
  const uint32_t image_type = b.ValueType(inst.word(1));
  if (!IsOpaqueKind(b.types(), image_type, OpaqueKind::kImage)) return b.Fail(inst, "the image operand is not an image");
  if (!DescribeImage(b, inst, image_type, op)) return false;
  if (!Is32BitValue(b, inst.word(2)) || !Is32BitValue(b, inst.word(3))) {
    return b.Unsupported(inst, "with coordinates or texels that are not 32-bit");
  }
  FacesAsLayers(op);
  op.image = b.Reg(inst.word(1));
  op.coord = b.Reg(inst.word(2));
  op.texel = b.Reg(inst.word(3));
  op.texel_components = b.types().Components(b.ValueType(inst.word(3)));
  if (!ReadImageOperands(b, inst, 4, op)) return false;
  op.lod = kNo;
  EmitOperation(b, inst, StoreHandler, op);
  return true;
}

bool SelectTexelPointer(ProgramBuilder& b, const Inst& inst) {
  const PointerInfo* image_pointer = b.Pointer(inst.word(3));
  if (image_pointer == nullptr) return b.Fail(inst, "the image operand is not a pointer to an image variable");
  ImageOperation op;
  if (!DescribeImage(b, inst, ImageTypeOf(b.types(), image_pointer->pointee), op)) return false;
  if (!Is32BitValue(b, inst.word(4))) return b.Unsupported(inst, "with coordinates that are not 32-bit integers");
  FacesAsLayers(op);
  op.coord = b.Reg(inst.word(4));
  Instr& in = EmitOperation(b, inst, TexelPointerHandler, op);
  in.r = b.Reg(inst.word(2));
  in.a = b.Reg(inst.word(3));
  // The result points at a host address: atomics on it take the image-texel path.
  PointerInfo info;
  info.pointee = b.types().Get(inst.word(1)).element;
  info.storage = static_cast<uint32_t>(spv::StorageClass::Image);
  info.space = simt::MemorySpace::kGlobal;
  b.SetPointer(inst.word(2), info);
  return true;
}

bool SelectQuery(ProgramBuilder& b, const Inst& inst, spv::Op op_code) {
  ImageOperation op;
  if (!DescribeImage(b, inst, ImageTypeOf(b.types(), b.ValueType(inst.word(3))), op)) return false;
  op.image = b.Reg(inst.word(3));
  op.result_components = ResultComponents(b, inst);
  if (b.types().Scalar(inst.word(1)).width != 32) return b.Unsupported(inst, "with a result that is not 32-bit");
  switch (op_code) {
    case spv::Op::OpImageQuerySizeLod:
      op.lod = b.Reg(inst.word(4));
      [[fallthrough]];
    case spv::Op::OpImageQuerySize: {
      if (op.cube) op.dims = 2;  // (w, h), and the number of cubes for cube arrays
      Instr& in = EmitOperation(b, inst, QuerySizeHandler, op);
      in.r = b.Reg(inst.word(2));
      return true;
    }
    case spv::Op::OpImageQueryLevels:
    case spv::Op::OpImageQuerySamples: {
      Instr& in = EmitOperation(b, inst, QueryCountHandler, op);
      in.r = b.Reg(inst.word(2));
      in.b = op_code == spv::Op::OpImageQuerySamples ? 1 : 0;
      return true;
    }
    default: {
      // OpImageQueryLod: coordinates as for an implicit-LOD sample.
      op.coord = b.Reg(inst.word(4));
      op.implicit_lod = true;
      Instr& in = EmitOperation(b, inst, QueryLodHandler, op);
      in.r = b.Reg(inst.word(2));
      return true;
    }
  }
}

}  // namespace

std::optional<DescriptorKind> ImageDescriptorKind(const TypeTable& types, uint32_t type) {
  const Type& t = types.Get(type);
  if (t.cls != TypeClass::kOpaque) return std::nullopt;
  switch (t.opaque) {
    case OpaqueKind::kSampler: return DescriptorKind::kSampler;
    case OpaqueKind::kSampledImage: return DescriptorKind::kCombinedImageSampler;
    case OpaqueKind::kImage: {
      if (t.image.dim == static_cast<uint32_t>(spv::Dim::SubpassData)) return DescriptorKind::kInputAttachment;
      const bool buffer = t.image.dim == static_cast<uint32_t>(spv::Dim::Buffer);
      if (t.image.sampled == 2) return buffer ? DescriptorKind::kStorageTexelBuffer : DescriptorKind::kStorageImage;
      return buffer ? DescriptorKind::kUniformTexelBuffer : DescriptorKind::kSampledImage;
    }
    case OpaqueKind::kOther: return std::nullopt;
  }
  return std::nullopt;
}

bool EmitImageLoad(ProgramBuilder& b, const Inst& inst) {
  const PointerInfo* p = b.Pointer(inst.word(3));
  const Type& t = b.types().Get(inst.word(1));
  if (p == nullptr || t.opaque == OpaqueKind::kOther ||
      p->storage != static_cast<uint32_t>(spv::StorageClass::UniformConstant)) {
    return b.Unsupported(inst, "of an opaque value that is not an image, sampler or sampled image descriptor");
  }
  Instr& in = b.Emit(LoadDescriptorHandler, inst);
  in.r = b.Reg(inst.word(2));
  in.a = b.Reg(inst.word(3));
  in.n = t.opaque == OpaqueKind::kSampledImage ? 2 : 1;
  in.b = t.opaque == OpaqueKind::kSampler ? 1 : 0;
  return true;
}

bool SelectImage(ProgramBuilder& b, const Inst& inst, bool& handled) {
  handled = true;
  const auto op = static_cast<spv::Op>(inst.opcode());
  switch (op) {
    case spv::Op::OpSampledImage: {
      Instr& in = b.Emit(SampledImageHandler, inst);
      in.r = b.Reg(inst.word(2));
      in.a = b.Reg(inst.word(3));
      in.b = b.Reg(inst.word(4));
      return true;
    }
    case spv::Op::OpImage: {
      Instr& in = b.Emit(ImageOfHandler, inst);
      in.r = b.Reg(inst.word(2));
      in.a = b.Reg(inst.word(3));
      return true;
    }
    case spv::Op::OpImageSampleImplicitLod: return SelectSample(b, inst, false, false, true);
    case spv::Op::OpImageSampleExplicitLod: return SelectSample(b, inst, false, false, false);
    case spv::Op::OpImageSampleDrefImplicitLod: return SelectSample(b, inst, true, false, true);
    case spv::Op::OpImageSampleDrefExplicitLod: return SelectSample(b, inst, true, false, false);
    case spv::Op::OpImageSampleProjImplicitLod: return SelectSample(b, inst, false, true, true);
    case spv::Op::OpImageSampleProjExplicitLod: return SelectSample(b, inst, false, true, false);
    case spv::Op::OpImageSampleProjDrefImplicitLod: return SelectSample(b, inst, true, true, true);
    case spv::Op::OpImageSampleProjDrefExplicitLod: return SelectSample(b, inst, true, true, false);
    case spv::Op::OpImageGather: return SelectGather(b, inst, false);
    case spv::Op::OpImageDrefGather: return SelectGather(b, inst, true);
    case spv::Op::OpImageFetch: return SelectLoad(b, inst, true);
    case spv::Op::OpImageRead: return SelectLoad(b, inst, false);
    case spv::Op::OpImageWrite: return SelectWrite(b, inst);
    case spv::Op::OpImageTexelPointer: return SelectTexelPointer(b, inst);
    case spv::Op::OpImageQuerySizeLod:
    case spv::Op::OpImageQuerySize:
    case spv::Op::OpImageQueryLevels:
    case spv::Op::OpImageQuerySamples:
    case spv::Op::OpImageQueryLod:
      return SelectQuery(b, inst, op);
    default:
      handled = false;
      return true;
  }
}

}  // namespace vksim::spirv_exec
