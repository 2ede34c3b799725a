// Command pools and command buffers. A command buffer records typed commands (commands.h) and
// the compute state they capture; it is executed by a queue thread, any number of times.
#pragma once

#include <memory>
#include <string>
#include <mutex>
#include <unordered_set>
#include <vector>

#include "vulkan/commands.h"
#include "vulkan/draw_commands.h"
#include "vulkan/object.h"

namespace vksim::icd {

class CommandPool;
class Device;

class CommandBuffer : public Dispatchable {
 public:
  using VkHandle = VkCommandBuffer;
  CommandBuffer(Device* device, CommandPool* pool, VkCommandBufferLevel level)
      : device_(device), pool_(pool), level_(level) {}

  Device* device() const { return device_; }
  CommandPool* pool() const { return pool_; }
  VkCommandBufferLevel level() const { return level_; }

  void Begin();
  void Reset();
  template <typename C, typename... Args>
  void Record(Args&&... args) {
    commands_.push_back(std::make_unique<C>(std::forward<Args>(args)...));
  }
  void Execute(ExecutionContext& context) const;
  // One line per command, for traces and tests.
  std::vector<std::string> Describe() const;

  ComputeBinding& compute() { return compute_; }
  GraphicsBinding& graphics() { return graphics_; }

  // A command vksim does not implement was recorded (unimplemented.h): the first one's name, or
  // empty. vkEndCommandBuffer and vkQueueSubmit fail for such a command buffer.
  void MarkUnimplemented(const char* command) {
    if (unimplemented_command_.empty()) unimplemented_command_ = command;
  }
  const std::string& unimplemented_command() const { return unimplemented_command_; }

 private:
  Device* device_;
  CommandPool* pool_;
  VkCommandBufferLevel level_;
  std::vector<std::unique_ptr<Command>> commands_;
  ComputeBinding compute_;  // the state vkCmdBind*/vkCmdPush* build while recording
  GraphicsBinding graphics_;
  std::string unimplemented_command_;
};

class CommandPool {
 public:
  using VkHandle = VkCommandPool;
  CommandPool(Device* device, const VkAllocationCallbacks* allocator);
  ~CommandPool();
  CommandPool(const CommandPool&) = delete;
  CommandPool& operator=(const CommandPool&) = delete;

  VkResult Allocate(VkCommandBufferLevel level, CommandBuffer** out);
  void Free(CommandBuffer* command_buffer);
  void Reset();

 private:
  Device* device_;
  bool has_allocator_;
  VkAllocationCallbacks allocator_{};
  std::unordered_set<CommandBuffer*> command_buffers_;
};

}  // namespace vksim::icd
