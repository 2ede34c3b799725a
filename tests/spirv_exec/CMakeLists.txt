# Tests of the SPIR-V executor, run directly (no Vulkan).
vksim_add_shaders(vksim_spirv_exec_test_shaders OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/shaders
  SOURCES
    shaders/builtins_3d.comp
    shaders/device_address.comp
    shaders/divergent_loops.comp
    shaders/endless_loop.comp
    shaders/histogram.comp
    shaders/sparse_sample.comp
    shaders/float_image_atomic.comp
    shaders/long_fixed_arrays.comp
    shaders/math_mix.comp
    shaders/out_of_bounds.comp
    shaders/pointer_param_layouts.spvasm
    shaders/recursion.spvasm
    shaders/shared_reduction.comp
    shaders/subgroup_ops.comp
    shaders/whole_long_array_copy.comp
    shaders/stage_vertex.vert)
# OpKill (not OpTerminateInvocation) comes from SPIR-V before 1.6.
vksim_add_shaders(vksim_spirv_exec_test_shaders_vk11 OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/shaders
  TARGET_ENV vulkan1.1
  SOURCES
    shaders/stage_fragment.frag)

add_executable(vksim_spirv_exec_tests interpreter_test.cpp decoder_test.cpp observer_test.cpp register_file_test.cpp
  stage_runner_test.cpp fragment_traits_test.cpp)
# interpreter_test also runs its shaders on the PTX path (tests/support/ptx_shader_run.h).
target_link_libraries(vksim_spirv_exec_tests PRIVATE vksim_spirv_exec vksim_spirv_to_ptx vksim_ptx_exec GTest::gtest_main)
target_compile_definitions(vksim_spirv_exec_tests PRIVATE VKSIM_TEST_SHADER_DIR="${CMAKE_CURRENT_BINARY_DIR}/shaders"
  VKSIM_SAMPLE_SHADER_DIR="${VKSIM_SHADER_DIR}" VKSIM_BENCH_SHADER_DIR="${CMAKE_BINARY_DIR}/bench/shaders"
  VKSIM_VULKAN_TEST_SHADER_DIR="${CMAKE_BINARY_DIR}/tests/vulkan/shaders")
# register_file_test reads every shader the repository compiles (the benchmarks' when built).
add_dependencies(vksim_spirv_exec_tests vksim_spirv_exec_test_shaders vksim_spirv_exec_test_shaders_vk11
  vksim_sample_shaders vksim_vulkan_test_shaders)
if(VKSIM_BUILD_BENCH)
  add_dependencies(vksim_spirv_exec_tests vksim_bench_shaders)
endif()
vksim_set_default_options(vksim_spirv_exec_tests)
include(GoogleTest)
gtest_discover_tests(vksim_spirv_exec_tests DISCOVERY_TIMEOUT 60)
