// vksim-bench's rendering workloads (issue 13): the thesis's triangle, a 20,000-triangle
// depth-tested scene at 1024x1024 and a textured scene, each checked exactly against a CPU
// result (graphics_workloads.cpp says how). Their sizes are the same in full and quick runs.
#pragma once

#include <string>

#include "side_by_side/vulkan_harness.h"
#include "side_by_side/workloads.h"

namespace bench {

struct GraphicsSizes {
  uint32_t scene = 1024;       // scene_depth: image side
  uint32_t triangles = 20000;  // scene_depth and scene_textured
  uint32_t textured = 1024;    // scene_textured: image side (the texture is a quarter of it)
};

bool IsGraphicsWorkload(const std::string& name);
PreparedWorkload PrepareGraphics(Harness& harness, const std::string& name, const GraphicsSizes& sizes);

}  // namespace bench
