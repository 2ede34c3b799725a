// A deliberate layering violation for the layering check's own test (tests/CMakeLists.txt):
// graphics/ including a Vulkan header must make scripts/check-layering.py fail.
#pragma once
#include <vulkan/vulkan_core.h>
