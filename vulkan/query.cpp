// Query pools (Vulkan spec, "Queries"): timestamps are steady_clock nanoseconds taken when the
// queue thread executes the command; pipeline statistics count compute shader invocations (the
// executor's DispatchStats); the graphics counters stay zero because no graphics work exists.
#include "vulkan/query.h"

#include <bit>
#include <chrono>
#include <cstring>
#include <string>

#include "vulkan/debug.h"
#include "vulkan/device.h"
#include "vulkan/entry_points.h"

namespace vksim::icd {

uint64_t TimestampNow() {
  return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::steady_clock::now().time_since_epoch())
                                   .count());
}

QueryPool::QueryPool(VkQueryType type, uint32_t count, VkQueryPipelineStatisticFlags statistics)
    : type_(type), count_(count) {
  if (type == VK_QUERY_TYPE_PIPELINE_STATISTICS) {
    values_per_query_ = static_cast<uint32_t>(std::popcount(statistics));
    statistics_ = statistics;  // values are stored in bit order
  } else {
    values_per_query_ = 1;
  }
  values_.assign(size_t{count} * values_per_query_, 0);
  available_.assign(count, false);
}

void QueryPool::Reset(uint32_t first, uint32_t count) {
  for (uint32_t q = first; q < first + count && q < count_; ++q) {
    available_[q] = false;
    std::fill_n(values_.begin() + ptrdiff_t(size_t{q} * values_per_query_), values_per_query_, 0);
  }
}

void QueryPool::Write(uint32_t query, const uint64_t* values) {
  std::copy_n(values, values_per_query_, values_.begin() + ptrdiff_t(size_t{query} * values_per_query_));
  available_[query] = true;
}

bool QueryPool::WriteResult(uint32_t query, VkQueryResultFlags flags, std::byte* out) const {
  const bool wide = (flags & VK_QUERY_RESULT_64_BIT) != 0;
  const bool is_available = available_[query];
  const bool write_values = is_available || (flags & VK_QUERY_RESULT_PARTIAL_BIT);
  uint32_t n = values_per_query_;
  for (uint32_t i = 0; i < n && write_values; ++i) {
    uint64_t v = values(query)[i];
    if (wide) {
      std::memcpy(out + i * 8, &v, 8);
    } else {
      auto narrow = static_cast<uint32_t>(v);
      std::memcpy(out + i * 4, &narrow, 4);
    }
  }
  if (flags & VK_QUERY_RESULT_WITH_AVAILABILITY_BIT) {
    uint64_t a = is_available ? 1 : 0;
    if (wide) {
      std::memcpy(out + n * 8, &a, 8);
    } else {
      auto narrow = static_cast<uint32_t>(a);
      std::memcpy(out + n * 4, &narrow, 4);
    }
  }
  return is_available;
}

VkResult vkCreateQueryPool(VkDevice device, const VkQueryPoolCreateInfo* pCreateInfo,
                           const VkAllocationCallbacks* pAllocator, VkQueryPool* pQueryPool) {
  if (pCreateInfo->queryType != VK_QUERY_TYPE_TIMESTAMP &&
      pCreateInfo->queryType != VK_QUERY_TYPE_PIPELINE_STATISTICS) {
    Report(FromHandle<Device>(device), MessageKind::kUnsupported,
           "query type " + std::to_string(pCreateInfo->queryType) + " is not supported");
    return VK_ERROR_FEATURE_NOT_PRESENT;
  }
  return CreateObject<QueryPool>(pAllocator, pQueryPool, pCreateInfo->queryType,
                                 pCreateInfo->queryCount, pCreateInfo->pipelineStatistics);
}

void vkDestroyQueryPool(VkDevice, VkQueryPool queryPool, const VkAllocationCallbacks* pAllocator) {
  DeleteObject(pAllocator, FromHandle<QueryPool>(queryPool));
}

VkResult vkGetQueryPoolResults(VkDevice device, VkQueryPool queryPool, uint32_t firstQuery,
                               uint32_t queryCount, size_t, void* pData, VkDeviceSize stride,
                               VkQueryResultFlags flags) {
  Device* d = FromHandle<Device>(device);
  const QueryPool* pool = FromHandle<QueryPool>(queryPool);
  if (flags & VK_QUERY_RESULT_WAIT_BIT) {
    VkResult r = d->WaitFor(
        [&] {
          for (uint32_t q = firstQuery; q < firstQuery + queryCount; ++q) {
            if (!pool->available(q)) return false;
          }
          return true;
        },
        UINT64_MAX);
    if (r != VK_SUCCESS) return r;
  }
  std::lock_guard lock(d->sync_mutex());
  VkResult result = VK_SUCCESS;
  auto* out = static_cast<std::byte*>(pData);
  for (uint32_t i = 0; i < queryCount; ++i) {
    if (!pool->WriteResult(firstQuery + i, flags, out + i * stride)) result = VK_NOT_READY;
  }
  return d->lost() ? VK_ERROR_DEVICE_LOST : result;
}

void vkResetQueryPool(VkDevice device, VkQueryPool queryPool, uint32_t firstQuery,
                      uint32_t queryCount) {
  FromHandle<Device>(device)->ChangeSyncState(
      [&] { FromHandle<QueryPool>(queryPool)->Reset(firstQuery, queryCount); });
}

}  // namespace vksim::icd
