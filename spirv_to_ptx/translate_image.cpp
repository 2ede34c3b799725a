// Images on the PTX path (issue 15): every image, sampler, combined image sampler, texel buffer
// and storage image descriptor the entry point uses is a `.param .u64` handle (a CUDA texture or
// surface object), and the image instructions become PTX's texture and surface instructions:
//   OpImageSample{Implicit,Explicit}Lod (+Dref, +Proj)  tex / tex.level / tex.grad  (.f32 coords)
//   OpImageFetch (images and texel buffers)            tex{.level}  with .s32 coordinates
//   OpImageGather / OpImageDrefGather                  tld4.{r,g,b,a}
//   OpImageRead / OpImageWrite (storage images)        suld.b / sust.b (.zero: robust access)
//   OpImageQuerySize{Lod}, QueryLevels, QuerySamples   txq{.level} / suq
// A sampled image made by OpSampledImage is two handles (image, sampler): tex's [a, b, c] form.
// Array layers are the first, unsigned, element of the coordinates (rounded to nearest even and
// saturated by cvt.rni.u32.f32 where the shader gives a float, as the SPIR-V path rounds them).
// Storage images: suld.b/sust.b move raw texels, so the image's declared format must be one whose
// texels are 32-bit channels (R32/Rg32/Rgba32 of f, i, ui) or Rgba8, converted in the kernel
// exactly as the texture unit converts UNORM8 - other formats, and Unknown, are refused by name;
// x becomes a byte offset. What PTX has no form of is refused by name: Bias and
// MinLod operands, OpImageQueryLod, image atomics (OpImageTexelPointer), sparse residency,
// multisampled images, ConstOffsets, arrays of image descriptors.
#include "spirv_to_ptx/translator.h"

namespace vksim::spirv_to_ptx {

namespace {

// How a storage image of a SPIR-V ImageFormat is read raw: channels of 32 bits and whether
// they are floats (for the missing-alpha default of 1.0).
struct RawFormat {
  uint32_t channels = 0;
  bool is_float = false;
  bool unorm8 = false;  // Rgba8: four 8-bit UNORM channels in one 32-bit word
};

RawFormat RawFormatOf(uint32_t format) {
  switch (static_cast<spv::ImageFormat>(format)) {
    case spv::ImageFormatRgba8: return {4, true, true};
    case spv::ImageFormatR32f: return {1, true};
    case spv::ImageFormatRg32f: return {2, true};
    case spv::ImageFormatRgba32f: return {4, true};
    case spv::ImageFormatR32i: case spv::ImageFormatR32ui: return {1, false};
    case spv::ImageFormatRg32i: case spv::ImageFormatRg32ui: return {2, false};
    case spv::ImageFormatRgba32i: case spv::ImageFormatRgba32ui: return {4, false};
    default: return {};
  }
}

// Coordinates that address a texel of `image`: sampling a cube takes a direction (3); a storage
// cube, a face as a layer after (x, y).
uint32_t CoordinateCount(const SpirvType& image, bool surface) {
  switch (static_cast<spv::Dim>(image.image.dim)) {
    case spv::Dim1D: case spv::DimBuffer: return 1;
    case spv::Dim3D: return 3;
    case spv::DimCube: return surface ? 2 : 3;
    default: return 2;
  }
}

// "{a, b, ...}", padded to `size` elements with the last one (PTX ignores the padding).
std::string Braced(std::vector<std::string> elements, size_t size = 0) {
  while (!elements.empty() && elements.size() < size) elements.push_back(elements.back());
  std::string text = "{";
  for (size_t i = 0; i < elements.size(); ++i) text += (i ? ", " : "") + elements[i];
  return text + "}";
}

}  // namespace

void Translator::DeclareImageResource(const ReflectedResource& reflected, const SpirvVariable& variable) {
  const uint32_t pointee = Type(variable.pointer_type).element;
  if (Type(pointee).kind == SpirvType::Kind::kArray || Type(pointee).kind == SpirvType::Kind::kRuntimeArray) {
    Refuse("arrays of image or sampler descriptors are not translated (" + module_.Name(variable.id) + ")");
  }
  KernelParameter parameter;
  using K = ReflectedResource::Kind;
  switch (reflected.kind) {
    case K::kSampledImage: parameter.kind = KernelParameter::Kind::kSampledImage; break;
    case K::kImage: parameter.kind = KernelParameter::Kind::kImage; break;
    case K::kSampler: parameter.kind = KernelParameter::Kind::kSampler; break;
    case K::kStorageImage: parameter.kind = KernelParameter::Kind::kStorageImage; break;
    case K::kBuffer: Refuse("a buffer declared as an image");
  }
  parameter.set = reflected.set;
  parameter.binding = reflected.binding;
  parameter.name = "set" + std::to_string(reflected.set) + "_binding" + std::to_string(reflected.binding);
  result_.parameters.push_back(parameter);
  parameter_text_.push_back(".param .u64 " + parameter.name + "  // " + module_.Name(variable.id));
  const std::string reg = NewReg(RegClass::kB64);
  Emit("ld.param.u64 " + reg + ", [" + parameter.name + "]");
  Value v;
  Pointer p;
  p.pointee = pointee;
  p.handle = reg;
  v.pointer = p;
  globals_[variable.id] = std::move(v);
}

// The image type behind an image or sampled-image value.
const SpirvType& Translator::ImageTypeOf(uint32_t value_id) const {
  const SpirvType* t = &Type(ResultType(value_id));
  if (t->opcode == spv::OpTypeSampledImage) t = &Type(t->element);
  if (t->opcode != spv::OpTypeImage) Refuse("an image instruction on a value that is not an image");
  return *t;
}

bool Translator::TranslateImage(const SpirvInstruction& inst) {
  switch (inst.opcode) {
    case spv::OpSampledImage: {
      Value v;
      v.scalars = {Get(inst.Operand(0)).scalars.at(0), Get(inst.Operand(1)).scalars.at(0)};
      Set(inst.result_id, std::move(v));
      return true;
    }
    case spv::OpImage: {
      Value v;
      v.scalars = {Get(inst.Operand(0)).scalars.at(0)};
      Set(inst.result_id, std::move(v));
      return true;
    }
    case spv::OpImageSampleImplicitLod: case spv::OpImageSampleExplicitLod:
    case spv::OpImageSampleDrefImplicitLod: case spv::OpImageSampleDrefExplicitLod:
    case spv::OpImageSampleProjImplicitLod: case spv::OpImageSampleProjExplicitLod:
    case spv::OpImageSampleProjDrefImplicitLod: case spv::OpImageSampleProjDrefExplicitLod:
    case spv::OpImageFetch: case spv::OpImageGather: case spv::OpImageDrefGather:
      TranslateTextureRead(inst);
      return true;
    case spv::OpImageRead: case spv::OpImageWrite:
      TranslateSurfaceAccess(inst);
      return true;
    case spv::OpImageQuerySize: case spv::OpImageQuerySizeLod: case spv::OpImageQueryLevels:
    case spv::OpImageQuerySamples:
      TranslateImageQuery(inst);
      return true;
    case spv::OpImageQueryLod:
      Refuse(inst, "OpImageQueryLod has no PTX instruction");
    case spv::OpImageTexelPointer:
      Refuse(inst, "image atomics (OpImageTexelPointer) are not translated");
    case spv::OpImageSparseSampleImplicitLod: case spv::OpImageSparseSampleExplicitLod:
    case spv::OpImageSparseFetch: case spv::OpImageSparseGather: case spv::OpImageSparseRead:
    case spv::OpImageSparseTexelsResident:
      Refuse(inst, "sparse residency is not translated");
    default:
      return false;
  }
}

std::string Translator::GeometryOf(const SpirvInstruction& inst, const SpirvType& image, bool surface) const {
  if (image.image.multisampled != 0) Refuse(inst, "multisampled images are not translated");
  const bool arrayed = image.image.arrayed != 0;
  switch (static_cast<spv::Dim>(image.image.dim)) {
    case spv::Dim1D: return arrayed ? ".a1d" : ".1d";
    case spv::Dim2D: return arrayed ? ".a2d" : ".2d";
    case spv::Dim3D: return ".3d";
    case spv::DimCube:
      // Storage cube images address a face as a layer (x, y, 6 * cube + face).
      if (surface) return ".a2d";
      return arrayed ? ".acube" : ".cube";
    case spv::DimBuffer: return ".1d";
    default: Refuse(inst, "images of dimension " + std::to_string(image.image.dim) + " are not translated");
  }
}

// The coordinate vector PTX wants for `geometry`: layer first for arrays (as .b32), then the
// coordinates, padded to 1, 2 or 4 elements.
std::string Translator::CoordinateVector(const std::string& geometry, const std::vector<std::string>& coords,
                                         uint32_t dims, bool has_layer, const std::string& layer) {
  std::vector<std::string> elements;
  if (has_layer) elements.push_back(layer);
  for (uint32_t d = 0; d < dims; ++d) elements.push_back(coords.at(d));
  return Braced(std::move(elements), geometry == ".1d" ? 1 : (geometry == ".2d" || geometry == ".a1d") ? 2 : 4);
}

void Translator::TranslateTextureRead(const SpirvInstruction& inst) {
  const spv::Op op = inst.opcode;
  const bool fetch = op == spv::OpImageFetch;
  const bool gather = op == spv::OpImageGather || op == spv::OpImageDrefGather;
  const bool dref = op == spv::OpImageSampleDrefImplicitLod || op == spv::OpImageSampleDrefExplicitLod ||
                    op == spv::OpImageSampleProjDrefImplicitLod || op == spv::OpImageSampleProjDrefExplicitLod ||
                    op == spv::OpImageDrefGather;
  const bool proj = op == spv::OpImageSampleProjImplicitLod || op == spv::OpImageSampleProjExplicitLod ||
                    op == spv::OpImageSampleProjDrefImplicitLod || op == spv::OpImageSampleProjDrefExplicitLod;
  const SpirvType& image = ImageTypeOf(inst.Operand(0));
  const std::vector<std::string>& handles = Get(inst.Operand(0)).scalars;
  const std::string geometry = GeometryOf(inst, image, false);
  const bool arrayed = image.image.arrayed != 0;
  const bool cube = image.image.dim == static_cast<uint32_t>(spv::DimCube);
  const uint32_t dims = CoordinateCount(image, false);
  const std::vector<std::string> coord = Get(inst.Operand(1)).scalars;
  size_t next = 2;
  std::string dref_reg, component;
  if (dref) dref_reg = Get(inst.Operand(next++)).scalars.at(0);
  if (op == spv::OpImageGather) {
    const std::optional<uint64_t> c = EvaluateConstantInteger(inst.Operand(next++));
    if (!c || *c > 3) Refuse(inst, "a gather component that is not a constant 0-3");
    component = std::string(".") + "rgba"[*c];
  } else if (op == spv::OpImageDrefGather) {
    component = ".r";
  }
  // Image operands.
  std::string lod, grad_x, grad_y, offset;
  bool has_lod = false, has_grad = false;
  if (next < inst.OperandCount()) {
    const uint32_t mask = inst.Operand(next++);
    auto take = [&]() { return inst.Operand(next++); };
    if (mask & spv::ImageOperandsBiasMask) Refuse(inst, "the Bias image operand has no PTX form");
    if (mask & spv::ImageOperandsLodMask) {
      has_lod = true;
      lod = Get(take()).scalars.at(0);
    }
    if (mask & spv::ImageOperandsGradMask) {
      has_grad = true;
      const size_t n = dims == 1 ? 1 : dims == 2 ? 2 : 4;
      grad_x = Braced(Get(take()).scalars, n);
      grad_y = Braced(Get(take()).scalars, n);
    }
    if (mask & (spv::ImageOperandsConstOffsetMask | spv::ImageOperandsOffsetMask)) {
      if (cube) Refuse(inst, "offsets on cube images");
      offset = Braced(Get(take()).scalars, dims == 1 ? 1 : dims == 2 ? 2 : 4);
    }
    if (mask & spv::ImageOperandsConstOffsetsMask) Refuse(inst, "ConstOffsets (a gather of four offsets) is not translated");
    if (mask & spv::ImageOperandsSampleMask) Refuse(inst, "multisampled images are not translated");
    if (mask & spv::ImageOperandsMinLodMask) Refuse(inst, "the MinLod image operand has no PTX form");
  }
  // The result: four words, of the sampled type's class.
  const SpirvType& sampled = Type(image.element);
  if (sampled.width != 32) Refuse(inst, "images of other than 32-bit texels");
  const bool is_float = sampled.kind == SpirvType::Kind::kFloat;
  const std::string dtype = is_float ? ".f32" : sampled.is_signed ? ".s32" : ".u32";
  const RegClass result_class = is_float ? RegClass::kF32 : RegClass::kB32;
  std::vector<std::string> words;
  for (int i = 0; i < 4; ++i) words.push_back(NewReg(result_class));
  const std::string destination = Braced(words);
  std::string handle = handles.at(0);
  if (handles.size() == 2) handle += ", " + handles[1];
  if (fetch) {
    // One texel, integer coordinates; the layer is the last coordinate.
    std::string layer = arrayed ? coord.at(dims) : "";
    const std::string c = CoordinateVector(geometry, coord, dims, arrayed, layer);
    std::string text = std::string(has_lod ? "tex.level" : "tex") + geometry + ".v4" + dtype + ".s32 " + destination +
                       ", [" + handle + ", " + c + "]";
    if (has_lod) text += ", " + lod;
    if (!offset.empty()) text += ", " + offset;
    Emit(text);
  } else {
    std::vector<std::string> c = coord;
    if (proj) {
      const std::string q = coord.at(dims + (arrayed ? 1 : 0));
      for (uint32_t d = 0; d < dims; ++d) c[d] = Op2(RegClass::kF32, "div.rn.f32", coord[d], q);
      if (dref) dref_reg = Op2(RegClass::kF32, "div.rn.f32", dref_reg, q);
    }
    std::string layer;
    if (arrayed) {
      layer = NewReg(RegClass::kB32);
      Emit("cvt.rni.u32.f32 " + layer + ", " + coord.at(dims));
    }
    const std::string vector = CoordinateVector(geometry, c, dims, arrayed, layer);
    std::string text;
    if (gather) {
      if (has_lod || has_grad) Refuse(inst, "a gather with a level of detail");
      text = "tld4" + component + geometry + ".v4" + dtype + ".f32 " + destination + ", [" + handle + ", " + vector + "]";
    } else if (has_lod) {
      text = "tex.level" + geometry + ".v4" + dtype + ".f32 " + destination + ", [" + handle + ", " + vector + "], " + lod;
    } else if (has_grad) {
      text = "tex.grad" + geometry + ".v4" + dtype + ".f32 " + destination + ", [" + handle + ", " + vector + "], " +
             grad_x + ", " + grad_y;
    } else {
      text = "tex" + geometry + ".v4" + dtype + ".f32 " + destination + ", [" + handle + ", " + vector + "]";
    }
    if (!offset.empty()) text += ", " + offset;
    if (dref) text += ", " + dref_reg;
    Emit(text);
  }
  Value v;
  const std::vector<uint32_t> result_scalars = ScalarTypes(inst.type_id);
  for (size_t i = 0; i < result_scalars.size(); ++i) v.scalars.push_back(words.at(i));
  Set(inst.result_id, std::move(v));
}

void Translator::TranslateSurfaceAccess(const SpirvInstruction& inst) {
  const bool write = inst.opcode == spv::OpImageWrite;
  const uint32_t image_id = inst.Operand(0);
  const SpirvType& image = ImageTypeOf(image_id);
  const std::string handle = Get(image_id).scalars.at(0);
  const RawFormat raw = RawFormatOf(image.image.format);
  if (raw.channels == 0) {
    Refuse(inst, "storage image format " + std::to_string(image.image.format) +
                     " (suld.b/sust.b move raw texels: only R32, Rg32, Rgba32 and Rgba8 formats are translated)");
  }
  const std::string geometry = GeometryOf(inst, image, true);
  const bool cube = image.image.dim == static_cast<uint32_t>(spv::DimCube);
  const bool arrayed = image.image.arrayed != 0 || cube;
  const uint32_t dims = CoordinateCount(image, true);
  const std::vector<std::string> coord = Get(inst.Operand(1)).scalars;
  const size_t operands = write ? 3 : 2;
  if (operands < inst.OperandCount()) {
    const uint32_t mask = inst.Operand(operands);
    const uint32_t allowed = spv::ImageOperandsNonPrivateTexelMask | spv::ImageOperandsVolatileTexelMask |
                             spv::ImageOperandsMakeTexelAvailableMask | spv::ImageOperandsMakeTexelVisibleMask |
                             spv::ImageOperandsSignExtendMask | spv::ImageOperandsZeroExtendMask;
    if ((mask & ~allowed) != 0) Refuse(inst, "image operands on a storage image access");
  }
  // x as a byte offset; coordinates past 2^26 - 1 (or negative) stay out of range after the scaling.
  const uint32_t texel_bytes = raw.unorm8 ? 4 : 4 * raw.channels;
  const std::string clamped = Op2(RegClass::kB32, "min.u32", coord.at(0), "67108863");
  std::vector<std::string> c = coord;
  c[0] = Op2(RegClass::kB32, "mul.lo.s32", clamped, std::to_string(texel_bytes));
  const std::string layer = arrayed ? coord.at(dims) : "";
  const std::string vector = CoordinateVector(geometry, c, dims, arrayed, layer);
  const std::string shape = raw.unorm8 || raw.channels == 1 ? "" : raw.channels == 2 ? ".v2" : ".v4";
  if (raw.unorm8) {
    // The conversions of graphics/texel_conversion.cpp, in double precision as it computes them:
    // c / 255 rounded to float on reads; floor(clamp(v, 0, 1) * 255 + 0.5) on writes (NaN: 0).
    if (write) {
      const std::vector<std::string>& texel = Get(inst.Operand(2)).scalars;
      std::string packed;
      for (uint32_t i = 0; i < 4; ++i) {
        const std::string wide = NewReg(RegClass::kF64);
        Emit("cvt.f64.f32 " + wide + ", " + texel.at(i));
        const std::string low = Op2(RegClass::kF64, "max.f64", wide, "0d0000000000000000");
        const std::string unit = Op2(RegClass::kF64, "min.f64", low, "0d3FF0000000000000");
        const std::string scaled = Op2(RegClass::kF64, "mul.rn.f64", unit, "0d406FE00000000000");
        const std::string half_up = Op2(RegClass::kF64, "add.rn.f64", scaled, "0d3FE0000000000000");
        const std::string channel = NewReg(RegClass::kB32);
        Emit("cvt.rmi.u32.f64 " + channel + ", " + half_up);
        const std::string shifted = i == 0 ? channel : Op2(RegClass::kB32, "shl.b32", channel, std::to_string(8 * i));
        packed = i == 0 ? shifted : Op2(RegClass::kB32, "or.b32", packed, shifted);
      }
      Emit("sust.b" + geometry + ".b32.zero [" + handle + ", " + vector + "], " + packed);
      return;
    }
    const std::string word = NewReg(RegClass::kB32);
    Emit("suld.b" + geometry + ".b32.zero " + word + ", [" + handle + ", " + vector + "]");
    Value v;
    for (uint32_t i = 0; i < 4; ++i) {
      const std::string channel = NewReg(RegClass::kB32);
      Emit("bfe.u32 " + channel + ", " + word + ", " + std::to_string(8 * i) + ", 8");
      const std::string wide = NewReg(RegClass::kF64);
      Emit("cvt.rn.f64.u32 " + wide + ", " + channel);
      const std::string quotient = Op2(RegClass::kF64, "div.rn.f64", wide, "0d406FE00000000000");
      const std::string value = NewReg(RegClass::kF32);
      Emit("cvt.rn.f32.f64 " + value + ", " + quotient);
      v.scalars.push_back(value);
    }
    v.scalars.resize(ScalarTypes(inst.type_id).size());
    Set(inst.result_id, std::move(v));
    return;
  }
  if (write) {
    const std::vector<std::string>& texel = Get(inst.Operand(2)).scalars;
    const std::string values =
        raw.channels == 1 ? texel.at(0) : Braced({texel.begin(), texel.begin() + raw.channels});
    Emit("sust.b" + geometry + shape + ".b32.zero [" + handle + ", " + vector + "], " + values);
    return;
  }
  const RegClass result_class = raw.is_float ? RegClass::kF32 : RegClass::kB32;
  std::vector<std::string> words;
  for (uint32_t i = 0; i < raw.channels; ++i) words.push_back(NewReg(result_class));
  const std::string destination = raw.channels == 1 ? words[0] : Braced(words);
  Emit("suld.b" + geometry + shape + ".b32.zero " + destination + ", [" + handle + ", " + vector + "]");
  // Missing channels read as 0, and alpha as 1 (Vulkan, "Texel Input Operations").
  const std::string zero = raw.is_float ? "0f00000000" : "0";
  const std::string one = raw.is_float ? "0f3F800000" : "1";
  while (words.size() < 4) words.push_back(Mov(result_class, words.size() == 3 ? one : zero));
  Value v;
  const std::vector<uint32_t> result_scalars = ScalarTypes(inst.type_id);
  for (size_t i = 0; i < result_scalars.size(); ++i) v.scalars.push_back(words.at(i));
  Set(inst.result_id, std::move(v));
}

void Translator::TranslateImageQuery(const SpirvInstruction& inst) {
  const SpirvType& image = ImageTypeOf(inst.Operand(0));
  const std::string handle = Get(inst.Operand(0)).scalars.at(0);
  if (image.image.multisampled != 0) Refuse(inst, "multisampled images are not translated");
  const bool storage = image.image.sampled == 2;
  const std::string q = storage ? "suq" : "txq";
  Value v;
  auto query = [&](const std::string& attribute, const std::string& lod) {
    const std::string reg = NewReg(RegClass::kB32);
    if (!lod.empty()) {
      Emit("txq.level" + attribute + ".b32 " + reg + ", [" + handle + "], " + lod);
    } else {
      Emit(q + attribute + ".b32 " + reg + ", [" + handle + "]");
    }
    return reg;
  };
  switch (inst.opcode) {
    case spv::OpImageQuerySize:
    case spv::OpImageQuerySizeLod: {
      const std::string lod = inst.opcode == spv::OpImageQuerySizeLod ? Get(inst.Operand(1)).scalars.at(0) : "";
      if (!lod.empty() && storage) Refuse(inst, "a level of a storage image");
      const spv::Dim dim = static_cast<spv::Dim>(image.image.dim);
      const uint32_t dims = dim == spv::Dim1D || dim == spv::DimBuffer ? 1 : dim == spv::Dim3D ? 3 : 2;
      const char* kAttributes[] = {".width", ".height", ".depth"};
      for (uint32_t d = 0; d < dims; ++d) v.scalars.push_back(query(kAttributes[d], lod));
      if (image.image.arrayed != 0) {
        // The layer count does not depend on the level (txq.level has no .array_size form).
        std::string layers = query(".array_size", "");
        if (dim == spv::DimCube) layers = Op2(RegClass::kB32, "div.u32", layers, "6");  // cubes, not faces
        v.scalars.push_back(layers);
      }
      break;
    }
    case spv::OpImageQueryLevels:
      v.scalars.push_back(query(".num_mipmap_levels", ""));
      break;
    case spv::OpImageQuerySamples:
      v.scalars.push_back(query(".num_samples", ""));
      break;
    default:
      Refuse(inst, "an image query");
  }
  if (v.scalars.size() != ScalarTypes(inst.type_id).size()) Refuse(inst, "the query's result type");
  Set(inst.result_id, std::move(v));
}

}  // namespace vksim::spirv_to_ptx
