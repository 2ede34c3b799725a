// VkQueryPool: timestamp and pipeline-statistics queries. Results and availability are guarded
// by the device's sync mutex, so vkGetQueryPoolResults with VK_QUERY_RESULT_WAIT_BIT can wait
// for a queue thread to write them.
#pragma once

#include <cstdint>
#include <vector>

#include "vulkan/object.h"

namespace vksim::icd {

class QueryPool {
 public:
  using VkHandle = VkQueryPool;
  QueryPool(VkQueryType type, uint32_t count, VkQueryPipelineStatisticFlags statistics);

  VkQueryType type() const { return type_; }
  uint32_t count() const { return count_; }
  // Values per query: 1 for timestamps, one per statistic bit for pipeline statistics.
  uint32_t values_per_query() const { return values_per_query_; }
  // The statistics a pipeline-statistics query counts (its values, lowest bit first).
  VkQueryPipelineStatisticFlags statistics() const { return statistics_; }

  // All under Device::sync_mutex().
  void Reset(uint32_t first, uint32_t count);
  void Write(uint32_t query, const uint64_t* values);
  bool available(uint32_t query) const { return available_[query]; }
  const uint64_t* values(uint32_t query) const { return &values_[size_t{query} * values_per_query_]; }

  // Writes one query's result in the layout vkGetQueryPoolResults and
  // vkCmdCopyQueryPoolResults share; returns false when it was not available.
  bool WriteResult(uint32_t query, VkQueryResultFlags flags, std::byte* out) const;

 private:
  VkQueryType type_;
  uint32_t count_;
  uint32_t values_per_query_;
  VkQueryPipelineStatisticFlags statistics_ = 0;
  std::vector<uint64_t> values_;
  std::vector<bool> available_;
};

// Nanoseconds of the steady clock: what timestamps write, with timestampPeriod = 1.
uint64_t TimestampNow();

}  // namespace vksim::icd
