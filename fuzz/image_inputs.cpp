// RunImageInput (fuzz_inputs.h): bytes become two images and a buffer of the ICD's own classes
// (vulkan/image.h, vulkan/buffer.h), each in memory with guard bytes on both sides, then a
// sequence of operations on them with fields taken straight from the input, so offsets, extents,
// layers, levels and texel coordinates reach their full ranges (negative, huge, overflowing):
//   copies buffer <-> image, image -> image, blits, color clears: checked by the same functions
//     recording uses (vulkan/transfer_commands.h, ResolveRange); a refused region must name the
//     rule it breaks ("VUID-..."), an accepted one is executed;
//   views (vulkan/image.h's checks) and, through their texture-unit images, loads, stores,
//     atomics' texel addresses, samples, gathers, LOD and size queries with random coordinates
//     and random sampler states; texel-buffer views over the buffer likewise.
// Afterwards every guard byte must be intact: no operation may touch memory outside its resources
// (an atomic's texel address must lie inside its image). A broken rule traps.
#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fuzz/fuzz_inputs.h"
#include "graphics/texture_unit.h"
#include "vulkan/buffer.h"
#include "vulkan/commands.h"
#include "vulkan/format_map.h"
#include "vulkan/format_properties.h"
#include "vulkan/image.h"
#include "vulkan/transfer_commands.h"

namespace vksim::fuzz {
namespace {

// The input, read front to back; past its end every read gives zero.
class Reader {
 public:
  Reader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  bool done() const { return at_ >= size_; }
  template <typename T>
  T Take() {
    std::array<uint8_t, sizeof(T)> bytes{};
    for (size_t i = 0; i < sizeof(T) && at_ < size_; ++i) bytes[i] = data_[at_++];
    T value;
    std::memcpy(&value, bytes.data(), sizeof(T));
    return value;
  }
  uint32_t Below(uint32_t n) { return Take<uint8_t>() % n; }
  // Mostly small values (the interesting edges), sometimes anything at all.
  int32_t Coordinate() {
    const uint8_t kind = Take<uint8_t>();
    if (kind < 216) return static_cast<int32_t>(kind % 24) - 4;
    return Take<int32_t>();
  }
  uint32_t Count() {
    const uint8_t kind = Take<uint8_t>();
    if (kind < 216) return kind % 6;
    return Take<uint32_t>();
  }
  float Float() {
    const uint8_t kind = Take<uint8_t>();
    if (kind < 160) return static_cast<float>(static_cast<int8_t>(Take<uint8_t>())) / 32.0f;
    return std::bit_cast<float>(Take<uint32_t>());  // NaN, infinities, huge, denormal
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t at_ = 0;
};

constexpr std::array<VkFormat, 18> kFormats{
    VK_FORMAT_R8_UNORM,           VK_FORMAT_R8G8B8A8_UNORM,      VK_FORMAT_R8G8B8A8_SRGB,
    VK_FORMAT_R16G16_SFLOAT,      VK_FORMAT_R32_UINT,            VK_FORMAT_R32_SINT,
    VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_B10G11R11_UFLOAT_PACK32, VK_FORMAT_E5B9G9R9_UFLOAT_PACK32,
    VK_FORMAT_R64_UINT,           VK_FORMAT_D16_UNORM,           VK_FORMAT_D32_SFLOAT,
    VK_FORMAT_D24_UNORM_S8_UINT,  VK_FORMAT_S8_UINT,             VK_FORMAT_ASTC_4x4_UNORM_BLOCK,
    VK_FORMAT_ASTC_8x6_SRGB_BLOCK, VK_FORMAT_BC1_RGBA_UNORM_BLOCK, VK_FORMAT_BC5_SNORM_BLOCK};

constexpr size_t kGuard = 64;
constexpr std::byte kGuardByte{0x5a};
constexpr VkDeviceSize kMaxBytes = 1 << 20;

// Memory with guard bytes before and after `size` usable bytes.
struct Guarded {
  std::vector<std::byte> bytes;
  explicit Guarded(size_t size) : bytes(size + 2 * kGuard, kGuardByte) {
    std::fill(bytes.begin() + kGuard, bytes.end() - kGuard, std::byte{0});
  }
  std::byte* data() { return bytes.data() + kGuard; }
  bool Contains(const std::byte* p) const { return p >= bytes.data() + kGuard && p < bytes.data() + bytes.size() - kGuard; }
  bool Intact() const {
    for (size_t i = 0; i < kGuard; ++i) {
      if (bytes[i] != kGuardByte || bytes[bytes.size() - 1 - i] != kGuardByte) return false;
    }
    return true;
  }
};

struct TestImage {
  std::unique_ptr<icd::Image> image;
  std::unique_ptr<Guarded> memory;
};

void Require(bool condition) {
  if (!condition) __builtin_trap();
}

// A refusal names the rule it applies.
void RequireRule(const std::string& why) { Require(why.find("VUID-") != std::string::npos); }

std::optional<TestImage> MakeImage(Reader& in) {
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.format = kFormats[in.Below(kFormats.size())];
  info.imageType = static_cast<VkImageType>(in.Below(3));
  info.extent = {1 + in.Below(17), 1 + in.Below(17), 1 + in.Below(5)};
  if (info.imageType != VK_IMAGE_TYPE_3D) info.extent.depth = 1;
  if (info.imageType == VK_IMAGE_TYPE_1D) info.extent.height = 1;
  info.mipLevels = 1 + in.Below(6);
  info.arrayLayers = info.imageType == VK_IMAGE_TYPE_3D ? 1 : 1 + in.Below(13);
  if (in.Below(4) == 0 && info.imageType == VK_IMAGE_TYPE_2D) {
    info.flags = VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT;
    info.extent.height = info.extent.width;
  }
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = in.Below(2) == 0 ? VK_IMAGE_TILING_OPTIMAL : VK_IMAGE_TILING_LINEAR;
  info.usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
  if (const std::string why = icd::Image::Validate(info); !why.empty()) {
    RequireRule(why);
    return std::nullopt;
  }
  const graphics::FormatInfo* format = icd::FormatOf(info.format);
  VkImageFormatProperties limits{};
  if (format == nullptr || icd::ImageFormatLimits(info.format, info.imageType, info.tiling, info.usage,
                                                  info.flags, &limits) != VK_SUCCESS) {
    return std::nullopt;
  }
  TestImage t;
  t.image = std::make_unique<icd::Image>(info, *format);
  if (t.image->size() > kMaxBytes) return std::nullopt;
  t.memory = std::make_unique<Guarded>(static_cast<size_t>(t.image->size()));
  t.image->Bind(t.memory->data());
  return t;
}

VkImageSubresourceLayers Layers(Reader& in) {
  const uint32_t aspects[] = {VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_ASPECT_STENCIL_BIT,
                              VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT, 0};
  return {aspects[in.Below(5)], in.Count(), in.Count(), in.Count()};
}

VkOffset3D Offset(Reader& in) { return {in.Coordinate(), in.Coordinate(), in.Coordinate()}; }
VkExtent3D Extent(Reader& in) { return {in.Count(), in.Count(), in.Count()}; }

bool CopyBufferAndImage(Reader& in, const icd::Buffer& buffer, const icd::Image& image) {
  VkBufferImageCopy r{};
  const uint8_t kind = in.Take<uint8_t>();
  r.bufferOffset = kind < 200 ? in.Below(64) * 4 : in.Take<uint64_t>();
  r.bufferRowLength = in.Below(4) == 0 ? in.Take<uint32_t>() : in.Below(24);
  r.bufferImageHeight = in.Below(4) == 0 ? in.Take<uint32_t>() : in.Below(24);
  r.imageSubresource = Layers(in);
  r.imageOffset = Offset(in);
  r.imageExtent = Extent(in);
  const bool to_image = in.Below(2) == 0;
  if (const std::string why = icd::CheckBufferImageCopy(buffer, image, r); !why.empty()) {
    RequireRule(why);
    return false;
  }
  icd::ExecutionContext context{};
  icd::CopyBufferToImageCommand(&buffer, &image, {r}, to_image).Execute(context);
  return true;
}

bool CopyImages(Reader& in, const icd::Image& src, const icd::Image& dst) {
  VkImageCopy r{Layers(in), Offset(in), Layers(in), Offset(in), Extent(in)};
  if (const std::string why = icd::CheckImageCopy(src, dst, r); !why.empty()) {
    RequireRule(why);
    return false;
  }
  icd::ExecutionContext context{};
  icd::CopyImageCommand(&src, &dst, {r}).Execute(context);
  return true;
}

bool Blit(Reader& in, const icd::Image& src, const icd::Image& dst) {
  VkImageBlit r{Layers(in), {Offset(in), Offset(in)}, Layers(in), {Offset(in), Offset(in)}};
  const VkFilter filter = in.Below(2) == 0 ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
  if (const std::string why = icd::CheckBlit(src, dst, r, filter); !why.empty()) {
    RequireRule(why);
    return false;
  }
  icd::ExecutionContext context{};
  icd::BlitImageCommand(&src, &dst, {r}, filter == VK_FILTER_LINEAR ? graphics::BlitFilter::kLinear
                                                                    : graphics::BlitFilter::kNearest)
      .Execute(context);
  return true;
}

// vkCmdClearColorImage, or vkCmdClearDepthStencilImage on depth/stencil formats (compressed
// formats cannot be cleared: the ICD refuses them before looking at ranges).
bool Clear(Reader& in, const icd::Image& image) {
  const graphics::FormatInfo& format = image.format();
  if (format.compressed()) return false;
  const bool depth_stencil = format.has_depth() || format.has_stencil();
  const uint32_t aspects = depth_stencil ? graphics::kAspectDepth | graphics::kAspectStencil : graphics::kAspectColor;
  VkImageSubresourceRange range{in.Below(2) == 0 ? aspects & format.aspects : in.Below(8), in.Count(), in.Count(),
                                in.Count(), in.Count()};
  if (in.Below(4) == 0) range.levelCount = VK_REMAINING_MIP_LEVELS;
  if (in.Below(4) == 0) range.layerCount = VK_REMAINING_ARRAY_LAYERS;
  if (const std::string why = icd::ResolveRange(image, &range); !why.empty()) {
    RequireRule(why);
    return false;
  }
  graphics::Texel value;
  value.f = {in.Float(), in.Float(), in.Float(), in.Float()};
  value.i = {in.Take<uint32_t>(), in.Take<uint32_t>(), 0, 1};
  icd::ExecutionContext context{};
  if (depth_stencil && (value.f[0] < 0 || value.f[0] > 1)) return false;  // as vkCmdClearDepthStencilImage
  icd::ClearImageCommand(&image, value, aspects, {range}, "vkCmdClearImage").Execute(context);
  return true;
}

graphics::SamplerState RandomSampler(Reader& in) {
  graphics::SamplerState s;
  s.mag_filter = static_cast<graphics::Filter>(in.Below(2));
  s.min_filter = static_cast<graphics::Filter>(in.Below(2));
  s.mipmap_mode = static_cast<graphics::MipmapMode>(in.Below(2));
  for (auto& a : s.address) a = static_cast<graphics::AddressMode>(in.Below(5));
  s.mip_lod_bias = in.Float();
  s.min_lod = in.Float();
  s.max_lod = std::max<double>(s.min_lod, in.Float());
  s.compare_enable = in.Below(2) == 0;
  s.compare_op = static_cast<graphics::CompareOp>(in.Below(8));
  s.border = static_cast<graphics::BorderColor>(in.Below(3));
  s.unnormalized = in.Below(4) == 0;
  return s;
}

// Random requests against one texture-unit image whose texels live in `memory`; texel buffers
// (`sampled` false) are only fetched, read, written and queried, as SPIR-V allows.
void Access(Reader& in, const simt::ShaderImage& texture, const Guarded& memory, bool sampled) {
  const graphics::TextureSampler sampler(RandomSampler(in));
  const uint32_t count = 1 + in.Below(16);
  for (uint32_t n = 0; n < count; ++n) {
    const std::array<int32_t, 3> texel{in.Coordinate(), in.Coordinate(), in.Coordinate()};
    const int32_t layer = in.Coordinate(), level = in.Coordinate();
    switch (in.Below(sampled ? 7 : 4)) {
      case 0: texture.Load(texel, layer, level); break;
      case 1: texture.Store(texel, layer, {{in.Take<uint32_t>(), in.Take<uint32_t>(), in.Take<uint32_t>(), in.Take<uint32_t>()}}); break;
      case 2: {
        const std::byte* address = texture.AtomicTexel(texel, layer);
        Require(address == nullptr || (memory.Contains(address) && memory.Contains(address + 3)));
        break;
      }
      case 3: texture.Size(level); break;
      default: {
        simt::SampleRequest request;
        request.coord = {in.Float(), in.Float(), in.Float()};
        request.array_layer = in.Float();
        request.offset = {in.Coordinate(), in.Coordinate(), in.Coordinate()};
        request.lod_source = static_cast<simt::LodSource>(in.Below(3));
        request.lod = in.Float();
        request.bias = in.Float();
        request.min_lod = in.Float();
        request.ddx = {in.Float(), in.Float(), in.Float()};
        request.ddy = {in.Float(), in.Float(), in.Float()};
        request.has_dref = in.Below(2) == 0;
        request.dref = in.Float();
        const uint32_t which = in.Below(3);
        if (which == 0) texture.Sample(sampler, request);
        if (which == 1) texture.Gather(sampler, request, in.Below(4));
        if (which == 2) texture.QueryLod(sampler, request);
        break;
      }
    }
  }
}

bool ViewAndAccess(Reader& in, TestImage& image) {
  VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  info.image = icd::ToHandle(image.image.get());
  info.viewType = static_cast<VkImageViewType>(in.Below(7));
  info.format = icd::VkFormatOf(image.image->format().id);
  const VkComponentSwizzle swizzles[] = {VK_COMPONENT_SWIZZLE_IDENTITY, VK_COMPONENT_SWIZZLE_ZERO,
                                         VK_COMPONENT_SWIZZLE_ONE, VK_COMPONENT_SWIZZLE_B};
  info.components = {swizzles[in.Below(4)], swizzles[in.Below(4)], swizzles[in.Below(4)], swizzles[in.Below(4)]};
  const uint32_t aspects[] = {VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_ASPECT_STENCIL_BIT};
  info.subresourceRange = {aspects[in.Below(3)], in.Count(), in.Count(), in.Count(), in.Count()};
  if (in.Below(2) == 0) info.subresourceRange.levelCount = VK_REMAINING_MIP_LEVELS;
  if (in.Below(2) == 0) info.subresourceRange.layerCount = VK_REMAINING_ARRAY_LAYERS;
  if (const std::string why = icd::ImageView::Validate(info); !why.empty()) {
    RequireRule(why);
    return false;
  }
  const icd::ImageView view(info, *icd::FormatOf(info.format));
  Access(in, view.texture(), *image.memory, true);
  return true;
}

bool TexelBuffer(Reader& in, Guarded& memory, size_t size) {
  const graphics::FormatInfo& format = *icd::FormatOf(kFormats[in.Below(10)]);  // color formats
  const size_t offset = in.Below(64) * 4;
  if (offset > size) return false;
  const auto elements = static_cast<uint32_t>((size - offset) / format.texel_bytes);
  if (elements == 0) return false;  // vkCreateBufferView: a view holds at least one texel
  const graphics::TextureImage texels = graphics::TextureImage::TexelBuffer(format, memory.data() + offset, elements);
  Access(in, texels, memory, false);
  return true;
}

}  // namespace

size_t RunImageInput(const uint8_t* data, size_t size) {
  size_t executed = 0;
  Reader in(data, size);
  std::optional<TestImage> a = MakeImage(in);
  std::optional<TestImage> b = MakeImage(in);
  const size_t buffer_size = 4 + in.Below(255) * 16;
  Guarded buffer_memory(buffer_size);
  icd::Buffer buffer(buffer_size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  buffer.Bind(buffer_memory.data());
  for (uint32_t step = 0; step < 32 && !in.done(); ++step) {
    std::vector<TestImage*> images;
    for (std::optional<TestImage>* t : {&a, &b}) {
      if (t->has_value()) images.push_back(&**t);
    }
    TestImage* first = images.empty() ? nullptr : images[in.Below(static_cast<uint32_t>(images.size()))];
    TestImage* second = images.empty() ? nullptr : images[in.Below(static_cast<uint32_t>(images.size()))];
    const uint32_t op = in.Below(6);
    if (op == 5) {
      executed += TexelBuffer(in, buffer_memory, buffer_size) ? 1 : 0;
      continue;
    }
    if (first == nullptr) continue;
    bool ran = false;
    switch (op) {
      case 0: ran = CopyBufferAndImage(in, buffer, *first->image); break;
      case 1: ran = CopyImages(in, *first->image, *second->image); break;
      case 2: ran = Blit(in, *first->image, *second->image); break;
      case 3: ran = Clear(in, *first->image); break;
      default: ran = ViewAndAccess(in, *first); break;
    }
    executed += ran ? 1 : 0;
  }
  Require(buffer_memory.Intact());
  for (const std::optional<TestImage>* t : {&a, &b}) {
    if (t->has_value()) Require((*t)->memory->Intact());
  }
  return executed;
}

}  // namespace vksim::fuzz
