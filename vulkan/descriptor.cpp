// Descriptor set layouts, pools, sets, updates (writes and copies), update templates
// (Vulkan spec, "Resource Descriptors"). vksim supports storage and uniform buffers, plain and
// dynamic, inline uniform blocks (bytes kept in the set, see descriptor.h), samplers (immutable
// ones too), sampled, combined and storage images, uniform and storage texel buffers, and input
// attachments (an image view, read by subpassLoad at the fragment's pixel). Other types (e.g.
// acceleration structures) are accepted in layouts (vkCreateDescriptorSetLayout cannot fail for
// them) with a message, stay unbound, and any pipeline that uses them fails to build.
// Dynamic descriptors are ordered by binding number, then array element, which is the order of
// the offsets given to vkCmdBindDescriptorSets.
#include "vulkan/descriptor.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "vulkan/buffer.h"
#include "vulkan/buffer_view.h"
#include "vulkan/debug.h"
#include "vulkan/device.h"
#include "vulkan/entry_points.h"
#include "vulkan/image.h"
#include "vulkan/sampler.h"

namespace vksim::icd {

bool IsDynamic(VkDescriptorType type) {
  return type == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC ||
         type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC;
}

bool IsBufferDescriptor(VkDescriptorType type) {
  const spirv_exec::DescriptorKind kind = KindOf(type);
  return kind == spirv_exec::DescriptorKind::kStorageBuffer ||
         kind == spirv_exec::DescriptorKind::kUniformBuffer;
}

bool IsSupportedDescriptor(VkDescriptorType type) {
  return KindOf(type) != spirv_exec::DescriptorKind::kNone;
}

namespace {

bool TakesImageInfo(VkDescriptorType type) {
  return type == VK_DESCRIPTOR_TYPE_SAMPLER || type == VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER ||
         type == VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE || type == VK_DESCRIPTOR_TYPE_STORAGE_IMAGE ||
         type == VK_DESCRIPTOR_TYPE_INPUT_ATTACHMENT;
}

bool TakesTexelBufferView(VkDescriptorType type) {
  return type == VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER ||
         type == VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER;
}

}  // namespace

spirv_exec::DescriptorKind KindOf(VkDescriptorType type) {
  switch (type) {
    case VK_DESCRIPTOR_TYPE_STORAGE_BUFFER:
    case VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC:
      return spirv_exec::DescriptorKind::kStorageBuffer;
    case VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER:
    case VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC:
    case VK_DESCRIPTOR_TYPE_INLINE_UNIFORM_BLOCK:  // the shader sees a Uniform block
      return spirv_exec::DescriptorKind::kUniformBuffer;
    case VK_DESCRIPTOR_TYPE_SAMPLER:
      return spirv_exec::DescriptorKind::kSampler;
    case VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE:
      return spirv_exec::DescriptorKind::kSampledImage;
    case VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER:
      return spirv_exec::DescriptorKind::kCombinedImageSampler;
    case VK_DESCRIPTOR_TYPE_STORAGE_IMAGE:
      return spirv_exec::DescriptorKind::kStorageImage;
    case VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER:
      return spirv_exec::DescriptorKind::kUniformTexelBuffer;
    case VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER:
      return spirv_exec::DescriptorKind::kStorageTexelBuffer;
    case VK_DESCRIPTOR_TYPE_INPUT_ATTACHMENT:
      return spirv_exec::DescriptorKind::kInputAttachment;
    default:
      return spirv_exec::DescriptorKind::kNone;  // a Vulkan enum: every other type is unsupported
  }
}

const char* DescriptorTypeName(VkDescriptorType type) {
  switch (type) {
    case VK_DESCRIPTOR_TYPE_STORAGE_BUFFER: return "storage buffer";
    case VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC: return "dynamic storage buffer";
    case VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER: return "uniform buffer";
    case VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC: return "dynamic uniform buffer";
    case VK_DESCRIPTOR_TYPE_SAMPLER: return "sampler";
    case VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER: return "combined image sampler";
    case VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE: return "sampled image";
    case VK_DESCRIPTOR_TYPE_STORAGE_IMAGE: return "storage image";
    case VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER: return "uniform texel buffer";
    case VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER: return "storage texel buffer";
    case VK_DESCRIPTOR_TYPE_INPUT_ATTACHMENT: return "input attachment";
    case VK_DESCRIPTOR_TYPE_INLINE_UNIFORM_BLOCK: return "inline uniform block";
    default: return "unknown descriptor type";
  }
}

const DescriptorBinding* DescriptorSetLayoutInfo::Find(uint32_t binding) const {
  auto it = std::lower_bound(bindings.begin(), bindings.end(), binding,
                             [](const DescriptorBinding& b, uint32_t n) { return b.binding < n; });
  return it != bindings.end() && it->binding == binding ? &*it : nullptr;
}

DescriptorStore::DescriptorStore(std::shared_ptr<const DescriptorSetLayoutInfo> layout,
                                 uint32_t variable_count)
    : layout_(std::move(layout)) {
  contents_.bindings.resize(layout_->binding_slots);
  room_.resize(layout_->binding_slots);
  inline_bytes_.resize(layout_->binding_slots);
  for (const DescriptorBinding& b : layout_->bindings) {
    uint32_t count = &b == layout_->variable_binding ? std::min(b.count, variable_count) : b.count;
    if (b.type == VK_DESCRIPTOR_TYPE_INLINE_UNIFORM_BLOCK) {
      inline_bytes_[b.binding].resize(count);  // zeros until written
      contents_.bindings[b.binding].resize(count > 0 ? 1 : 0);
      room_[b.binding].resize(count > 0 ? 1 : 0, 0);
      continue;
    }
    contents_.bindings[b.binding].resize(count);
    room_[b.binding].resize(count, 0);
    for (uint32_t e = 0; e < count && e < b.immutable_samplers.size(); ++e) {
      spirv_exec::Descriptor& d = contents_.bindings[b.binding][e];
      d.kind = KindOf(b.type);
      d.sampler = b.immutable_samplers[e].get();
    }
  }
  PointInlineDescriptors();
}

DescriptorStore::DescriptorStore(const DescriptorStore& other)
    : layout_(other.layout_),
      contents_(other.contents_),
      room_(other.room_),
      inline_bytes_(other.inline_bytes_) {
  PointInlineDescriptors();
}

void DescriptorStore::PointInlineDescriptors() {
  for (uint32_t binding = 0; binding < inline_bytes_.size(); ++binding) {
    std::vector<std::byte>& bytes = inline_bytes_[binding];
    if (bytes.empty()) continue;
    contents_.bindings[binding][0] = {spirv_exec::DescriptorKind::kUniformBuffer, {bytes.data(), bytes.size()}};
  }
}

void DescriptorStore::WriteInline(uint32_t binding, uint32_t offset, uint32_t size,
                                  const void* data) {
  if (binding >= inline_bytes_.size()) return;
  std::vector<std::byte>& bytes = inline_bytes_[binding];
  if (offset >= bytes.size()) return;
  std::memcpy(bytes.data() + offset, data, std::min<size_t>(size, bytes.size() - offset));
}

bool DescriptorStore::Advance(uint32_t* binding, uint32_t* element) const {
  ++*element;
  while (*binding < contents_.bindings.size() && *element >= contents_.bindings[*binding].size()) {
    ++*binding;
    *element = 0;
  }
  return *binding < contents_.bindings.size();
}

void DescriptorStore::WriteOne(uint32_t binding, uint32_t element,
                               const VkDescriptorBufferInfo& info) {
  const DescriptorBinding* b = layout_->Find(binding);
  if (b == nullptr || element >= contents_.bindings[binding].size()) return;
  spirv_exec::Descriptor& d = contents_.bindings[binding][element];
  const Buffer* buffer = FromHandle<Buffer>(info.buffer);
  if (buffer == nullptr) {  // a null descriptor (robustness2)
    d = {};
    room_[binding][element] = 0;
    return;
  }
  d.kind = KindOf(b->type);
  d.buffer = buffer->View(info.offset, info.range);
  room_[binding][element] = info.offset < buffer->size() ? buffer->size() - info.offset : 0;
}

void DescriptorStore::WriteOne(uint32_t binding, uint32_t element,
                               const VkDescriptorImageInfo& info) {
  const DescriptorBinding* b = layout_->Find(binding);
  if (b == nullptr || element >= contents_.bindings[binding].size()) return;
  spirv_exec::Descriptor& d = contents_.bindings[binding][element];
  d.kind = KindOf(b->type);
  const bool immutable = element < b->immutable_samplers.size();
  if ((b->type == VK_DESCRIPTOR_TYPE_SAMPLER || b->type == VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER) &&
      !immutable) {
    const Sampler* sampler = FromHandle<Sampler>(info.sampler);
    d.sampler = sampler != nullptr ? &sampler->texture() : nullptr;
  }
  if (b->type != VK_DESCRIPTOR_TYPE_SAMPLER) {
    const ImageView* view = FromHandle<ImageView>(info.imageView);
    d.image = view != nullptr ? &view->texture() : nullptr;  // null: a null descriptor
  }
}

void DescriptorStore::WriteOne(uint32_t binding, uint32_t element, VkBufferView view) {
  const DescriptorBinding* b = layout_->Find(binding);
  if (b == nullptr || element >= contents_.bindings[binding].size()) return;
  spirv_exec::Descriptor& d = contents_.bindings[binding][element];
  d.kind = KindOf(b->type);
  const BufferView* buffer_view = FromHandle<BufferView>(view);
  d.image = buffer_view != nullptr ? &buffer_view->texture() : nullptr;  // null: a null descriptor
}

void DescriptorStore::CopyFrom(const DescriptorStore& source, uint32_t source_binding,
                               uint32_t source_element, uint32_t binding, uint32_t element,
                               uint32_t count) {
  if (source_binding < source.inline_bytes_.size() && !source.inline_bytes_[source_binding].empty()) {
    // Inline uniform blocks: `count` bytes from byte `source_element` to byte `element`.
    const std::vector<std::byte>& from = source.inline_bytes_[source_binding];
    if (source_element >= from.size()) return;
    WriteInline(binding, element, std::min<uint32_t>(count, uint32_t(from.size() - source_element)),
                from.data() + source_element);
    return;
  }
  for (uint32_t i = 0; i < count; ++i) {
    if (i > 0 && (!source.Advance(&source_binding, &source_element) || !Advance(&binding, &element))) {
      return;
    }
    if (source_binding >= source.contents_.bindings.size() ||
        source_element >= source.contents_.bindings[source_binding].size() ||
        binding >= contents_.bindings.size() || element >= contents_.bindings[binding].size()) {
      return;
    }
    contents_.bindings[binding][element] = source.contents_.bindings[source_binding][source_element];
    room_[binding][element] = source.room_[source_binding][source_element];
  }
}

void DescriptorStore::Resolve(std::span<const uint32_t> dynamic_offsets,
                              spirv_exec::DescriptorSetContents* out) const {
  *out = contents_;
  for (const DescriptorBinding& b : layout_->bindings) {
    if (!IsDynamic(b.type)) continue;
    for (uint32_t e = 0; e < out->bindings[b.binding].size(); ++e) {
      uint32_t index = b.first_dynamic + e;
      if (index >= dynamic_offsets.size()) return;
      simt::BufferView& view = out->bindings[b.binding][e].buffer;
      if (view.data == nullptr) continue;
      VkDeviceSize room = room_[b.binding][e];
      VkDeviceSize offset = std::min<VkDeviceSize>(dynamic_offsets[index], room);
      view.data += offset;
      view.size = std::min(view.size, room - offset);  // never past the buffer's end
    }
  }
}

void ApplyWrite(DescriptorStore& store, const VkWriteDescriptorSet& write) {
  if (write.descriptorType == VK_DESCRIPTOR_TYPE_INLINE_UNIFORM_BLOCK) {
    const auto* block = FindInChain<VkWriteDescriptorSetInlineUniformBlock>(
        write.pNext, VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET_INLINE_UNIFORM_BLOCK);
    if (block != nullptr) {
      store.WriteInline(write.dstBinding, write.dstArrayElement,
                        std::min(block->dataSize, write.descriptorCount), block->pData);
    }
    return;
  }
  if (TakesImageInfo(write.descriptorType)) {
    store.WriteDescriptors(write.dstBinding, write.dstArrayElement, write.descriptorCount,
                           [&](uint32_t i) { return write.pImageInfo[i]; });
  } else if (TakesTexelBufferView(write.descriptorType)) {
    store.WriteDescriptors(write.dstBinding, write.dstArrayElement, write.descriptorCount,
                           [&](uint32_t i) { return write.pTexelBufferView[i]; });
  } else if (IsBufferDescriptor(write.descriptorType)) {
    store.WriteDescriptors(write.dstBinding, write.dstArrayElement, write.descriptorCount,
                           [&](uint32_t i) { return write.pBufferInfo[i]; });
  }
  // Other types cannot be written: vksim has no such descriptors (the layout said so).
}

void DescriptorUpdateTemplate::Apply(DescriptorStore& store, const void* data) const {
  const auto* bytes = static_cast<const std::byte*>(data);
  for (const DescriptorUpdateEntry& entry : entries_) {
    if (entry.type == VK_DESCRIPTOR_TYPE_INLINE_UNIFORM_BLOCK) {
      // count bytes at byte `element`, read from offset (the stride does not apply).
      store.WriteInline(entry.binding, entry.element, entry.count, bytes + entry.offset);
      continue;
    }
    // Each element is read with memcpy: the application's data need not be aligned.
    auto element_at = [&]<typename Info>(uint32_t i, Info*) {
      Info info;
      std::memcpy(&info, bytes + entry.offset + i * entry.stride, sizeof(info));
      return info;
    };
    if (TakesImageInfo(entry.type)) {
      store.WriteDescriptors(entry.binding, entry.element, entry.count, [&](uint32_t i) {
        return element_at(i, static_cast<VkDescriptorImageInfo*>(nullptr));
      });
    } else if (TakesTexelBufferView(entry.type)) {
      store.WriteDescriptors(entry.binding, entry.element, entry.count, [&](uint32_t i) {
        return element_at(i, static_cast<VkBufferView*>(nullptr));
      });
    } else if (IsBufferDescriptor(entry.type)) {
      store.WriteDescriptors(entry.binding, entry.element, entry.count, [&](uint32_t i) {
        return element_at(i, static_cast<VkDescriptorBufferInfo*>(nullptr));
      });
    }
  }
}

VkResult DescriptorPool::Allocate(std::shared_ptr<const DescriptorSetLayoutInfo> layout,
                                  uint32_t variable_count, DescriptorSet** out) {
  if (sets_.size() >= max_sets_) return VK_ERROR_OUT_OF_POOL_MEMORY;
  auto* set = new DescriptorSet(this, std::move(layout), variable_count);
  sets_.insert(set);
  *out = set;
  return VK_SUCCESS;
}

void DescriptorPool::Free(DescriptorSet* set) {
  if (sets_.erase(set) != 0) delete set;
}

void DescriptorPool::Reset() {
  for (DescriptorSet* set : sets_) delete set;
  sets_.clear();
}

// --- Commands -----------------------------------------------------------------------------

namespace {

// The layout info; `report_to`: the device whose instance hears about unsupported types (null:
// nobody, for vkGetDescriptorSetLayoutSupport).
std::shared_ptr<DescriptorSetLayoutInfo> MakeLayoutInfo(const VkDescriptorSetLayoutCreateInfo& info,
                                                        const Device* report_to) {
  auto layout = std::make_shared<DescriptorSetLayoutInfo>();
  layout->push_descriptor =
      (info.flags & VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR) != 0;
  const auto* flags = FindInChain<VkDescriptorSetLayoutBindingFlagsCreateInfo>(
      info.pNext, VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_BINDING_FLAGS_CREATE_INFO);
  if (flags != nullptr && flags->bindingCount != info.bindingCount) flags = nullptr;  // invalid
  int64_t variable_binding = -1;
  for (uint32_t i = 0; i < info.bindingCount; ++i) {
    const auto& b = info.pBindings[i];
    if (b.descriptorCount > 0 && !IsSupportedDescriptor(b.descriptorType) && report_to != nullptr) {
      Report(report_to, MessageKind::kUnsupportedNote,
             std::string("descriptor type '") + DescriptorTypeName(b.descriptorType) +
                 "' (binding " + std::to_string(b.binding) +
                 ") is not supported yet; it stays unbound");
    }
    if (flags != nullptr &&
        (flags->pBindingFlags[i] & VK_DESCRIPTOR_BINDING_VARIABLE_DESCRIPTOR_COUNT_BIT)) {
      variable_binding = b.binding;
    }
    DescriptorBinding binding{b.binding, b.descriptorType, b.descriptorCount, b.stageFlags, 0, {}};
    const bool takes_samplers = b.descriptorType == VK_DESCRIPTOR_TYPE_SAMPLER ||
                                b.descriptorType == VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    if (takes_samplers && b.pImmutableSamplers != nullptr) {
      for (uint32_t e = 0; e < b.descriptorCount; ++e) {
        const Sampler* sampler = FromHandle<Sampler>(b.pImmutableSamplers[e]);
        binding.immutable_samplers.push_back(
            sampler != nullptr ? std::make_shared<const graphics::TextureSampler>(sampler->texture())
                               : nullptr);
      }
    }
    layout->bindings.push_back(std::move(binding));
    layout->binding_slots = std::max(layout->binding_slots, b.binding + 1);
  }
  std::sort(layout->bindings.begin(), layout->bindings.end(),
            [](const DescriptorBinding& a, const DescriptorBinding& b) { return a.binding < b.binding; });
  // After the sort: the pointer is into the final vector.
  if (variable_binding >= 0) layout->variable_binding = layout->Find(uint32_t(variable_binding));
  for (DescriptorBinding& b : layout->bindings) {
    if (!IsDynamic(b.type)) continue;
    b.first_dynamic = layout->dynamic_count;
    layout->dynamic_count += b.count;
  }
  return layout;
}

}  // namespace

VkResult vkCreateDescriptorSetLayout(VkDevice device,
                                     const VkDescriptorSetLayoutCreateInfo* pCreateInfo,
                                     const VkAllocationCallbacks* pAllocator,
                                     VkDescriptorSetLayout* pSetLayout) {
  return CreateObject<DescriptorSetLayout>(pAllocator, pSetLayout,
                                           MakeLayoutInfo(*pCreateInfo, FromHandle<Device>(device)));
}

void vkDestroyDescriptorSetLayout(VkDevice, VkDescriptorSetLayout descriptorSetLayout,
                                  const VkAllocationCallbacks* pAllocator) {
  DeleteObject(pAllocator, FromHandle<DescriptorSetLayout>(descriptorSetLayout));
}

void vkGetDescriptorSetLayoutSupport(VkDevice, const VkDescriptorSetLayoutCreateInfo* pCreateInfo,
                                     VkDescriptorSetLayoutSupport* pSupport) {
  bool supported = true;
  for (uint32_t i = 0; i < pCreateInfo->bindingCount; ++i) {
    const auto& b = pCreateInfo->pBindings[i];
    supported = supported && (b.descriptorCount == 0 || IsSupportedDescriptor(b.descriptorType));
    supported = supported && (b.descriptorType != VK_DESCRIPTOR_TYPE_INLINE_UNIFORM_BLOCK ||
                              b.descriptorCount <= kMaxInlineUniformBlockSize);
  }
  pSupport->supported = supported ? VK_TRUE : VK_FALSE;
  const bool variable = MakeLayoutInfo(*pCreateInfo, nullptr)->variable_binding != nullptr;
  for (auto* s = static_cast<VkBaseOutStructure*>(pSupport->pNext); s; s = s->pNext) {
    if (s->sType == VK_STRUCTURE_TYPE_DESCRIPTOR_SET_VARIABLE_DESCRIPTOR_COUNT_LAYOUT_SUPPORT) {
      // A set's descriptors are one vector per binding: any count up to the per-set limit.
      reinterpret_cast<VkDescriptorSetVariableDescriptorCountLayoutSupport*>(s)
          ->maxVariableDescriptorCount = variable && supported ? kMaxVariableDescriptorCount : 0;
    }
  }
}

VkResult vkCreateDescriptorPool(VkDevice, const VkDescriptorPoolCreateInfo* pCreateInfo,
                                const VkAllocationCallbacks* pAllocator,
                                VkDescriptorPool* pDescriptorPool) {
  return CreateObject<DescriptorPool>(pAllocator, pDescriptorPool, pCreateInfo->maxSets);
}

void vkDestroyDescriptorPool(VkDevice, VkDescriptorPool descriptorPool,
                             const VkAllocationCallbacks* pAllocator) {
  DeleteObject(pAllocator, FromHandle<DescriptorPool>(descriptorPool));
}

VkResult vkResetDescriptorPool(VkDevice, VkDescriptorPool descriptorPool,
                               VkDescriptorPoolResetFlags) {
  FromHandle<DescriptorPool>(descriptorPool)->Reset();
  return VK_SUCCESS;
}

VkResult vkAllocateDescriptorSets(VkDevice device, const VkDescriptorSetAllocateInfo* pAllocateInfo,
                                  VkDescriptorSet* pDescriptorSets) {
  auto* pool = FromHandle<DescriptorPool>(pAllocateInfo->descriptorPool);
  const auto* variable = FindInChain<VkDescriptorSetVariableDescriptorCountAllocateInfo>(
      pAllocateInfo->pNext, VK_STRUCTURE_TYPE_DESCRIPTOR_SET_VARIABLE_DESCRIPTOR_COUNT_ALLOCATE_INFO);
  // descriptorSetCount 0 there means "no variable counts": every such binding gets 0.
  if (variable != nullptr && variable->descriptorSetCount != pAllocateInfo->descriptorSetCount) {
    variable = nullptr;
  }
  for (uint32_t i = 0; i < pAllocateInfo->descriptorSetCount; ++i) {
    DescriptorSet* set = nullptr;
    const uint32_t variable_count = variable != nullptr ? variable->pDescriptorCounts[i] : 0;
    VkResult result =
        pool->Allocate(FromHandle<DescriptorSetLayout>(pAllocateInfo->pSetLayouts[i])->info(),
                       variable_count, &set);
    if (result != VK_SUCCESS) {
      // All or nothing: free what this call allocated, and null every handle.
      vkFreeDescriptorSets(device, pAllocateInfo->descriptorPool, i, pDescriptorSets);
      for (uint32_t j = 0; j < pAllocateInfo->descriptorSetCount; ++j) pDescriptorSets[j] = VK_NULL_HANDLE;
      return result;
    }
    pDescriptorSets[i] = ToHandle(set);
  }
  return VK_SUCCESS;
}

VkResult vkFreeDescriptorSets(VkDevice, VkDescriptorPool descriptorPool, uint32_t descriptorSetCount,
                              const VkDescriptorSet* pDescriptorSets) {
  auto* pool = FromHandle<DescriptorPool>(descriptorPool);
  for (uint32_t i = 0; i < descriptorSetCount; ++i) {
    if (DescriptorSet* set = FromHandle<DescriptorSet>(pDescriptorSets[i])) pool->Free(set);
  }
  return VK_SUCCESS;
}

void vkUpdateDescriptorSets(VkDevice, uint32_t descriptorWriteCount,
                            const VkWriteDescriptorSet* pDescriptorWrites,
                            uint32_t descriptorCopyCount, const VkCopyDescriptorSet* pDescriptorCopies) {
  for (uint32_t i = 0; i < descriptorWriteCount; ++i) {
    const VkWriteDescriptorSet& write = pDescriptorWrites[i];
    ApplyWrite(FromHandle<DescriptorSet>(write.dstSet)->store(), write);
  }
  for (uint32_t i = 0; i < descriptorCopyCount; ++i) {
    const VkCopyDescriptorSet& copy = pDescriptorCopies[i];
    FromHandle<DescriptorSet>(copy.dstSet)
        ->store()
        .CopyFrom(FromHandle<DescriptorSet>(copy.srcSet)->store(), copy.srcBinding,
                  copy.srcArrayElement, copy.dstBinding, copy.dstArrayElement, copy.descriptorCount);
  }
}

VkResult vkCreateDescriptorUpdateTemplate(VkDevice,
                                          const VkDescriptorUpdateTemplateCreateInfo* pCreateInfo,
                                          const VkAllocationCallbacks* pAllocator,
                                          VkDescriptorUpdateTemplate* pDescriptorUpdateTemplate) {
  std::vector<DescriptorUpdateEntry> entries;
  for (uint32_t i = 0; i < pCreateInfo->descriptorUpdateEntryCount; ++i) {
    const auto& e = pCreateInfo->pDescriptorUpdateEntries[i];
    entries.push_back({e.dstBinding, e.dstArrayElement, e.descriptorCount, e.descriptorType,
                       e.offset, e.stride});
  }
  return CreateObject<DescriptorUpdateTemplate>(pAllocator, pDescriptorUpdateTemplate,
                                                std::move(entries));
}

void vkDestroyDescriptorUpdateTemplate(VkDevice, VkDescriptorUpdateTemplate descriptorUpdateTemplate,
                                       const VkAllocationCallbacks* pAllocator) {
  DeleteObject(pAllocator, FromHandle<DescriptorUpdateTemplate>(descriptorUpdateTemplate));
}

void vkUpdateDescriptorSetWithTemplate(VkDevice, VkDescriptorSet descriptorSet,
                                       VkDescriptorUpdateTemplate descriptorUpdateTemplate,
                                       const void* pData) {
  FromHandle<DescriptorUpdateTemplate>(descriptorUpdateTemplate)
      ->Apply(FromHandle<DescriptorSet>(descriptorSet)->store(), pData);
}

}  // namespace vksim::icd
