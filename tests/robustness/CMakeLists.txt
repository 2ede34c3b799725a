# Robustness tests (issue 7): determinism across machine shapes, guard checks around
# out-of-bounds shaders, device loss without lost data or hung waits, resource limits, a soak
# under load, and the fuzzers' regression inputs. FINDINGS.md lists what these found.
#   vksim_robustness_exec_test  executor API, no Vulkan: determinism, watchdog, fuzz regressions
#   vksim_robustness_icd_test   through the loader: guards, device loss, limits
#   vksim_robustness_soak_test  through the loader: threads, pipelines, ~a million dispatches
include(GoogleTest)

vksim_add_shaders(vksim_robustness_shaders OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/shaders
                  SOURCES shaders/oob_write.comp shaders/spin.comp shaders/add_constant.comp
                          shaders/barrier_spin.comp shaders/divergent_barrier.comp
                          shaders/spin_wide.comp)
# The executor tests reuse the interpreter tests' shaders (built by tests/spirv_exec).
set(exec_shader_dir ${CMAKE_BINARY_DIR}/tests/spirv_exec/shaders)

add_executable(vksim_robustness_exec_test determinism_test.cpp fuzz_regression_test.cpp watchdog_test.cpp
                                          draw_fuzz_test.cpp
                                          ${PROJECT_SOURCE_DIR}/fuzz/fuzz_inputs.cpp
                                          ${PROJECT_SOURCE_DIR}/fuzz/draw_inputs.cpp
                                          ${PROJECT_SOURCE_DIR}/fuzz/image_inputs.cpp)
target_link_libraries(vksim_robustness_exec_test PRIVATE vksim_vulkan GTest::gtest_main)
target_compile_definitions(vksim_robustness_exec_test PRIVATE
  VKSIM_ROBUSTNESS_EXEC_SHADER_DIR="${exec_shader_dir}"
  VKSIM_ROBUSTNESS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  VKSIM_ROBUSTNESS_SHADER_DIR="${CMAKE_CURRENT_BINARY_DIR}/shaders")
add_dependencies(vksim_robustness_exec_test vksim_spirv_exec_test_shaders vksim_robustness_shaders)
vksim_set_default_options(vksim_robustness_exec_test)
gtest_discover_tests(vksim_robustness_exec_test TEST_PREFIX "robustness." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS robustness TIMEOUT 300)

foreach(name icd soak)
  set(target vksim_robustness_${name}_test)
  if(name STREQUAL "icd")
    add_executable(${target} guard_test.cpp)
  else()
    add_executable(${target} soak_test.cpp)
  endif()
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/vulkan)
  target_link_libraries(${target} PRIVATE PkgConfig::VULKAN_LOADER GTest::gtest_main Threads::Threads)
  target_compile_definitions(${target} PRIVATE
    VKSIM_ICD_MANIFEST="${VKSIM_ICD_MANIFEST}"
    VKSIM_ROBUSTNESS_SHADER_DIR="${CMAKE_CURRENT_BINARY_DIR}/shaders")
  add_dependencies(${target} vksim_icd vksim_robustness_shaders)
  vksim_set_default_options(${target})
endforeach()
# A small watchdog budget keeps the device-loss tests short (smaller still under TSan, which
# runs the interpreter ~20x slower: run-sanitizers.sh tsan sets it).
set(VKSIM_ROBUSTNESS_BUDGET 50000000 CACHE STRING
    "VKSIM_INSTRUCTION_BUDGET of the device-loss tests")
gtest_discover_tests(vksim_robustness_icd_test TEST_PREFIX "robustness."
                     PROPERTIES LABELS robustness TIMEOUT 120
                                ENVIRONMENT "VKSIM_INSTRUCTION_BUDGET=${VKSIM_ROBUSTNESS_BUDGET}")
gtest_discover_tests(vksim_robustness_icd_test TEST_PREFIX "robustness_validation."
                     PROPERTIES LABELS robustness TIMEOUT 120
                                ENVIRONMENT "VKSIM_INSTRUCTION_BUDGET=${VKSIM_ROBUSTNESS_BUDGET};VKSIM_TEST_VALIDATION=1")
add_test(NAME robustness.soak COMMAND vksim_robustness_soak_test)
set_tests_properties(robustness.soak PROPERTIES LABELS "robustness;soak" TIMEOUT 600)
