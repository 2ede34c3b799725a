# GLSL sources of the samples, compiled to ${CMAKE_BINARY_DIR}/shaders/<name>.comp.spv at build
# time (each module also passes spirv-val). Samples find them there through a path compiled in
# (VKSIM_SHADER_DIR below), which their --shader-dir option or SAMPLE_SHADER_DIR overrides.
set(VKSIM_SHADER_DIR ${CMAKE_BINARY_DIR}/shaders CACHE INTERNAL "Where compiled sample shaders go")

# The samples ask for Vulkan 1.1, like most applications in the wild, so they ship SPIR-V 1.3.
vksim_add_shaders(vksim_sample_shaders
  OUTPUT_DIR ${VKSIM_SHADER_DIR}
  TARGET_ENV vulkan1.1
  SOURCES vecadd.comp saxpy.comp matmul.comp mandelbrot.comp reduction.comp
          subgroup_reduction.comp scan_blocks.comp add_offsets.comp large_grid.comp
          texture_mips.comp thesis_triangle.vert thesis_triangle.frag
          textured_scene.vert textured_scene.frag stencil_scene.vert stencil_scene_color.vert stencil_scene_color.frag
          stencil_scene_textured.frag)

# CUDA kernels of the PTX path, to PTX by nvcc and clang when they are installed.
add_subdirectory(cuda)
