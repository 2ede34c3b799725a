# Unit tests of simt/: its header-only contracts, which both executors rely on, and the toy
# executor that runs on the machine alone (it links vksim_simt and nothing of SPIR-V).
add_executable(vksim_simt_test lane_mask_test.cpp op_table_test.cpp register_allocation_test.cpp scalar_semantics_test.cpp
  toy_executor_test.cpp)
target_link_libraries(vksim_simt_test PRIVATE vksim_simt GTest::gtest_main)
vksim_set_default_options(vksim_simt_test)
gtest_discover_tests(vksim_simt_test DISCOVERY_TIMEOUT 30)
