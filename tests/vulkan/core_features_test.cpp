// vksim reports apiVersion 1.3, so every feature Vulkan 1.0-1.3 makes mandatory must be true
// (issue 10, item 4). The list comes from the Khronos profiles file (generated into
// mandatory_features.h by generate_mandatory_features.py); the test reads the driver's
// VkPhysicalDeviceFeatures and Vulkan11/12/13Features through the loader and fails on any
// mandatory one that is false, except those on the allow-list below, each waiting for the
// work named next to it. Remove an entry when that work lands: the test then holds the line.
#include <set>
#include <string>

#include "loader_fixture.h"
#include "mandatory_features.h"

namespace vksim::test {
namespace {

// Mandatory features vksim does not have yet, and what brings them.
const std::set<std::string> kNotYet = {
    // Graphics completeness (issue 14): rendering into several views at once.
    "multiview",
};

class CoreFeatures : public LoaderTest {};

TEST_F(CoreFeatures, EveryMandatoryFeatureOfTheReportedVersionIsSupported) {
  VkPhysicalDeviceProperties properties;
  vkGetPhysicalDeviceProperties(physical_, &properties);
  ASSERT_GE(properties.apiVersion, VK_API_VERSION_1_3) << "the list below is the 1.3 one";
  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &f13};
  VkPhysicalDeviceVulkan11Features f11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES, &f12};
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f11};
  vkGetPhysicalDeviceFeatures2(physical_, &features);
  auto base = [&](const std::string& structure) -> const unsigned char* {
    if (structure == "VkPhysicalDeviceFeatures") {
      return reinterpret_cast<const unsigned char*>(&features.features);
    }
    if (structure == "VkPhysicalDeviceVulkan11Features") return reinterpret_cast<const unsigned char*>(&f11);
    if (structure == "VkPhysicalDeviceVulkan12Features") return reinterpret_cast<const unsigned char*>(&f12);
    if (structure == "VkPhysicalDeviceVulkan13Features") return reinterpret_cast<const unsigned char*>(&f13);
    return nullptr;
  };
  int checked = 0;
  for (const MandatoryFeature& feature : kMandatoryFeatures) {
    const unsigned char* structure = base(feature.structure);
    ASSERT_NE(structure, nullptr) << feature.structure;
    VkBool32 value;
    std::memcpy(&value, structure + feature.offset, sizeof(value));
    ++checked;
    if (kNotYet.count(feature.member) != 0) {
      // An allow-listed feature that is now supported: time to take it off the list.
      EXPECT_FALSE(value) << feature.member << " is supported now: remove it from kNotYet";
      continue;
    }
    EXPECT_TRUE(value) << "Vulkan " << feature.version << " makes " << feature.structure
                       << "::" << feature.member << " mandatory";
  }
  EXPECT_GE(checked, 20);
}

}  // namespace
}  // namespace vksim::test
