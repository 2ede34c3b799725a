// Load (issue 7, item 9): several host threads at once through the loader. Three threads each
// own a queue and submit one command buffer of many tiny dispatches over and over (4.5 million
// dispatches in all, ~20 s); a fourth creates and destroys thousands of pipelines through a
// pipeline cache meanwhile. The results must be exact, resident memory flat between the end of
// the first round and the end (sampled from /proc/self/statm), and, in the ASan build,
// LeakSanitizer finds nothing at exit. VKSIM_SOAK_SCALE (default 1) scales the work.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <thread>

#include "robustness_fixture.h"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;  // their allocators keep freed memory in quarantine
#else
constexpr bool kSanitized = false;
#endif

namespace vksim::test {
namespace {

double Scale() {
  const char* text = std::getenv("VKSIM_SOAK_SCALE");
  const double scale = text != nullptr ? std::atof(text) : 1.0;
  return scale > 0 ? scale : 1.0;
}

int64_t ResidentBytes() {
  std::ifstream statm("/proc/self/statm");
  int64_t pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * sysconf(_SC_PAGESIZE);
}

class Soak : public RobustnessTest {};

TEST_F(Soak, ThreadsPipelinesSubmissionsAndMillionsOfDispatches) {
  const double scale = Scale();
  const uint32_t kDispatchesPerBuffer = 500;
  const uint32_t kSubmissions = std::max(2u, static_cast<uint32_t>(3000 * scale));
  const uint32_t kPipelines = std::max(10u, static_cast<uint32_t>(2000 * scale));
  constexpr uint32_t kSlots = 16;  // each dispatch adds its pipeline's constant to one slot

  const std::vector<uint32_t> words = Shader("add_constant.comp.spv");
  struct Lane {
    VkQueue queue;
    uint32_t family;
    VkCommandPool pool = VK_NULL_HANDLE;
    Buffer buffer;
    ComputePipeline pipeline;
    VkDescriptorSet set = VK_NULL_HANDLE;
    VkCommandBuffer cb = VK_NULL_HANDLE;
    uint32_t constant;
  };
  std::vector<Lane> lanes(3);
  vkGetDeviceQueue(device_, 0, 0, &lanes[0].queue);
  vkGetDeviceQueue(device_, 0, 1, &lanes[1].queue);
  vkGetDeviceQueue(device_, 1, 0, &lanes[2].queue);
  for (uint32_t i = 0; i < lanes.size(); ++i) {
    Lane& lane = lanes[i];
    lane.family = i < 2 ? 0 : 1;
    lane.constant = i + 1;
    VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool_info.queueFamilyIndex = lane.family;
    ASSERT_EQ(vkCreateCommandPool(device_, &pool_info, nullptr, &lane.pool), VK_SUCCESS);
    lane.buffer = MakeBuffer(kSlots * 4 * sizeof(uint32_t));
    std::memset(lane.buffer.mapped, 0, lane.buffer.size);
    lane.pipeline = MakePipeline(words, 1, 4, &lane.constant);
    pipelines_.push_back(lane.pipeline);
    lane.set = MakeSet(lane.pipeline, {{lane.buffer.buffer, 0, VK_WHOLE_SIZE}});
    lane.cb = BeginCommands(VK_COMMAND_BUFFER_LEVEL_PRIMARY, lane.pool);
    vkCmdBindPipeline(lane.cb, VK_PIPELINE_BIND_POINT_COMPUTE, lane.pipeline.pipeline);
    vkCmdBindDescriptorSets(lane.cb, VK_PIPELINE_BIND_POINT_COMPUTE, lane.pipeline.layout, 0, 1,
                            &lane.set, 0, nullptr);
    for (uint32_t d = 0; d < kDispatchesPerBuffer; ++d) {
      const uint32_t slot = d % kSlots;
      vkCmdPushConstants(lane.cb, lane.pipeline.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, 4, &slot);
      vkCmdDispatch(lane.cb, 1, 1, 1);
    }
    ASSERT_EQ(vkEndCommandBuffer(lane.cb), VK_SUCCESS);
  }

  std::atomic<int64_t> resident_after_first_round{0};
  std::atomic<uint32_t> first_rounds_done{0};
  std::atomic<bool> failed{false};
  const auto start = std::chrono::steady_clock::now();
  auto submitter = [&](Lane& lane) {
    VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence;
    if (vkCreateFence(device_, &fence_info, nullptr, &fence) != VK_SUCCESS) return failed.store(true);
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &lane.cb;
    for (uint32_t s = 0; s < kSubmissions && !failed; ++s) {
      if (vkQueueSubmit(lane.queue, 1, &submit, fence) != VK_SUCCESS ||
          vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX) != VK_SUCCESS ||
          vkResetFences(device_, 1, &fence) != VK_SUCCESS) {
        failed = true;
      }
      if (s == 0 && ++first_rounds_done == lanes.size()) resident_after_first_round = ResidentBytes();
    }
    vkDestroyFence(device_, fence, nullptr);
  };
  auto pipeline_churn = [&] {
    VkPipelineCacheCreateInfo cache_info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
    VkPipelineCache cache;
    if (vkCreatePipelineCache(device_, &cache_info, nullptr, &cache) != VK_SUCCESS) return failed.store(true);
    for (uint32_t i = 0; i < kPipelines && !failed; ++i) {
      const uint32_t constant = 1000 + i % 64;  // repeats, so the cache sees known keys too
      ComputePipeline p = MakePipeline(words, 1, 4, &constant, cache);
      if (p.pipeline == VK_NULL_HANDLE) failed = true;
      DestroyPipeline(p);
    }
    size_t size = 0;
    vkGetPipelineCacheData(device_, cache, &size, nullptr);
    std::vector<uint8_t> data(size);
    vkGetPipelineCacheData(device_, cache, &size, data.data());
    vkDestroyPipelineCache(device_, cache, nullptr);
  };
  std::vector<std::thread> threads;
  for (Lane& lane : lanes) threads.emplace_back(submitter, std::ref(lane));
  threads.emplace_back(pipeline_churn);
  for (std::thread& t : threads) t.join();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const int64_t resident_end = ResidentBytes();
  ASSERT_FALSE(failed) << "a submission, wait or pipeline creation failed";

  const uint64_t dispatches = uint64_t{lanes.size()} * kSubmissions * kDispatchesPerBuffer;
  std::printf("soak: %llu dispatches, %u submissions per queue, %u pipelines in %.1f s; "
              "resident %.1f MiB after the first round, %.1f MiB at the end\n",
              static_cast<unsigned long long>(dispatches), kSubmissions, kPipelines, seconds,
              resident_after_first_round / 1048576.0, resident_end / 1048576.0);
  for (const Lane& lane : lanes) {
    const uint32_t per_slot = kSubmissions * (kDispatchesPerBuffer / kSlots) * lane.constant;
    for (uint32_t slot = 0; slot < kSlots; ++slot) {
      const uint32_t extra = slot < kDispatchesPerBuffer % kSlots ? kSubmissions * lane.constant : 0;
      for (uint32_t k = 0; k < 4; ++k) {
        ASSERT_EQ(lane.buffer.As<uint32_t>()[slot * 4 + k], per_slot + extra) << "slot " << slot;
      }
    }
  }
  // Flat memory: growth after the first round (warm caches, arenas) stays small.
  if (!kSanitized) {
    EXPECT_LT(resident_end - resident_after_first_round, int64_t{48} << 20)
        << "resident memory grew by " << (resident_end - resident_after_first_round) / 1048576.0 << " MiB";
  }
  for (Lane& lane : lanes) vkDestroyCommandPool(device_, lane.pool, nullptr);
}

}  // namespace
}  // namespace vksim::test
