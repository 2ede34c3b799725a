# Tests of vksim-run (tools/run): malformed inputs give clear errors, and a run gives the
# buffers and reports it should.
add_executable(vksim_run_tests run_test.cpp)
target_link_libraries(vksim_run_tests PRIVATE vksim_run_lib GTest::gtest_main)
target_compile_definitions(vksim_run_tests PRIVATE VKSIM_TRACE_TEST_SHADER_DIR="${CMAKE_BINARY_DIR}/tests/trace/shaders")
add_dependencies(vksim_run_tests vksim_trace_test_shaders)
vksim_set_default_options(vksim_run_tests)
gtest_discover_tests(vksim_run_tests DISCOVERY_TIMEOUT 60)

# The samples' shaders through vksim-run, against numbers worked out by hand.
add_executable(vksim_run_sample_tests sample_expectations_test.cpp)
target_link_libraries(vksim_run_sample_tests PRIVATE vksim_run_lib GTest::gtest_main)
target_compile_definitions(vksim_run_sample_tests PRIVATE VKSIM_SAMPLE_SHADER_DIR="${VKSIM_SHADER_DIR}")
add_dependencies(vksim_run_sample_tests vksim_sample_shaders)
vksim_set_default_options(vksim_run_sample_tests)
gtest_discover_tests(vksim_run_sample_tests DISCOVERY_TIMEOUT 60)

# The command line itself: a malformed argument stops vksim-run with a message and status 1.
add_test(NAME vksim_run.cli.rejects_zero_groups
         COMMAND vksim-run ${VKSIM_SHADER_DIR}/vecadd.comp.spv --groups 4,0)
set_tests_properties(vksim_run.cli.rejects_zero_groups PROPERTIES WILL_FAIL TRUE)
add_test(NAME vksim_run.cli.names_the_bad_size
         COMMAND vksim-run ${VKSIM_SHADER_DIR}/vecadd.comp.spv --groups 4,0)
set_tests_properties(vksim_run.cli.names_the_bad_size PROPERTIES
                     PASS_REGULAR_EXPRESSION "vksim-run: --groups '4,0': sizes are positive integers")
