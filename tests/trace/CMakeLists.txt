# Tests of the trace layer (trace/) and the observer events it consumes: statistics with
# hand-computed answers, source lines from OpLine and NonSemantic.Shader.DebugInfo.100, exact
# event sequences, the reports.
vksim_add_shaders(vksim_trace_test_shaders OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/shaders
  SOURCES
    shaders/bank_conflicts.comp
    shaders/contended_atomic.comp
    shaders/divergent_loop.comp
    shaders/half_branch.comp
    shaders/shared_atomic.comp
    shaders/store_lane.comp
    shaders/strided.comp
    shaders/switch4.comp)
# The same branch without debug information (no -g) and with NonSemantic.Shader.DebugInfo.100
# (-gVS), for the source-line tests.
set(nodebug ${CMAKE_CURRENT_BINARY_DIR}/shaders/half_branch_nodebug.comp.spv)
set(debuginfo ${CMAKE_CURRENT_BINARY_DIR}/shaders/half_branch_debuginfo.comp.spv)
add_custom_command(
  OUTPUT ${nodebug} ${debuginfo}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/shaders
  COMMAND ${GLSLANG_VALIDATOR} --quiet --target-env vulkan1.3 -o ${nodebug} ${CMAKE_CURRENT_SOURCE_DIR}/shaders/half_branch.comp
  COMMAND ${SPIRV_VAL} --target-env vulkan1.3 ${nodebug}
  COMMAND ${GLSLANG_VALIDATOR} --quiet --target-env vulkan1.3 -gVS -o ${debuginfo} ${CMAKE_CURRENT_SOURCE_DIR}/shaders/half_branch.comp
  COMMAND ${SPIRV_VAL} --target-env vulkan1.3 ${debuginfo}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/half_branch.comp
  COMMENT "glslang half_branch.comp without -g and with -gVS"
  VERBATIM)
add_custom_target(vksim_trace_test_debug_variants ALL DEPENDS ${nodebug} ${debuginfo})

add_executable(vksim_trace_tests observer_events_test.cpp report_test.cpp source_lines_test.cpp statistics_test.cpp
  write_log_test.cpp)
target_link_libraries(vksim_trace_tests PRIVATE vksim_trace GTest::gtest_main)
target_compile_definitions(vksim_trace_tests PRIVATE VKSIM_TRACE_TEST_SHADER_DIR="${CMAKE_CURRENT_BINARY_DIR}/shaders")
add_dependencies(vksim_trace_tests vksim_trace_test_shaders vksim_trace_test_debug_variants)
vksim_set_default_options(vksim_trace_tests)
gtest_discover_tests(vksim_trace_tests DISCOVERY_TIMEOUT 60)
