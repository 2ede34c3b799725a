// Cube and cube-array images through the loader (shaders/image_cube.comp): a 12-layer, 4-level
// CUBE_COMPATIBLE RGBA8 image is viewed as one cube and as an array of two, and each sample is
// checked against a CPU reference written here from the spec alone: the "Cube Map Face
// Selection" table, texel-space footprints of nearest and linear filtering, mip selection, and
// "Cube Map Edge Handling" found by geometry (a texel outside its face is the texel of another
// face whose centre lies nearest on the cube; a corner is the average of the three texels that
// meet there). LOD from gradients uses finite differences of the face coordinates.
//
// Tolerances: vksim filters in double, so results match the reference to float rounding
// (2e-6). Another driver checked with VKSIM_TEST_DRIVER filters with fewer bits (lavapipe: 8-bit
// weights), so 4/255 there; corners and cube LODs from gradients that change |ma|, which the
// spec lets implementations approximate, are compared on vksim only.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include "compute_fixture.h"

namespace vksim::test {
namespace {

constexpr uint32_t kSize = 8, kLevels = 4, kLayers = 12;

uint8_t CubeByte(uint32_t layer, uint32_t level, uint32_t i, uint32_t j, uint32_t c) {
  return static_cast<uint8_t>(((((layer * 7 + level) * 16 + j) * 16 + i) * 4 + c) * 97 % 251);
}

using Vec3 = std::array<double, 3>;
using Vec4 = std::array<double, 4>;

struct FaceCoord {
  uint32_t face;
  double s, t;
};

// Spec, "Cube Map Face Selection": the major axis picks the face; sc, tc and ma by its table.
FaceCoord SpecFace(const Vec3& r) {
  const double ax = std::fabs(r[0]), ay = std::fabs(r[1]), az = std::fabs(r[2]);
  uint32_t face;
  double sc, tc, ma;
  if (ax >= ay && ax >= az) {
    face = r[0] >= 0 ? 0 : 1;
    sc = r[0] >= 0 ? -r[2] : r[2];
    tc = -r[1];
    ma = r[0];
  } else if (ay >= az) {
    face = r[1] >= 0 ? 2 : 3;
    sc = r[0];
    tc = r[1] >= 0 ? r[2] : -r[2];
    ma = r[1];
  } else {
    face = r[2] >= 0 ? 4 : 5;
    sc = r[2] >= 0 ? r[0] : -r[0];
    tc = -r[1];
    ma = r[2];
  }
  return {face, 0.5 * sc / std::fabs(ma) + 0.5, 0.5 * tc / std::fabs(ma) + 0.5};
}

// The point of face `face`'s plane (|ma| = 1) at (sc, tc): the table read backwards.
Vec3 OnFacePlane(uint32_t face, double sc, double tc) {
  switch (face) {
    case 0: return {1, -tc, -sc};
    case 1: return {-1, -tc, sc};
    case 2: return {sc, 1, tc};
    case 3: return {sc, -1, -tc};
    case 4: return {sc, -tc, 1};
    default: return {-sc, -tc, -1};
  }
}

Vec3 TexelCentre(uint32_t face, int64_t i, int64_t j, uint32_t size) {
  return OnFacePlane(face, 2 * (i + 0.5) / size - 1, 2 * (j + 0.5) / size - 1);
}

struct Texel {
  uint32_t face;
  int64_t i, j;
};

// The texel of another face whose centre is nearest to the centre of (face, i, j), which lies
// one texel past an edge of its face.
Texel NearestOnOtherFace(uint32_t face, int64_t i, int64_t j, uint32_t size) {
  const Vec3 p = TexelCentre(face, i, j, size);
  Texel best{face, 0, 0};
  double best_distance = 1e9;
  for (uint32_t f = 0; f < 6; ++f) {
    if (f == face) continue;
    for (int64_t jj = 0; jj < size; ++jj) {
      for (int64_t ii = 0; ii < size; ++ii) {
        const Vec3 q = TexelCentre(f, ii, jj, size);
        const double d = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
        if (d < best_distance) {
          best_distance = d;
          best = {f, ii, jj};
        }
      }
    }
  }
  return best;
}

Vec4 Stored(uint32_t layer, uint32_t level, int64_t i, int64_t j) {
  Vec4 v;
  for (uint32_t c = 0; c < 4; ++c) {
    v[c] = CubeByte(layer, level, static_cast<uint32_t>(i), static_cast<uint32_t>(j), c) / 255.0;
  }
  return v;
}

// Texel (i, j) of `face` of cube `cube` at `level`, with cube map edge handling.
Vec4 CubeTexel(uint32_t cube, uint32_t face, uint32_t level, int64_t i, int64_t j, bool* corner) {
  const uint32_t size = kSize >> level;
  const auto inside = [&](int64_t x) { return x >= 0 && x < size; };
  if (inside(i) && inside(j)) return Stored(cube * 6 + face, level, i, j);
  if (inside(i) != inside(j)) {
    const Texel t = NearestOnOtherFace(face, i, j, size);
    return Stored(cube * 6 + t.face, level, t.i, t.j);
  }
  *corner = true;
  const int64_t ci = std::clamp<int64_t>(i, 0, size - 1), cj = std::clamp<int64_t>(j, 0, size - 1);
  const Texel a = NearestOnOtherFace(face, i, cj, size), b = NearestOnOtherFace(face, ci, j, size);
  const Vec4 x = Stored(cube * 6 + face, level, ci, cj), y = Stored(cube * 6 + a.face, level, a.i, a.j),
             z = Stored(cube * 6 + b.face, level, b.i, b.j);
  return {(x[0] + y[0] + z[0]) / 3, (x[1] + y[1] + z[1]) / 3, (x[2] + y[2] + z[2]) / 3, (x[3] + y[3] + z[3]) / 3};
}

Vec4 Mix(const Vec4& a, const Vec4& b, double w) {
  return {a[0] + (b[0] - a[0]) * w, a[1] + (b[1] - a[1]) * w, a[2] + (b[2] - a[2]) * w, a[3] + (b[3] - a[3]) * w};
}

struct Reference {
  Vec4 value{};
  bool corner = false;     // a corner texel took part
  bool ambiguous = false;  // a coordinate lies too near a decision boundary to compare
};

bool NearInteger(double x) { return std::fabs(x - std::round(x)) < 1e-3; }

Vec4 SampleLevel(uint32_t cube, const Vec3& r, uint32_t level, bool linear, Reference& ref) {
  const FaceCoord fc = SpecFace(r);
  const uint32_t size = kSize >> level;
  const double u = fc.s * size, v = fc.t * size;
  if (!linear) {
    if (NearInteger(u) || NearInteger(v)) ref.ambiguous = true;
    const auto clamp = [&](double x) { return std::clamp<int64_t>(static_cast<int64_t>(std::floor(x)), 0, size - 1); };
    return Stored(cube * 6 + fc.face, level, clamp(u), clamp(v));
  }
  const double a = u - 0.5, b = v - 0.5;
  const int64_t i0 = static_cast<int64_t>(std::floor(a)), j0 = static_cast<int64_t>(std::floor(b));
  const double wa = a - std::floor(a), wb = b - std::floor(b);
  auto at = [&](int64_t i, int64_t j) { return CubeTexel(cube, fc.face, level, i, j, &ref.corner); };
  return Mix(Mix(at(i0, j0), at(i0 + 1, j0), wa), Mix(at(i0, j0 + 1), at(i0 + 1, j0 + 1), wa), wb);
}

Reference Sample(uint32_t cube, const Vec3& r, double lod, bool linear) {
  Reference ref;
  const std::array<double, 3> m{std::fabs(r[0]), std::fabs(r[1]), std::fabs(r[2])};
  std::array<double, 3> sorted = m;
  std::sort(sorted.begin(), sorted.end());
  if (sorted[2] - sorted[1] < 1e-3) ref.ambiguous = true;  // two faces nearly tie
  const double q = kLevels - 1;
  const double d = std::clamp(lod, 0.0, q);
  if (!linear) {
    if (NearInteger(d + 0.5)) ref.ambiguous = true;
    const auto level = static_cast<uint32_t>(std::clamp(std::ceil(d + 0.5) - 1, 0.0, q));
    ref.value = SampleLevel(cube, r, level, false, ref);
    return ref;
  }
  const auto lo = static_cast<uint32_t>(std::floor(d));
  const uint32_t hi = std::min<uint32_t>(lo + 1, kLevels - 1);
  const Vec4 a = SampleLevel(cube, r, lo, true, ref);
  ref.value = d == lo ? a : Mix(a, SampleLevel(cube, r, hi, true, ref), d - lo);
  return ref;
}

// log2 of the scale factor, from the face coordinates' finite differences along the gradients.
double GradientLod(const Vec3& r, const Vec3& dx, const Vec3& dy) {
  const double h = 1e-5;
  const uint32_t face = SpecFace(r).face;
  auto face_st = [&](const Vec3& p) {
    // Coordinates on the face r selects, even where p would select another.
    const FaceCoord fc = SpecFace(p);
    EXPECT_EQ(fc.face, face);
    return std::array<double, 2>{fc.s, fc.t};
  };
  auto rho = [&](const Vec3& g) {
    const auto plus = face_st({r[0] + h * g[0], r[1] + h * g[1], r[2] + h * g[2]});
    const auto minus = face_st({r[0] - h * g[0], r[1] - h * g[1], r[2] - h * g[2]});
    return std::hypot((plus[0] - minus[0]) / (2 * h) * kSize, (plus[1] - minus[1]) / (2 * h) * kSize);
  };
  return std::log2(std::max(rho(dx), rho(dy)));
}

bool OnVksim() {
  const char* other = std::getenv("VKSIM_TEST_DRIVER");
  return other == nullptr || *other == '\0';
}

class ImageCubeTest : public Compute {
 protected:
  void RequestFeatures(VkPhysicalDeviceFeatures& features, VkPhysicalDeviceVulkan12Features&) override {
    features.imageCubeArray = VK_TRUE;
  }
  void TearDown() override {
    for (VkImageView v : views_) vkDestroyImageView(device_, v, nullptr);
    for (VkSampler s : samplers_) vkDestroySampler(device_, s, nullptr);
    if (image_ != VK_NULL_HANDLE) vkDestroyImage(device_, image_, nullptr);
    if (memory_ != VK_NULL_HANDLE) vkFreeMemory(device_, memory_, nullptr);
    if (pool_for_images_ != VK_NULL_HANDLE) vkDestroyDescriptorPool(device_, pool_for_images_, nullptr);
    Compute::TearDown();
  }

  VkImageView MakeView(VkImageViewType type, uint32_t layers) {
    VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    info.image = image_;
    info.viewType = type;
    info.format = VK_FORMAT_R8G8B8A8_UNORM;
    info.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, kLevels, 0, layers};
    VkImageView view = VK_NULL_HANDLE;
    EXPECT_EQ(vkCreateImageView(device_, &info, nullptr, &view), VK_SUCCESS);
    views_.push_back(view);
    return view;
  }

  VkSampler MakeSampler(VkFilter filter, VkSamplerMipmapMode mipmap) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = info.minFilter = filter;
    info.mipmapMode = mipmap;
    // Cube sampling ignores the address modes; REPEAT would be wrong if it did not.
    info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    info.maxLod = VK_LOD_CLAMP_NONE;
    VkSampler sampler = VK_NULL_HANDLE;
    EXPECT_EQ(vkCreateSampler(device_, &info, nullptr, &sampler), VK_SUCCESS);
    samplers_.push_back(sampler);
    return sampler;
  }

  VkImage image_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  std::vector<VkImageView> views_;
  std::vector<VkSampler> samplers_;
  VkDescriptorPool pool_for_images_ = VK_NULL_HANDLE;
};

struct Results {
  std::array<float, 4> nearest[64], linear[64], layered[64], gathered[4], graded[4], misc[4];
};

TEST_F(ImageCubeTest, CubeSamplingMatchesTheSpecReference) {
  const std::vector<VkDescriptorType> types{
      VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
      VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
      VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,         VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
  const Pipeline pipeline = MakePipeline("image_cube.comp.spv", types);

  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.flags = VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT;
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = VK_FORMAT_R8G8B8A8_UNORM;
  info.extent = {kSize, kSize, 1};
  info.mipLevels = kLevels;
  info.arrayLayers = kLayers;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  ASSERT_EQ(vkCreateImage(device_, &info, nullptr, &image_), VK_SUCCESS);
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(device_, image_, &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = MemoryType(0);
  ASSERT_EQ(vkAllocateMemory(device_, &alloc, nullptr, &memory_), VK_SUCCESS);
  ASSERT_EQ(vkBindImageMemory(device_, image_, memory_, 0), VK_SUCCESS);
  const VkImageView cube = MakeView(VK_IMAGE_VIEW_TYPE_CUBE, 6);
  const VkImageView cube_array = MakeView(VK_IMAGE_VIEW_TYPE_CUBE_ARRAY, kLayers);
  const VkSampler nearest = MakeSampler(VK_FILTER_NEAREST, VK_SAMPLER_MIPMAP_MODE_NEAREST);
  const VkSampler linear = MakeSampler(VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_LINEAR);

  // Staging: level l of every layer at level_offset[l], layer-major.
  const Buffer staging = MakeBuffer(kLayers * kSize * kSize * 4 * 2);
  std::array<VkDeviceSize, kLevels> level_offset{};
  {
    auto* bytes = static_cast<uint8_t*>(staging.mapped);
    VkDeviceSize at = 0;
    for (uint32_t l = 0; l < kLevels; ++l) {
      level_offset[l] = at;
      const uint32_t n = kSize >> l;
      for (uint32_t a = 0; a < kLayers; ++a) {
        for (uint32_t j = 0; j < n; ++j) {
          for (uint32_t i = 0; i < n; ++i) {
            for (uint32_t c = 0; c < 4; ++c) bytes[at++] = CubeByte(a, l, i, j, c);
          }
        }
      }
    }
  }

  // Directions and LODs: edges, corners, every face, every level, trilinear, clamps; then random.
  const Buffer samples = MakeBuffer(sizeof(float) * 4 * 72);
  auto* at = static_cast<std::array<float, 4>*>(samples.mapped);
  const std::vector<std::array<float, 4>> picked{
      {1, 0.13f, -0.95f, 0},   {1, 0.1f, 0.2f, 0},       {-1, -0.3f, 0.05f, 0},  {1, 0.97f, -0.96f, 0},
      {0.2f, 1, -0.4f, 0},     {0.3f, -1, 0.6f, 0},      {-1, -0.3f, 0.05f, 0},  {-0.1f, 0.45f, 1, 0},
      {0.6f, -0.2f, -1, 0},    {1, -0.96f, 0.2f, 0},     {-1, -0.98f, -0.97f, 0}, {0.3f, 1, 0.92f, 1},
      {1, 0.6f, 0.5f, 2},      {0.2f, -0.7f, 1, 3},      {0.5f, 1, -0.3f, 0.5f}, {1, -0.5f, 0.9f, 1.7f},
      {-0.4f, 0.2f, -1, 2.5f}, {1, 0.2f, 0.3f, 5},       {0.3f, 0.2f, -1, -1},   {0.9f, 0.93f, 1, 1.2f}};
  std::mt19937 random(12);
  std::uniform_real_distribution<float> component(-1, 1), random_lod(-0.5f, 3.5f);
  for (uint32_t k = 0; k < 64; ++k) {
    at[k] = k < picked.size() ? picked[k] : std::array<float, 4>{component(random), component(random), component(random), random_lod(random)};
  }
  // Gradient samples: (direction, dPdy scale), dPdx.
  const std::array<std::array<float, 4>, 8> grads{{{1, 0.2f, -0.3f, 0.5f}, {0, 0, 0.6f, 0},
                                                   {0.3f, -1, 0.5f, 0.3f}, {0.9f, 0.4f, 0, 0},
                                                   {-0.5f, 0.4f, 1, 0.8f}, {0.1f, 0.1f, 0.5f, 0},
                                                   {-1, 0.5f, 0.5f, 0.2f}, {0.05f, 1.2f, -0.3f, 0}}};
  for (uint32_t k = 0; k < 8; ++k) at[64 + k] = grads[k];

  const Buffer results = MakeBuffer(sizeof(Results));
  std::memset(results.mapped, 0xff, results.size);

  const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 3},
                                        {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1},
                                        {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2}};
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.maxSets = 1;
  pool_info.poolSizeCount = 3;
  pool_info.pPoolSizes = sizes;
  ASSERT_EQ(vkCreateDescriptorPool(device_, &pool_info, nullptr, &pool_for_images_), VK_SUCCESS);
  VkDescriptorSetAllocateInfo set_alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  set_alloc.descriptorPool = pool_for_images_;
  set_alloc.descriptorSetCount = 1;
  set_alloc.pSetLayouts = &pipeline.set_layout;
  VkDescriptorSet set;
  ASSERT_EQ(vkAllocateDescriptorSets(device_, &set_alloc, &set), VK_SUCCESS);
  const VkDescriptorImageInfo image_infos[] = {{nearest, cube, VK_IMAGE_LAYOUT_GENERAL},
                                               {linear, cube, VK_IMAGE_LAYOUT_GENERAL},
                                               {linear, cube_array, VK_IMAGE_LAYOUT_GENERAL},
                                               {VK_NULL_HANDLE, cube, VK_IMAGE_LAYOUT_GENERAL}};
  const VkDescriptorBufferInfo buffer_infos[] = {{samples.buffer, 0, VK_WHOLE_SIZE},
                                                 {results.buffer, 0, VK_WHOLE_SIZE}};
  std::vector<VkWriteDescriptorSet> writes(6, {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET});
  for (uint32_t b = 0; b < 6; ++b) {
    writes[b].dstSet = set;
    writes[b].dstBinding = b;
    writes[b].descriptorCount = 1;
    writes[b].descriptorType = types[b];
    if (b < 4) writes[b].pImageInfo = &image_infos[b];
    else writes[b].pBufferInfo = &buffer_infos[b - 4];
  }
  vkUpdateDescriptorSets(device_, 6, writes.data(), 0, nullptr);

  VkCommandBuffer cb = BeginCommands();
  VkImageMemoryBarrier barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  barrier.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  barrier.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  barrier.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image_;
  barrier.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, kLevels, 0, kLayers};
  vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0,
                       nullptr, 1, &barrier);
  for (uint32_t l = 0; l < kLevels; ++l) {
    VkBufferImageCopy region{};
    region.bufferOffset = level_offset[l];
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l, 0, kLayers};
    region.imageExtent = {kSize >> l, kSize >> l, 1};
    vkCmdCopyBufferToImage(cb, staging.buffer, image_, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  }
  barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
  barrier.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  barrier.newLayout = VK_IMAGE_LAYOUT_GENERAL;
  vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0, nullptr, 0,
                       nullptr, 1, &barrier);
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.pipeline);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout, 0, 1, &set, 0, nullptr);
  vkCmdDispatch(cb, 1, 1, 1);
  VkMemoryBarrier to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  to_host.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
  to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &to_host, 0,
                       nullptr, 0, nullptr);
  ASSERT_EQ(vkEndCommandBuffer(cb), VK_SUCCESS);
  SubmitAndWait(cb);

  const auto& out = *static_cast<const Results*>(results.mapped);
  const bool vksim = OnVksim();
  const double tolerance = vksim ? 2e-6 : 4.0 / 255;
  auto expect = [&](const std::array<float, 4>& got, const Reference& ref, const char* what, uint32_t k) {
    if (ref.ambiguous || (ref.corner && !vksim)) return 0;
    for (uint32_t c = 0; c < 4; ++c) {
      EXPECT_NEAR(got[c], ref.value[c], tolerance)
          << what << "[" << k << "] component " << c << " direction (" << at[k][0] << ", " << at[k][1] << ", "
          << at[k][2] << ") lod " << at[k][3];
    }
    return 1;
  };
  uint32_t compared = 0, corners = 0;
  for (uint32_t k = 0; k < 64; ++k) {
    const Vec3 r{at[k][0], at[k][1], at[k][2]};
    compared += expect(out.nearest[k], Sample(0, r, at[k][3], false), "nearest", k);
    const Reference lin = Sample(0, r, at[k][3], true);
    corners += lin.corner ? 1 : 0;
    compared += expect(out.linear[k], lin, "linear", k);
    compared += expect(out.layered[k], Sample(k % 2, r, at[k][3], true), "layered", k);
  }
  EXPECT_GE(compared, vksim ? 170u : 120u);  // the picked samples at least, most random ones
  EXPECT_GE(corners, 6u);                     // corners were reached, at several levels

  // Gathers at level 0: component k of the footprint (i0, j1), (i1, j1), (i1, j0), (i0, j0).
  for (uint32_t k = 0; k < 4; ++k) {
    const Vec3 r{at[k * 3][0], at[k * 3][1], at[k * 3][2]};
    const FaceCoord fc = SpecFace(r);
    const int64_t i0 = static_cast<int64_t>(std::floor(fc.s * kSize - 0.5));
    const int64_t j0 = static_cast<int64_t>(std::floor(fc.t * kSize - 0.5));
    bool corner = false;
    const std::array<Vec4, 4> footprint{CubeTexel(0, fc.face, 0, i0, j0 + 1, &corner),
                                        CubeTexel(0, fc.face, 0, i0 + 1, j0 + 1, &corner),
                                        CubeTexel(0, fc.face, 0, i0 + 1, j0, &corner),
                                        CubeTexel(0, fc.face, 0, i0, j0, &corner)};
    if (corner && !vksim) continue;
    for (uint32_t n = 0; n < 4; ++n) {
      EXPECT_NEAR(out.gathered[k][n], footprint[n][k], vksim ? 2e-6 : 1e-6) << "gather " << k << " texel " << n;
    }
  }
  // Gradients: the LOD from the face coordinates' derivatives, then trilinear.
  for (uint32_t k = 0; k < 4; ++k) {
    const Vec3 r{grads[2 * k][0], grads[2 * k][1], grads[2 * k][2]};
    const Vec3 dx{grads[2 * k + 1][0], grads[2 * k + 1][1], grads[2 * k + 1][2]};
    const double scale = grads[2 * k][3];
    const double lod = GradientLod(r, dx, {dx[0] * scale, dx[1] * scale, dx[2] * scale});
    EXPECT_GT(lod, 0.2) << k;  // between levels, so the LOD matters
    // The spec lets implementations approximate the scale factor; lavapipe leaves out the
    // change of the major axis, so another driver is held to the reference only where the
    // gradient runs along the face (|ma| constant).
    const double major = std::fabs(r[0]) >= std::fabs(r[1]) && std::fabs(r[0]) >= std::fabs(r[2]) ? dx[0]
                         : std::fabs(r[1]) >= std::fabs(r[2])                                      ? dx[1]
                                                                                                   : dx[2];
    if (!vksim && major != 0) continue;
    const Reference ref = Sample(0, r, lod, true);
    for (uint32_t c = 0; c < 4; ++c) {
      EXPECT_NEAR(out.graded[k][c], ref.value[c], vksim ? 1e-5 : 6.0 / 255) << "gradient sample " << k << " lod " << lod;
    }
  }
  EXPECT_EQ(out.misc[0], (std::array<float, 4>{8, 8, 2, 2}));
  EXPECT_EQ(out.misc[1], (std::array<float, 4>{4, 4, 2, 4}));
  for (uint32_t c = 0; c < 4; ++c) EXPECT_NEAR(out.misc[2][c], CubeByte(3, 0, 5, 2, c) / 255.0, 1e-6) << c;
  EXPECT_EQ(out.misc[3][0], 8.0f);
  EXPECT_EQ(out.misc[3][1], 8.0f);
}

}  // namespace
}  // namespace vksim::test
