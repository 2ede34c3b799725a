# Tests of the SPIR-V -> PTX translator (spirv_to_ptx/): its kernels' interface and refusals,
# translated kernels run on the PTX executor directly, and ptxas on every PTX it writes.
add_executable(vksim_spirv_to_ptx_tests translate_test.cpp)
target_link_libraries(vksim_spirv_to_ptx_tests PRIVATE vksim_spirv_to_ptx vksim_ptx_exec GTest::gtest_main)
target_compile_definitions(vksim_spirv_to_ptx_tests PRIVATE
  VKSIM_SAMPLE_SPV_DIR="${VKSIM_SHADER_DIR}"
  VKSIM_TEST_SPV_DIR="${CMAKE_BINARY_DIR}/tests/spirv_exec/shaders")
add_dependencies(vksim_spirv_to_ptx_tests vksim_sample_shaders vksim_spirv_exec_test_shaders)
vksim_set_default_options(vksim_spirv_to_ptx_tests)
gtest_discover_tests(vksim_spirv_to_ptx_tests DISCOVERY_TIMEOUT 60)

# ptxas must accept every kernel the translator writes: those of the samples' and tests'
# shaders here, and those the ICD translated while the dual-path suite ran (VKSIM_PTX_DUMP_DIR,
# filled by the cases.*.ptx and e2e.sample.*.both tests, which this one runs after).
set(VKSIM_PTX_DUMP_DIR ${CMAKE_BINARY_DIR}/tests/spirv_to_ptx/translated CACHE INTERNAL "")
file(MAKE_DIRECTORY ${VKSIM_PTX_DUMP_DIR})
if(VKSIM_PTXAS)
  set(check ${CMAKE_CURRENT_SOURCE_DIR}/ptxas_check.sh)
  add_test(NAME spirv_to_ptx.ptxas_accepts_shaders
           COMMAND ${check} $<TARGET_FILE:vksim-spirv-to-ptx> ${VKSIM_PTXAS}
                   ${CMAKE_CURRENT_BINARY_DIR}/shaders ${VKSIM_SHADER_DIR}
                   ${CMAKE_BINARY_DIR}/tests/spirv_exec/shaders)
  set_tests_properties(spirv_to_ptx.ptxas_accepts_shaders PROPERTIES TIMEOUT 900)
  set(VKSIM_PTXAS_CHECK ${check} CACHE INTERNAL "")
else()
  message(STATUS "ptxas not found: the translator's PTX is not assembled in the tests")
endif()
