# graphics: texel formats (the one format table), ASTC decoding, sampling, and the fixed-function
# stages of the graphics pipeline (assembly, clipping, viewport, rasterizer, interpolation, depth,
# blend, tiles). Knows nothing of vulkan/ (the ICD translates Vulkan state into plain
# structs); uses the Vulkan headers only for VkFormat numbering and the registry's format traits.
add_library(vksim_graphics STATIC
  astc_decoder.cpp
  attachments.cpp
  blend.cpp
  clipping.cpp
  depth.cpp
  draw.cpp
  format.cpp
  image_access.cpp
  interpolation.cpp
  primitive_assembly.cpp
  rasterizer.cpp
  sampling.cpp
  texel_conversion.cpp
  tiles.cpp
  triangle_setup.cpp
  vertex_input.cpp
  viewport.cpp)
vksim_expose_folder(vksim_graphics graphics)
target_include_directories(vksim_graphics PUBLIC ${VKSIM_VULKAN_INCLUDE_DIR})
# vulkan_format_traits.hpp pulls in vulkan.hpp; only its format functions are used, no dispatch.
target_compile_definitions(vksim_graphics PRIVATE VULKAN_HPP_DISPATCH_LOADER_DYNAMIC=1
                                                  VULKAN_HPP_NO_EXCEPTIONS)
target_link_libraries(vksim_graphics PUBLIC vksim_simt PRIVATE astcenc::astcenc)
vksim_set_default_options(vksim_graphics)

# The programmable stages on the stage-runner seam (shader_stages.h): a library of its own, so
# that the fixed-function library above stays free of the SPIR-V executor.
add_library(vksim_graphics_shading STATIC shader_stages.cpp)
target_link_libraries(vksim_graphics_shading PUBLIC vksim_graphics vksim_spirv_exec)
vksim_set_default_options(vksim_graphics_shading)
