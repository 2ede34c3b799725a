// The proc-address tables and the three symbols the loader looks up in the library
// (vk_icdNegotiateLoaderICDInterfaceVersion, vk_icdGetInstanceProcAddr,
// vk_icdGetPhysicalDeviceProcAddr; "Loader and ICD interface", version 5). Everything else is
// reached through these tables, so nothing else is exported (see vksim_icd.map).
//
// A Vulkan 1.0-1.3 command vksim does not implement resolves to a generated stand-in that
// reports and fails (unimplemented.h), never to null: the loader and applications call what
// they resolve.
//
// Every command is entered through Guarded<>, a generated trampoline that turns a C++ exception
// (in practice std::bad_alloc from a container) into VK_ERROR_OUT_OF_HOST_MEMORY, so no
// exception ever crosses into the application.
#include "vulkan/entry_points.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <new>
#include <optional>
#include <span>
#include <vector>

#include "vulkan/physical_device.h"
#include "vulkan/unimplemented.h"

namespace vksim::icd {
namespace {

template <typename R>
R Failure(VkResult result, const char* what) {
  if constexpr (std::is_same_v<R, VkResult>) {
    return result;
  } else {
    std::fprintf(stderr, "vksim: internal error (%s) in a command that cannot report it\n", what);
    if constexpr (!std::is_void_v<R>) return R{};
  }
}

template <auto Fn>
struct Guarded;

template <typename R, typename... Args, R (*Fn)(Args...)>
struct Guarded<Fn> {
  static VKAPI_ATTR R VKAPI_CALL Call(Args... args) {
    try {
      return Fn(args...);
    } catch (const std::bad_alloc&) {
      return Failure<R>(VK_ERROR_OUT_OF_HOST_MEMORY, "out of host memory");
    } catch (const std::exception& e) {
      return Failure<R>(VK_ERROR_UNKNOWN, e.what());
    } catch (...) {
      return Failure<R>(VK_ERROR_UNKNOWN, "unknown exception");
    }
  }
};

struct CommandEntry {
  const char* name;
  PFN_vkVoidFunction function;
  CommandLevel level;
};

constexpr auto kGlobal = CommandLevel::kGlobal;
constexpr auto kInstance = CommandLevel::kInstance;
constexpr auto kPhysicalDevice = CommandLevel::kPhysicalDevice;
constexpr auto kDevice = CommandLevel::kDevice;

// The table, sorted by name once for binary search.
std::span<const CommandEntry> Table() {
  static const std::vector<CommandEntry> table = [] {
    std::vector<CommandEntry> entries;
#define VKSIM_ADD(level)                                                                 \
  [&](const char* name, PFN_vkVoidFunction function) { entries.push_back({name, function, level}); }
    auto add_global = VKSIM_ADD(kGlobal);
    auto add_instance = VKSIM_ADD(kInstance);
    auto add_physical = VKSIM_ADD(kPhysicalDevice);
    auto add_device = VKSIM_ADD(kDevice);
#undef VKSIM_ADD
#define VKSIM_FN(name) reinterpret_cast<PFN_vkVoidFunction>(&Guarded<&name>::Call)
#define VKSIM_GLOBAL(name) add_global(#name, VKSIM_FN(name));
#define VKSIM_INSTANCE(name) add_instance(#name, VKSIM_FN(name));
#define VKSIM_PHYSICAL(name) add_physical(#name, VKSIM_FN(name));
#define VKSIM_DEVICE(name) add_device(#name, VKSIM_FN(name));
    VKSIM_GLOBAL_COMMANDS(VKSIM_GLOBAL)
    VKSIM_INSTANCE_COMMANDS(VKSIM_INSTANCE)
    VKSIM_PHYSICAL_DEVICE_COMMANDS(VKSIM_PHYSICAL)
    VKSIM_DEVICE_COMMANDS(VKSIM_DEVICE)
    std::sort(entries.begin(), entries.end(), [](const CommandEntry& a, const CommandEntry& b) {
      return std::strcmp(a.name, b.name) < 0;
    });
    // Aliases take the level and function of their command.
    std::vector<CommandEntry> aliases;
#define VKSIM_ALIAS(alias, command)                                                          \
  {                                                                                          \
    auto it = std::lower_bound(entries.begin(), entries.end(), #command,                     \
                               [](const CommandEntry& e, const char* n) {                    \
                                 return std::strcmp(e.name, n) < 0;                          \
                               });                                                           \
    aliases.push_back({#alias, it->function, it->level});                                    \
  }
    VKSIM_ALIASES(VKSIM_ALIAS)
    entries.insert(entries.end(), aliases.begin(), aliases.end());
    std::sort(entries.begin(), entries.end(), [](const CommandEntry& a, const CommandEntry& b) {
      return std::strcmp(a.name, b.name) < 0;
    });
    return entries;
  }();
  return table;
}

template <typename Entry>
const Entry* FindIn(std::span<const Entry> table, const char* name) {
  auto it = std::lower_bound(table.begin(), table.end(), name,
                             [](const Entry& e, const char* n) { return std::strcmp(e.name, n) < 0; });
  if (it == table.end() || std::strcmp(it->name, name) != 0) return nullptr;
  return &*it;
}

bool IsAdvertisedDeviceExtension(const char* name) {
  for (const VkExtensionProperties& e : PhysicalDevice::DeviceExtensions()) {
    if (std::strcmp(e.extensionName, name) == 0) return true;
  }
  return false;
}

// The implementation of `name`, else its stand-in (core names; extension aliases of core
// commands only while that extension is advertised: every instance-level command vksim
// advertises is implemented, so only device extensions need checking), else null.
std::optional<CommandEntry> Find(const char* name) {
  if (name == nullptr) return std::nullopt;
  if (const CommandEntry* entry = FindIn(Table(), name)) return *entry;
  const UnimplementedCommand* stand_in = FindIn(UnimplementedCommands(), name);
  if (stand_in == nullptr) return std::nullopt;
  if (stand_in->extension != nullptr && !IsAdvertisedDeviceExtension(stand_in->extension)) {
    return std::nullopt;
  }
  return CommandEntry{stand_in->name, stand_in->function, stand_in->level};
}

}  // namespace

PFN_vkVoidFunction LookUpCommand(const char* name, CommandLevel level) {
  const std::optional<CommandEntry> entry = Find(name);
  if (!entry) return nullptr;
  switch (level) {
    case CommandLevel::kGlobal:
      // vkGetInstanceProcAddr itself may be queried with a null instance (Vulkan 1.2+).
      if (entry->level == kGlobal || std::strcmp(name, "vkGetInstanceProcAddr") == 0) {
        return entry->function;
      }
      return nullptr;
    case CommandLevel::kInstance:
      return entry->function;  // an instance reaches every command
    case CommandLevel::kPhysicalDevice:
      return entry->level == kPhysicalDevice ? entry->function : nullptr;
    case CommandLevel::kDevice:
      return entry->level == kDevice ? entry->function : nullptr;
  }
  return nullptr;
}

PFN_vkVoidFunction vkGetInstanceProcAddr(VkInstance instance, const char* pName) {
  return LookUpCommand(pName, instance == VK_NULL_HANDLE ? kGlobal : kInstance);
}

PFN_vkVoidFunction vkGetDeviceProcAddr(VkDevice, const char* pName) {
  return LookUpCommand(pName, kDevice);
}

}  // namespace vksim::icd

// The loader interface version vksim speaks: 5 (the loader honours the application's API
// version; physical-device commands are looked up with vk_icdGetPhysicalDeviceProcAddr).
constexpr uint32_t kVksimLoaderInterfaceVersion = 5;

extern "C" {

__attribute__((visibility("default"))) VKAPI_ATTR VkResult VKAPI_CALL
vk_icdNegotiateLoaderICDInterfaceVersion(uint32_t* pSupportedVersion) {
  if (*pSupportedVersion < kVksimLoaderInterfaceVersion) return VK_ERROR_INCOMPATIBLE_DRIVER;
  *pSupportedVersion = kVksimLoaderInterfaceVersion;
  return VK_SUCCESS;
}

__attribute__((visibility("default"))) VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL
vk_icdGetInstanceProcAddr(VkInstance instance, const char* pName) {
  return vksim::icd::vkGetInstanceProcAddr(instance, pName);
}

__attribute__((visibility("default"))) VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL
vk_icdGetPhysicalDeviceProcAddr(VkInstance, const char* pName) {
  return vksim::icd::LookUpCommand(pName, vksim::icd::CommandLevel::kPhysicalDevice);
}

}  // extern "C"
