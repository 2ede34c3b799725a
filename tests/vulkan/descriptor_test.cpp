// Unit tests of descriptor bookkeeping: writes (with rollover into the next binding), copies,
// dynamic offsets resolved for a dispatch, update templates; and of the pipeline cache header.
#include <gtest/gtest.h>

#include <array>
#include <optional>
#include <cstring>

#include "vulkan/buffer.h"
#include "vulkan/buffer_view.h"
#include "vulkan/descriptor.h"
#include "vulkan/entry_points.h"
#include "vulkan/image.h"
#include "vulkan/sampler.h"
#include "vulkan/pipeline.h"
#include "vulkan/query.h"

namespace vksim::icd {
namespace {

std::shared_ptr<DescriptorSetLayoutInfo> Layout(
    std::initializer_list<std::tuple<uint32_t, VkDescriptorType, uint32_t>> bindings) {
  auto layout = std::make_shared<DescriptorSetLayoutInfo>();
  for (auto [binding, type, count] : bindings) {
    layout->bindings.push_back({binding, type, count, VK_SHADER_STAGE_COMPUTE_BIT, 0});
    layout->binding_slots = std::max(layout->binding_slots, binding + 1);
  }
  for (auto& b : layout->bindings) {
    if (IsDynamic(b.type)) {
      b.first_dynamic = layout->dynamic_count;
      layout->dynamic_count += b.count;
    }
  }
  return layout;
}

TEST(BufferView, WholeSizeRunsToTheEndAndRangesAreClamped) {
  std::array<std::byte, 100> bytes{};
  Buffer buffer(100, 0);
  EXPECT_EQ(buffer.View(0, VK_WHOLE_SIZE).data, nullptr);  // unbound
  buffer.Bind(bytes.data());
  EXPECT_EQ(buffer.View(10, VK_WHOLE_SIZE).data, bytes.data() + 10);
  EXPECT_EQ(buffer.View(10, VK_WHOLE_SIZE).size, 90u);
  EXPECT_EQ(buffer.View(90, 50).size, 10u);
  EXPECT_EQ(buffer.View(200, 4).size, 0u);
}

TEST(DescriptorStore, DynamicOffsetsMoveTheViewAndStayInsideTheBuffer) {
  auto layout = Layout({{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1},
                        {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC, 2}});
  std::array<std::byte, 256> bytes{};
  Buffer buffer(256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  buffer.Bind(bytes.data());
  VkDescriptorBufferInfo infos[3] = {{ToHandle(&buffer), 0, 16},
                                     {ToHandle(&buffer), 0, 64},
                                     {ToHandle(&buffer), 32, 64}};
  DescriptorStore store(layout);
  store.WriteDescriptors(0, 0, 3, [&](uint32_t i) { return infos[i]; });
  spirv_exec::DescriptorSetContents resolved;
  const uint32_t offsets[2] = {64, 208};
  store.Resolve(offsets, &resolved);
  EXPECT_EQ(resolved.bindings[0][0].buffer.data, bytes.data());  // not dynamic: unchanged
  EXPECT_EQ(resolved.bindings[1][0].buffer.data, bytes.data() + 64);
  EXPECT_EQ(resolved.bindings[1][0].buffer.size, 64u);
  // 32 + 208 = 240: only 16 bytes of the buffer remain, so the view shrinks to them.
  EXPECT_EQ(resolved.bindings[1][1].buffer.data, bytes.data() + 240);
  EXPECT_EQ(resolved.bindings[1][1].buffer.size, 16u);
  // The set itself is untouched.
  EXPECT_EQ(store.contents().bindings[1][0].buffer.data, bytes.data());
}

TEST(DescriptorUpdateTemplate, AppliesEntriesFromRawData) {
  auto layout = Layout({{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2}});
  std::array<std::byte, 64> bytes{};
  Buffer buffer(64, 0);
  buffer.Bind(bytes.data());
  struct {
    int padding;
    VkDescriptorBufferInfo infos[2];
  } data{0, {{ToHandle(&buffer), 0, 8}, {ToHandle(&buffer), 8, 8}}};
  DescriptorUpdateTemplate update({{0, 0, 2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                    offsetof(decltype(data), infos), sizeof(VkDescriptorBufferInfo)}});
  DescriptorStore store(layout);
  update.Apply(store, &data);
  EXPECT_EQ(store.contents().bindings[0][1].buffer.data, bytes.data() + 8);
  EXPECT_EQ(store.contents().bindings[0][1].buffer.size, 8u);
}

TEST(DescriptorStore, WriteRollsOverIntoTheNextBinding) {
  auto layout = Layout({{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2},
                        {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1}});
  DescriptorStore store(layout);
  Buffer buffer(256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  // Unbound buffer: views have no data but the kind and size bookkeeping still apply.
  VkDescriptorBufferInfo infos[3] = {{ToHandle(&buffer), 0, 16},
                                     {ToHandle(&buffer), 16, 32},
                                     {ToHandle(&buffer), 48, 64}};
  store.WriteDescriptors(0, 0, 3, [&](uint32_t i) { return infos[i]; });
  const auto& c = store.contents();
  ASSERT_EQ(c.bindings.size(), 2u);
  EXPECT_EQ(c.bindings[0][0].kind, spirv_exec::DescriptorKind::kStorageBuffer);
  EXPECT_EQ(c.bindings[0][1].kind, spirv_exec::DescriptorKind::kStorageBuffer);
  EXPECT_EQ(c.bindings[1][0].kind, spirv_exec::DescriptorKind::kStorageBuffer);
}

TEST(DescriptorStore, NullBufferIsANullDescriptor) {
  auto layout = Layout({{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1}});
  DescriptorStore store(layout);
  VkDescriptorBufferInfo info{VK_NULL_HANDLE, 0, VK_WHOLE_SIZE};
  store.WriteDescriptors(0, 0, 1, [&](uint32_t) { return info; });
  EXPECT_EQ(store.contents().bindings[0][0].kind, spirv_exec::DescriptorKind::kNone);
}

TEST(DescriptorStore, CopyCopiesDescriptors) {
  auto layout = Layout({{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1},
                        {3, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1}});
  DescriptorStore source(layout), target(layout);
  Buffer buffer(64, 0);
  VkDescriptorBufferInfo info{ToHandle(&buffer), 0, VK_WHOLE_SIZE};
  source.WriteDescriptors(3, 0, 1, [&](uint32_t) { return info; });
  target.CopyFrom(source, 3, 0, 3, 0, 1);
  EXPECT_EQ(target.contents().bindings[3][0].kind, spirv_exec::DescriptorKind::kUniformBuffer);
  EXPECT_EQ(target.contents().bindings[0][0].kind, spirv_exec::DescriptorKind::kNone);
}

// An image of 4x4 R8G8B8A8_UNORM texels bound to host bytes, with one view and one sampler.
struct ImageObjects {
  std::array<std::byte, 64> bytes{};
  std::optional<Image> image;
  std::optional<ImageView> view;
  std::optional<Sampler> sampler;
  ImageObjects() {
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = VK_FORMAT_R8G8B8A8_UNORM;
    info.extent = {4, 4, 1};
    info.mipLevels = info.arrayLayers = 1;
    info.usage = VK_IMAGE_USAGE_SAMPLED_BIT;
    image.emplace(info, *FormatOf(info.format));
    image->Bind(bytes.data());
    VkImageViewCreateInfo view_info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view_info.image = ToHandle(&*image);
    view_info.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view_info.format = info.format;
    view_info.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    view.emplace(view_info, *FormatOf(info.format));
    VkSamplerCreateInfo sampler_info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sampler_info.magFilter = VK_FILTER_LINEAR;
    sampler.emplace(sampler_info);
  }
};

TEST(DescriptorStore, ImageWritesPointAtTheViewsAndSamplersTextureUnitObjects) {
  auto layout = Layout({{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1},
                        {1, VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, 1},
                        {2, VK_DESCRIPTOR_TYPE_SAMPLER, 1},
                        {3, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1}});
  ImageObjects objects;
  const VkDescriptorImageInfo info{ToHandle(&*objects.sampler), ToHandle(&*objects.view),
                                   VK_IMAGE_LAYOUT_GENERAL};
  DescriptorStore store(layout);
  for (uint32_t binding = 0; binding < 4; ++binding) {
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstBinding = binding;
    write.descriptorCount = 1;
    write.descriptorType = layout->Find(binding)->type;
    write.pImageInfo = &info;
    ApplyWrite(store, write);
  }
  const auto& c = store.contents();
  EXPECT_EQ(c.bindings[0][0].kind, spirv_exec::DescriptorKind::kCombinedImageSampler);
  EXPECT_EQ(c.bindings[0][0].image, &objects.view->texture());
  EXPECT_EQ(c.bindings[0][0].sampler, &objects.sampler->texture());
  EXPECT_EQ(c.bindings[1][0].kind, spirv_exec::DescriptorKind::kSampledImage);
  EXPECT_EQ(c.bindings[1][0].image, &objects.view->texture());
  EXPECT_EQ(c.bindings[1][0].sampler, nullptr);  // a sampled image ignores the info's sampler
  EXPECT_EQ(c.bindings[2][0].kind, spirv_exec::DescriptorKind::kSampler);
  EXPECT_EQ(c.bindings[2][0].image, nullptr);    // a sampler ignores the info's view
  EXPECT_EQ(c.bindings[3][0].kind, spirv_exec::DescriptorKind::kStorageImage);
  // A null view (robustness2 nullDescriptor) leaves no image: the shader reads zeros.
  const VkDescriptorImageInfo null_view{VK_NULL_HANDLE, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL};
  store.WriteDescriptors(3, 0, 1, [&](uint32_t) { return null_view; });
  EXPECT_EQ(store.contents().bindings[3][0].image, nullptr);
}

TEST(DescriptorStore, ImmutableSamplersAreCopiedAndNotOverwritten) {
  ImageObjects objects;
  VkSamplerCreateInfo other_info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  other_info.mipLodBias = 2.0f;
  Sampler immutable(other_info);
  const VkSampler immutable_handle = ToHandle(&immutable);
  VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                       VK_SHADER_STAGE_COMPUTE_BIT, &immutable_handle};
  VkDescriptorSetLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  layout_info.bindingCount = 1;
  layout_info.pBindings = &binding;
  VkDescriptorSetLayout layout_handle;
  ASSERT_EQ(vkCreateDescriptorSetLayout(VK_NULL_HANDLE, &layout_info, nullptr, &layout_handle), VK_SUCCESS);
  const auto layout = FromHandle<DescriptorSetLayout>(layout_handle)->info();
  vkDestroyDescriptorSetLayout(VK_NULL_HANDLE, layout_handle, nullptr);
  DescriptorStore store(layout);
  const simt::ShaderSampler* copied = store.contents().bindings[0][0].sampler;
  ASSERT_NE(copied, nullptr);
  EXPECT_NE(copied, &immutable.texture());  // a copy: the VkSampler may go away
  EXPECT_EQ(static_cast<const graphics::TextureSampler*>(copied)->state().mip_lod_bias, 2.0);
  const VkDescriptorImageInfo info{ToHandle(&*objects.sampler), ToHandle(&*objects.view),
                                   VK_IMAGE_LAYOUT_GENERAL};
  store.WriteDescriptors(0, 0, 1, [&](uint32_t) { return info; });
  EXPECT_EQ(store.contents().bindings[0][0].sampler, copied);  // the write's sampler is ignored
  EXPECT_EQ(store.contents().bindings[0][0].image, &objects.view->texture());
}

TEST(DescriptorUpdateTemplate, WritesImagesAndTexelBuffersFromUnalignedData) {
  auto layout = Layout({{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1},
                        {1, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, 1}});
  ImageObjects objects;
  std::array<std::byte, 64> bytes{};
  Buffer buffer(64, VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT);
  buffer.Bind(bytes.data());
  VkBufferViewCreateInfo view_info{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
  view_info.buffer = ToHandle(&buffer);
  view_info.format = VK_FORMAT_R32_SFLOAT;
  view_info.offset = 16;
  view_info.range = VK_WHOLE_SIZE;
  ASSERT_EQ(BufferView::Validate(view_info), "");
  BufferView texel_buffer(view_info);
  EXPECT_EQ(texel_buffer.texture().Size(0).width, 12u);  // (64 - 16) / 4 texels
  std::array<std::byte, 1 + sizeof(VkDescriptorImageInfo) + sizeof(VkBufferView)> data{};
  const VkDescriptorImageInfo info{VK_NULL_HANDLE, ToHandle(&*objects.view), VK_IMAGE_LAYOUT_GENERAL};
  const VkBufferView texel_handle = ToHandle(&texel_buffer);
  std::memcpy(data.data() + 1, &info, sizeof(info));
  std::memcpy(data.data() + 1 + sizeof(info), &texel_handle, sizeof(texel_handle));
  DescriptorUpdateTemplate update({{0, 0, 1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, sizeof(info)},
                                   {1, 0, 1, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER,
                                    1 + sizeof(info), sizeof(VkBufferView)}});
  DescriptorStore store(layout);
  update.Apply(store, data.data());
  EXPECT_EQ(store.contents().bindings[0][0].image, &objects.view->texture());
  EXPECT_EQ(store.contents().bindings[1][0].kind, spirv_exec::DescriptorKind::kUniformTexelBuffer);
  EXPECT_EQ(store.contents().bindings[1][0].image, &texel_buffer.texture());
}

TEST(BufferView, RefusesViewsThatLeaveTheBufferOrMisalign) {
  std::array<std::byte, 64> bytes{};
  Buffer buffer(64, VK_BUFFER_USAGE_STORAGE_TEXEL_BUFFER_BIT);
  VkBufferViewCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
  info.buffer = ToHandle(&buffer);
  info.format = VK_FORMAT_R32_UINT;
  info.range = 64;
  EXPECT_NE(BufferView::Validate(info).find("buffer-00935"), std::string::npos);  // unbound
  buffer.Bind(bytes.data());
  EXPECT_EQ(BufferView::Validate(info), "");
  info.offset = 4;
  EXPECT_NE(BufferView::Validate(info).find("offset-02749"), std::string::npos);
  info.offset = 16;
  EXPECT_NE(BufferView::Validate(info).find("offset-00931"), std::string::npos);
  info.range = 6;
  EXPECT_NE(BufferView::Validate(info).find("range-00929"), std::string::npos);
  info.range = 16;
  info.format = VK_FORMAT_R8G8B8_UNORM;  // no storage texel buffer feature (no SPIR-V format)
  info.range = 15;
  EXPECT_NE(BufferView::Validate(info).find("buffer-00934"), std::string::npos);
}

TEST(DescriptorLayout, DynamicDescriptorsAreOrderedByBinding) {
  auto layout = Layout({{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC, 2},
                        {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1},
                        {2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1}});
  EXPECT_EQ(layout->dynamic_count, 3u);
  EXPECT_EQ(layout->Find(0)->first_dynamic, 0u);
  EXPECT_EQ(layout->Find(2)->first_dynamic, 2u);
  EXPECT_EQ(layout->Find(7), nullptr);
}

TEST(PipelineCache, RoundTripsThroughItsData) {
  VkPhysicalDeviceProperties props{};
  std::memset(props.pipelineCacheUUID, 7, VK_UUID_SIZE);
  PipelineCache cache(props, nullptr, 0);
  cache.Remember(42);
  cache.Remember(43);
  size_t size = 0;
  ASSERT_EQ(cache.GetData(&size, nullptr), VK_SUCCESS);
  EXPECT_EQ(size, 32u + 8u + 2 * 8u);
  std::vector<std::byte> data(size);
  ASSERT_EQ(cache.GetData(&size, data.data()), VK_SUCCESS);
  uint32_t header_size;
  std::memcpy(&header_size, data.data(), 4);
  EXPECT_EQ(header_size, 32u);
  PipelineCache restored(props, data.data(), data.size());
  EXPECT_EQ(restored.key_count(), 2u);
}

TEST(PipelineCache, ForeignDataIsIgnored) {
  VkPhysicalDeviceProperties props{};
  std::memset(props.pipelineCacheUUID, 7, VK_UUID_SIZE);
  PipelineCache cache(props, nullptr, 0);
  cache.Remember(1);
  size_t size = 0;
  cache.GetData(&size, nullptr);
  std::vector<std::byte> data(size);
  cache.GetData(&size, data.data());
  VkPhysicalDeviceProperties other = props;
  other.pipelineCacheUUID[0] = 8;
  EXPECT_EQ(PipelineCache(other, data.data(), data.size()).key_count(), 0u);
  data.resize(20);  // truncated
  EXPECT_EQ(PipelineCache(props, data.data(), data.size()).key_count(), 0u);
}

TEST(PipelineCache, ShortBufferGetsIncompleteButValidData) {
  VkPhysicalDeviceProperties props{};
  PipelineCache cache(props, nullptr, 0);
  cache.Remember(1);
  cache.Remember(2);
  std::vector<std::byte> data(32 + 8 + 8);
  size_t size = data.size();
  EXPECT_EQ(cache.GetData(&size, data.data()), VK_INCOMPLETE);
  EXPECT_EQ(PipelineCache(props, data.data(), size).key_count(), 1u);
}

TEST(QueryPool, ResultLayoutWithAvailability) {
  QueryPool pool(VK_QUERY_TYPE_PIPELINE_STATISTICS, 2,
                 VK_QUERY_PIPELINE_STATISTIC_VERTEX_SHADER_INVOCATIONS_BIT |
                     VK_QUERY_PIPELINE_STATISTIC_COMPUTE_SHADER_INVOCATIONS_BIT);
  EXPECT_EQ(pool.values_per_query(), 2u);
  EXPECT_EQ(pool.statistics(), VkQueryPipelineStatisticFlags{VK_QUERY_PIPELINE_STATISTIC_VERTEX_SHADER_INVOCATIONS_BIT | VK_QUERY_PIPELINE_STATISTIC_COMPUTE_SHADER_INVOCATIONS_BIT});
  uint64_t values[2] = {0, 640};
  pool.Write(1, values);
  uint64_t out[3] = {9, 9, 9};
  EXPECT_FALSE(pool.WriteResult(0, VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WITH_AVAILABILITY_BIT,
                                reinterpret_cast<std::byte*>(out)));
  EXPECT_EQ(out[0], 9u);  // unavailable, no PARTIAL: values untouched
  EXPECT_EQ(out[2], 0u);  // availability 0
  EXPECT_TRUE(pool.WriteResult(1, VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WITH_AVAILABILITY_BIT,
                               reinterpret_cast<std::byte*>(out)));
  EXPECT_EQ(out[1], 640u);
  EXPECT_EQ(out[2], 1u);
  uint32_t narrow[2] = {};
  pool.WriteResult(1, 0, reinterpret_cast<std::byte*>(narrow));
  EXPECT_EQ(narrow[1], 640u);
}

}  // namespace
}  // namespace vksim::icd
