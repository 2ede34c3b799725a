# Tests of the PTX executor (ptx_exec/), run directly (no Vulkan), and of the CUDA kernels'
# PTX in shaders/cuda (committed copies always; the build's own when nvcc or clang made them).
add_executable(vksim_ptx_exec_tests decode_test.cpp executor_test.cpp half_test.cpp observer_test.cpp
  parser_test.cpp scalar_rules_test.cpp texture_test.cpp)
target_link_libraries(vksim_ptx_exec_tests PRIVATE vksim_ptx_exec vksim_trace vksim_graphics GTest::gtest_main)
target_compile_definitions(vksim_ptx_exec_tests PRIVATE
  VKSIM_COMMITTED_PTX_DIR="${VKSIM_COMMITTED_PTX_DIR}" VKSIM_BUILT_PTX_DIR="${VKSIM_PTX_DIR}")
add_dependencies(vksim_ptx_exec_tests vksim_cuda_ptx)
vksim_set_default_options(vksim_ptx_exec_tests)
gtest_discover_tests(vksim_ptx_exec_tests DISCOVERY_TIMEOUT 60)

# ptxas must accept every PTX file we run: the committed ones and those the build made.
if(VKSIM_PTXAS)
  file(GLOB committed_ptx ${VKSIM_COMMITTED_PTX_DIR}/*.ptx)
  foreach(ptx IN LISTS committed_ptx VKSIM_BUILT_PTX)
    get_filename_component(name ${ptx} NAME)
    string(FIND "${ptx}" "${VKSIM_COMMITTED_PTX_DIR}" is_committed)
    if(is_committed EQUAL 0)
      set(test_name ptx_ptxas_accepts_committed_${name})
    else()
      set(test_name ptx_ptxas_accepts_built_${name})
    endif()
    add_test(NAME ${test_name} COMMAND ${VKSIM_PTXAS} --gpu-name sm_90 ${ptx} -o /dev/null)
  endforeach()
else()
  message(STATUS "ptxas not found: the PTX files are not assembled in the tests")
endif()

# The CUDA kernels' PTX and their GLSL twins' SPIR-V on the same data, through the loader: the
# two paths must agree (ptx_vs_spirv.cpp).
add_executable(vksim_ptx_vs_spirv ptx_vs_spirv.cpp)
target_link_libraries(vksim_ptx_vs_spirv PRIVATE vksim_sample_common)
target_compile_definitions(vksim_ptx_vs_spirv PRIVATE
  VKSIM_HISTOGRAM_SPV="${CMAKE_BINARY_DIR}/tests/spirv_exec/shaders/histogram.comp.spv")
add_dependencies(vksim_ptx_vs_spirv vksim_sample_shaders vksim_spirv_exec_test_shaders vksim_cuda_ptx)
vksim_set_default_options(vksim_ptx_vs_spirv)
# The matmul reference adds products one rounding at a time, like both paths in precise mode.
set_source_files_properties(ptx_vs_spirv.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

# The thesis's vector add as PTX text in a shader module, through the loader on vksim (only
# vksim runs PTX modules, so only when the e2e driver is vksim's own).
set(vksim_manifest "${CMAKE_BINARY_DIR}/vksim_icd.json")
if(NOT VKSIM_E2E_DRIVER OR VKSIM_E2E_DRIVER STREQUAL vksim_manifest)
  add_test(NAME e2e.ptx_vecadd COMMAND $<TARGET_FILE:ptx_vecadd>)
  add_test(NAME e2e.ptx_matches_spirv COMMAND $<TARGET_FILE:vksim_ptx_vs_spirv>)
  set_tests_properties(e2e.ptx_vecadd e2e.ptx_matches_spirv PROPERTIES
    ENVIRONMENT "VK_DRIVER_FILES=${vksim_manifest}" TIMEOUT 300 LABELS e2e)
endif()
