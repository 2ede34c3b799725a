# Unit tests of simt/'s header-only contracts, which both executors rely on.
add_executable(vksim_simt_test lane_mask_test.cpp scalar_semantics_test.cpp)
target_link_libraries(vksim_simt_test PRIVATE vksim_simt GTest::gtest_main)
vksim_set_default_options(vksim_simt_test)
gtest_discover_tests(vksim_simt_test DISCOVERY_TIMEOUT 30)
