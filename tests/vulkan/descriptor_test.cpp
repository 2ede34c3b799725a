// Unit tests of descriptor bookkeeping: writes (with rollover into the next binding), copies,
// dynamic offsets resolved for a dispatch, update templates; and of the pipeline cache header.
#include <gtest/gtest.h>

#include <array>
#include <cstring>

#include "vulkan/buffer.h"
#include "vulkan/descriptor.h"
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
  store.WriteBuffers(0, 0, 3, [&](uint32_t i) { return infos[i]; });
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
  store.WriteBuffers(0, 0, 3, [&](uint32_t i) { return infos[i]; });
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
  store.WriteBuffers(0, 0, 1, [&](uint32_t) { return info; });
  EXPECT_EQ(store.contents().bindings[0][0].kind, spirv_exec::DescriptorKind::kNone);
}

TEST(DescriptorStore, CopyCopiesDescriptors) {
  auto layout = Layout({{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1},
                        {3, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1}});
  DescriptorStore source(layout), target(layout);
  Buffer buffer(64, 0);
  VkDescriptorBufferInfo info{ToHandle(&buffer), 0, VK_WHOLE_SIZE};
  source.WriteBuffers(3, 0, 1, [&](uint32_t) { return info; });
  target.CopyFrom(source, 3, 0, 3, 0, 1);
  EXPECT_EQ(target.contents().bindings[3][0].kind, spirv_exec::DescriptorKind::kUniformBuffer);
  EXPECT_EQ(target.contents().bindings[0][0].kind, spirv_exec::DescriptorKind::kNone);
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
  EXPECT_EQ(pool.compute_invocations_index(), 1);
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
