// Invalid queue requests fail at vkCreateDevice with a message, instead of a device whose
// queues come back null and crash the application later (issue 10, item 11: a zeroed
// VkDeviceQueueCreateInfo was accepted, vkGetDeviceQueue gave VK_NULL_HANDLE and the program
// crashed in vkQueueSubmit). An ordinary program, through the system loader, tries each
// mistake below and expects a failing VkResult and a driver message naming it; then, on a valid
// device, asks vkGetDeviceQueue/vkGetDeviceQueue2 for queues that were not created and expects
// VK_NULL_HANDLE with a message, and a real queue for the one that was. Every call here breaks
// valid usage on purpose, so the validation layer is never enabled; on drivers that do not
// check (lavapipe) it fails by design.
#include <cstring>

#include "client_program.h"

namespace {

struct Attempt {
  const char* what;      // the mistake
  const char* message;   // text the driver's message must contain
  std::vector<VkDeviceQueueCreateInfo> queues;
  bool null_array = false;  // pass pQueueCreateInfos = NULL
};

}  // namespace

int main() {
  client::Checklist checks;
  client::Instance instance("queue_requests", /*validate=*/false);
  const uint32_t family = instance.ComputeFamily();
  const uint32_t family_count = static_cast<uint32_t>(instance.families().size());
  const uint32_t queue_count = instance.families()[family].queueCount;
  const std::vector<float> priorities(queue_count + 1, 1.0f);
  const float bad_priority = 2.0f;

  VkDeviceQueueCreateInfo good{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  good.queueFamilyIndex = family;
  good.queueCount = 1;
  good.pQueuePriorities = priorities.data();
  VkDeviceQueueCreateInfo zeroed;
  std::memset(&zeroed, 0, sizeof(zeroed));  // what the crashing application passed

  std::vector<Attempt> attempts;
  attempts.push_back({"a zeroed VkDeviceQueueCreateInfo", "queueCount is 0", {zeroed}});
  VkDeviceQueueCreateInfo q = good;
  q.queueCount = 0;
  attempts.push_back({"queueCount 0", "queueCount is 0", {q}});
  q = good;
  q.queueFamilyIndex = family_count;
  attempts.push_back({"a queue family index out of range", "queue families", {q}});
  q = good;
  q.queueCount = queue_count + 1;
  attempts.push_back({"more queues than the family has", "queueCount is", {q}});
  q = good;
  q.pQueuePriorities = nullptr;
  attempts.push_back({"null priorities", "pQueuePriorities is null", {q}});
  q = good;
  q.pQueuePriorities = &bad_priority;
  attempts.push_back({"a priority above 1", "priorities lie in [0, 1]", {q}});
  attempts.push_back({"the same family twice", "again", {good, good}});
  attempts.push_back({"no queue create infos", "no queues are requested", {}});
  attempts.push_back({"a null pQueueCreateInfos", "no queues are requested", {good}, true});

  client::Messages& heard = instance.messages();
  for (const Attempt& attempt : attempts) {
    heard.Clear();
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.queueCreateInfoCount = static_cast<uint32_t>(attempt.queues.size());
    info.pQueueCreateInfos = attempt.null_array ? nullptr : attempt.queues.data();
    VkDevice device = VK_NULL_HANDLE;
    const VkResult r = vkCreateDevice(instance.physical_device(), &info, nullptr, &device);
    checks.Check(r < 0, std::string("vkCreateDevice with ") + attempt.what + " fails (" +
                            std::to_string(r) + ")");
    checks.Check(heard.DriverSaid(attempt.message),
                 std::string("and the driver says so (\"") + attempt.message + "\")");
    if (r == VK_SUCCESS) vkDestroyDevice(device, nullptr);
  }

  // A valid device: only the queues it asked for exist.
  heard.Clear();
  VkDevice device = instance.CreateComputeDevice();
  VkQueue queue = VK_NULL_HANDLE;
  vkGetDeviceQueue(device, family, 0, &queue);
  checks.Check(queue != VK_NULL_HANDLE, "vkGetDeviceQueue(family, 0) gives the created queue");
  checks.Check(heard.driver.empty(), "without a message");
  queue = reinterpret_cast<VkQueue>(uintptr_t{1});
  vkGetDeviceQueue(device, family, 1, &queue);
  checks.Check(queue == VK_NULL_HANDLE, "vkGetDeviceQueue(family, 1) of a one-queue device is null");
  checks.Check(heard.DriverSaid("has no queue 1 of family"), "and the driver says why");
  heard.Clear();
  VkDeviceQueueInfo2 info2{VK_STRUCTURE_TYPE_DEVICE_QUEUE_INFO_2};
  info2.queueFamilyIndex = family;
  info2.queueIndex = 0;
  info2.flags = VK_DEVICE_QUEUE_CREATE_PROTECTED_BIT;
  queue = reinterpret_cast<VkQueue>(uintptr_t{1});
  vkGetDeviceQueue2(device, &info2, &queue);
  checks.Check(queue == VK_NULL_HANDLE,
               "vkGetDeviceQueue2 with flags the queue was not created with is null");
  checks.Check(heard.DriverSaid("other flags"), "and the driver says why");
  vkDestroyDevice(device, nullptr);
  return checks.ExitCode();
}
