# Unit tests of graphics/: the spec's texel conversions, the format table, ASTC and BC decoding
# (BC against the spec's formulas and libsquish), and the
# fixed-function stages (each against an independent CPU reference).
add_executable(vksim_graphics_test
  astc_decoder_test.cpp
  attachments_test.cpp
  bc_decoder_test.cpp
  bptc_decoder_test.cpp
  clipping_test.cpp
  cube_map_test.cpp
  depth_blend_test.cpp
  draw_test.cpp
  early_tests_test.cpp
  format_test.cpp
  image_access_test.cpp
  interpolation_test.cpp
  lines_points_test.cpp
  multisample_test.cpp
  primitive_assembly_test.cpp
  rasterizer_test.cpp
  sampling_test.cpp
  shader_stages_test.cpp
  stencil_test.cpp
  texel_conversion_test.cpp
  texture_unit_test.cpp
  tiles_test.cpp
  vertex_input_test.cpp)
target_link_libraries(vksim_graphics_test PRIVATE vksim_graphics vksim_graphics_shading astcenc::astcenc
                                                  ${VKSIM_SQUISH_LIBRARY} GTest::gtest_main)
target_include_directories(vksim_graphics_test PRIVATE ${VKSIM_SQUISH_INCLUDE_DIR})
vksim_add_shaders(vksim_graphics_test_shaders OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/shaders
  SOURCES
    shaders/thesis_triangle.frag
    shaders/thesis_triangle.vert
    shaders/varyings.frag
    shaders/varyings.vert)
add_dependencies(vksim_graphics_test vksim_graphics_test_shaders)
target_compile_definitions(vksim_graphics_test PRIVATE
                           VKSIM_GRAPHICS_TEST_SHADER_DIR="${CMAKE_CURRENT_BINARY_DIR}/shaders")
vksim_set_default_options(vksim_graphics_test)
gtest_discover_tests(vksim_graphics_test DISCOVERY_TIMEOUT 30)
