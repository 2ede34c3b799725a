# graphics: texel formats (the one format table), ASTC and BC1-BC7 decoding, sampling, and the fixed-function
# stages of the graphics pipeline (assembly, clipping, viewport, rasterizer, interpolation, depth,
# blend, tiles). Knows nothing of Vulkan (the ICD translates Vulkan state into plain
# structs, and VkFormat into graphics::FormatId: vulkan/format_map.h); the registry's format
# traits come from format_traits.inc, generated from vk.xml by generate_format_traits.py.
add_library(vksim_graphics STATIC
  astc_decoder.cpp
  attachments.cpp
  bc_decoder.cpp
  bptc_decoder.cpp
  blend.cpp
  clipping.cpp
  cube_map.cpp
  depth.cpp
  depth_bias.cpp
  draw.cpp
  format.cpp
  fragment_tests.cpp
  hierarchical_depth.cpp
  image_access.cpp
  interpolation.cpp
  lines.cpp
  logic_op.cpp
  multisample.cpp
  points.cpp
  primitive_assembly.cpp
  rasterizer.cpp
  sampling.cpp
  stencil.cpp
  texel_conversion.cpp
  texture_unit.cpp
  tiles.cpp
  triangle_setup.cpp
  vertex_input.cpp
  viewport.cpp)
vksim_expose_folder(vksim_graphics graphics)
target_link_libraries(vksim_graphics PUBLIC vksim_simt PRIVATE astcenc::astcenc)
vksim_set_default_options(vksim_graphics)
# Interpolation writes out which products are fused (std::fma) so that one point and a quad's
# vectorized four give the same bits; contraction by the compiler would make that depend on
# how it unrolls the loops (interpolation.cpp).
set_source_files_properties(interpolation.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

# The programmable stages on the stage-runner seam (shader_stages.h): a library of its own, so
# that the fixed-function library above stays free of the SPIR-V executor.
add_library(vksim_graphics_shading STATIC shader_stages.cpp)
target_link_libraries(vksim_graphics_shading PUBLIC vksim_graphics vksim_spirv_exec)
vksim_set_default_options(vksim_graphics_shading)
