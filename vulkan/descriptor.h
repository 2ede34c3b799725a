// Descriptor set layouts, pools, sets and update templates. A set's contents are kept directly
// in the executor's shape (spirv_exec::DescriptorSetContents: BufferViews into device memory,
// and the texture unit's images and samplers that image views, buffer views and samplers own),
// so a dispatch hands them over without translation; only dynamic offsets need a resolved copy.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <unordered_set>
#include <vector>

#include "graphics/texture_unit.h"
#include "spirv_exec/resources.h"
#include "vulkan/object.h"

namespace vksim::icd {

class DescriptorPool;

// The most descriptors a variable-count binding may have: maxDescriptorSetStorageBuffers and
// maxDescriptorSetUniformBuffers (physical_device.cpp).
inline constexpr uint32_t kMaxVariableDescriptorCount = 1u << 16;
// maxInlineUniformBlockSize: the bytes of one inline uniform block binding (they live in host
// memory with the set, so the limit is only there to be a limit).
inline constexpr uint32_t kMaxInlineUniformBlockSize = 1u << 16;
// maxPerStage/maxDescriptorSet(UpdateAfterBind)InlineUniformBlocks.
inline constexpr uint32_t kMaxInlineUniformBlocks = 1024;

struct DescriptorBinding {
  uint32_t binding = 0;
  VkDescriptorType type = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  uint32_t count = 0;
  VkShaderStageFlags stages = 0;
  uint32_t first_dynamic = 0;  // index of its first element among the set's dynamic offsets
  // Immutable samplers (pImmutableSamplers), copied so that the layout does not depend on the
  // VkSampler objects' lifetime; empty when the binding has none.
  std::vector<std::shared_ptr<const graphics::TextureSampler>> immutable_samplers;
};

bool IsDynamic(VkDescriptorType type);
// Storage and uniform buffers (plain, dynamic) and inline uniform blocks.
bool IsBufferDescriptor(VkDescriptorType type);
// Descriptors vksim has: buffers, inline uniform blocks, samplers, sampled, combined and storage
// images, uniform and storage texel buffers, input attachments.
bool IsSupportedDescriptor(VkDescriptorType type);
spirv_exec::DescriptorKind KindOf(VkDescriptorType type);
const char* DescriptorTypeName(VkDescriptorType type);

// Immutable after creation and shared (sets and pipeline layouts outlive their layout handle).
struct DescriptorSetLayoutInfo {
  std::vector<DescriptorBinding> bindings;  // sorted by binding number
  uint32_t dynamic_count = 0;               // dynamic descriptors, in binding/element order
  uint32_t binding_slots = 0;               // highest binding + 1
  bool push_descriptor = false;
  // The binding with VK_DESCRIPTOR_BINDING_VARIABLE_DESCRIPTOR_COUNT_BIT (always the highest),
  // or null: its sets hold as many descriptors as their allocation asks for.
  const DescriptorBinding* variable_binding = nullptr;

  const DescriptorBinding* Find(uint32_t binding) const;
};

class DescriptorSetLayout {
 public:
  using VkHandle = VkDescriptorSetLayout;
  explicit DescriptorSetLayout(std::shared_ptr<const DescriptorSetLayoutInfo> info)
      : info_(std::move(info)) {}
  const std::shared_ptr<const DescriptorSetLayoutInfo>& info() const { return info_; }

 private:
  std::shared_ptr<const DescriptorSetLayoutInfo> info_;
};

// The contents of one set (or of one push-descriptor snapshot).
//
// An inline uniform block binding (VK_DESCRIPTOR_TYPE_INLINE_UNIFORM_BLOCK) holds its bytes in
// the store itself: its descriptorCount is a size in bytes, and it appears to the executor as
// one uniform-buffer descriptor whose view is those bytes, so the shader reads it as the
// Uniform block it declares. Writes and copies address it by byte offset (dstArrayElement) and
// byte count (descriptorCount), and never roll over into the next binding.
class DescriptorStore {
 public:
  // `variable_count`: descriptors of the layout's variable-count binding, if it has one (at
  // most the binding's layout count; bytes for an inline uniform block).
  explicit DescriptorStore(std::shared_ptr<const DescriptorSetLayoutInfo> layout,
                           uint32_t variable_count = UINT32_MAX);
  // Copies point their inline-uniform-block descriptors at their own bytes.
  DescriptorStore(const DescriptorStore& other);
  DescriptorStore& operator=(const DescriptorStore&) = delete;

  const DescriptorSetLayoutInfo& layout() const { return *layout_; }
  const spirv_exec::DescriptorSetContents& contents() const { return contents_; }

  // Writes `count` consecutive descriptors from (binding, element), rolling over into the next
  // bindings as vkUpdateDescriptorSets specifies. `info(i)` gives the i-th VkDescriptorBufferInfo
  // (buffers), VkDescriptorImageInfo (samplers and images) or VkBufferView (texel buffers).
  template <typename InfoAt>
  void WriteDescriptors(uint32_t binding, uint32_t element, uint32_t count, InfoAt&& info);
  void CopyFrom(const DescriptorStore& source, uint32_t source_binding, uint32_t source_element,
                uint32_t binding, uint32_t element, uint32_t count);
  // Writes `size` bytes at byte `offset` of an inline uniform block binding (clamped to it).
  void WriteInline(uint32_t binding, uint32_t offset, uint32_t size, const void* data);

  // The contents with the dynamic offsets applied (one per dynamic descriptor, in order).
  void Resolve(std::span<const uint32_t> dynamic_offsets, spirv_exec::DescriptorSetContents* out) const;

 private:
  // Steps (binding, element) forward by one descriptor, skipping empty bindings.
  bool Advance(uint32_t* binding, uint32_t* element) const;
  void WriteOne(uint32_t binding, uint32_t element, const VkDescriptorBufferInfo& info);
  void WriteOne(uint32_t binding, uint32_t element, const VkDescriptorImageInfo& info);
  void WriteOne(uint32_t binding, uint32_t element, VkBufferView view);
  // Points each inline uniform block's descriptor at this store's bytes.
  void PointInlineDescriptors();

  std::shared_ptr<const DescriptorSetLayoutInfo> layout_;
  spirv_exec::DescriptorSetContents contents_;
  // Per descriptor: bytes from the view's first byte to the end of its buffer, the room a
  // dynamic offset may move the view within.
  std::vector<std::vector<VkDeviceSize>> room_;
  // Per binding: the bytes of an inline uniform block (empty for other bindings).
  std::vector<std::vector<std::byte>> inline_bytes_;
};

class DescriptorSet {
 public:
  using VkHandle = VkDescriptorSet;
  DescriptorSet(DescriptorPool* pool, std::shared_ptr<const DescriptorSetLayoutInfo> layout,
                uint32_t variable_count)
      : pool_(pool), store_(std::move(layout), variable_count) {}
  DescriptorPool* pool() const { return pool_; }
  DescriptorStore& store() { return store_; }
  const DescriptorStore& store() const { return store_; }

 private:
  DescriptorPool* pool_;
  DescriptorStore store_;
};

class DescriptorPool {
 public:
  using VkHandle = VkDescriptorPool;
  explicit DescriptorPool(uint32_t max_sets) : max_sets_(max_sets) {}
  ~DescriptorPool() { Reset(); }
  DescriptorPool(const DescriptorPool&) = delete;
  DescriptorPool& operator=(const DescriptorPool&) = delete;

  VkResult Allocate(std::shared_ptr<const DescriptorSetLayoutInfo> layout, uint32_t variable_count,
                    DescriptorSet** out);
  void Free(DescriptorSet* set);
  void Reset();

 private:
  uint32_t max_sets_;
  std::unordered_set<DescriptorSet*> sets_;
};

struct DescriptorUpdateEntry {
  uint32_t binding, element, count;
  VkDescriptorType type;
  size_t offset, stride;
};

class DescriptorUpdateTemplate {
 public:
  using VkHandle = VkDescriptorUpdateTemplate;
  explicit DescriptorUpdateTemplate(std::vector<DescriptorUpdateEntry> entries)
      : entries_(std::move(entries)) {}
  // Applies the template's entries, read from `data`, to `store`.
  void Apply(DescriptorStore& store, const void* data) const;

 private:
  std::vector<DescriptorUpdateEntry> entries_;
};

// Applies one VkWriteDescriptorSet to a store (vkUpdateDescriptorSets, vkCmdPushDescriptorSetKHR).
void ApplyWrite(DescriptorStore& store, const VkWriteDescriptorSet& write);

template <typename InfoAt>
void DescriptorStore::WriteDescriptors(uint32_t binding, uint32_t element, uint32_t count,
                                       InfoAt&& info) {
  for (uint32_t i = 0; i < count; ++i) {
    if (i > 0 && !Advance(&binding, &element)) return;
    WriteOne(binding, element, info(i));
  }
}

}  // namespace vksim::icd
