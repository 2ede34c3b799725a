# Unit tests of graphics/: the spec's texel conversions, the format table, ASTC decoding.
add_executable(vksim_graphics_test
  astc_decoder_test.cpp
  format_test.cpp
  image_access_test.cpp
  sampling_test.cpp
  texel_conversion_test.cpp)
target_link_libraries(vksim_graphics_test PRIVATE vksim_graphics astcenc::astcenc GTest::gtest_main)
vksim_set_default_options(vksim_graphics_test)
gtest_discover_tests(vksim_graphics_test DISCOVERY_TIMEOUT 30)
