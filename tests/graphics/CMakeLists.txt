# Unit tests of graphics/: the spec's texel conversions, the format table, ASTC decoding, and the
# fixed-function stages (each against an independent CPU reference).
add_executable(vksim_graphics_test
  astc_decoder_test.cpp
  attachments_test.cpp
  clipping_test.cpp
  depth_blend_test.cpp
  draw_test.cpp
  format_test.cpp
  image_access_test.cpp
  interpolation_test.cpp
  primitive_assembly_test.cpp
  rasterizer_test.cpp
  sampling_test.cpp
  texel_conversion_test.cpp
  tiles_test.cpp)
target_link_libraries(vksim_graphics_test PRIVATE vksim_graphics astcenc::astcenc GTest::gtest_main)
vksim_set_default_options(vksim_graphics_test)
gtest_discover_tests(vksim_graphics_test DISCOVERY_TIMEOUT 30)
