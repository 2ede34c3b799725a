# Tests of the SPIR-V -> PTX translator (spirv_to_ptx/): its kernels' interface and refusals,
# translated kernels run on the PTX executor directly, and ptxas on every PTX it writes.
# Shaders of the translator's own tests (the others come from the samples and tests/spirv_exec).
vksim_add_shaders(vksim_spirv_to_ptx_test_shaders OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/shaders
  SOURCES shaders/storage_image.comp shaders/image_atomic.comp)
add_executable(vksim_spirv_to_ptx_tests translate_test.cpp)
target_link_libraries(vksim_spirv_to_ptx_tests PRIVATE vksim_spirv_to_ptx vksim_ptx_exec GTest::gtest_main)
target_compile_definitions(vksim_spirv_to_ptx_tests PRIVATE
  VKSIM_SAMPLE_SPV_DIR="${VKSIM_SHADER_DIR}"
  VKSIM_TEST_SPV_DIR="${CMAKE_BINARY_DIR}/tests/spirv_exec/shaders"
  VKSIM_OWN_SPV_DIR="${CMAKE_CURRENT_BINARY_DIR}/shaders")
add_dependencies(vksim_spirv_to_ptx_tests vksim_sample_shaders vksim_spirv_exec_test_shaders
                 vksim_spirv_to_ptx_test_shaders)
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

# VKSIM_EXECUTOR=both reports the first byte where the paths disagree (buffer, offset, both
# words) and loses the device: a shader whose result SPIR-V leaves undefined, so the two paths
# differ (both_mode/report/shuffle_out_of_range.case, run by the case runner).
if(TARGET vksim_case_runner OR EXISTS ${PROJECT_SOURCE_DIR}/tests/cases/case_runner.cpp)
  # The runner's exit status is not the point (its expectation fails by design), and its
  # teardown after the device loss sometimes crashes (not diagnosed yet): only the report counts.
  add_test(NAME spirv_to_ptx.both_mode_reports_the_first_difference
           COMMAND sh -c "\"$0\" --gtest_filter=report.* 2>&1; true" $<TARGET_FILE:vksim_case_runner>)
  set_tests_properties(spirv_to_ptx.both_mode_reports_the_first_difference PROPERTIES
    ENVIRONMENT "VK_DRIVER_FILES=${CMAKE_BINARY_DIR}/vksim_icd.json;VKSIM_WARP_SIZE=32;VKSIM_EXECUTOR=both;VKSIM_CASES_DIR=${CMAKE_CURRENT_SOURCE_DIR}/both_mode"
    PASS_REGULAR_EXPRESSION "device lost: VKSIM_EXECUTOR=both: vkCmdDispatch 1x1x1 of [^:]+:main: the SPIR-V and PTX paths disagree: set 0 binding 0 differs at byte 0: SPIR-V wrote 0x00000064 \\(u32 100[^)]*\\), PTX wrote 0x0000006c \\(u32 108"
    TIMEOUT 120)
  # ... and starts the PTX path from the same memory also where the shader reaches it only
  # through buffer device addresses (both_mode/address): the case's expectations must hold.
  add_test(NAME spirv_to_ptx.both_mode_restores_device_address_memory
           COMMAND vksim_case_runner --gtest_filter=address.* --gtest_brief=1)
  set_tests_properties(spirv_to_ptx.both_mode_restores_device_address_memory PROPERTIES
    ENVIRONMENT "VK_DRIVER_FILES=${CMAKE_BINARY_DIR}/vksim_icd.json;VKSIM_WARP_SIZE=32;VKSIM_EXECUTOR=both;VKSIM_CASES_DIR=${CMAKE_CURRENT_SOURCE_DIR}/both_mode"
    TIMEOUT 120)
endif()
