# vksim-accuracy-bench (issue 6, item 3): run time against error of math-heavy fp32 workloads on
# vksim's two precision modes and lavapipe, each driver in a child process. It reuses
# side_by_side's child-process runner and Vulkan harness by compiling their sources (they are
# not a library yet), and links only the system Vulkan loader, like vksim-bench.
set(VKSIM_ACC_BENCH_SHADER_DIR ${CMAKE_CURRENT_BINARY_DIR}/shaders)
vksim_add_shaders(vksim_accuracy_bench_shaders
  OUTPUT_DIR ${VKSIM_ACC_BENCH_SHADER_DIR}
  TARGET_ENV vulkan1.1
  SOURCES
    shaders/nbody.comp
    shaders/blackscholes.comp
    shaders/dot.comp
    shaders/fft2d.comp
    shaders/jacobi.comp)

add_executable(vksim-accuracy-bench
  main.cpp
  workloads.cpp
  ../side_by_side/child_process.cpp
  ../side_by_side/vulkan_harness.cpp)
target_include_directories(vksim-accuracy-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(vksim-accuracy-bench PRIVATE PkgConfig::VULKAN_LOADER Threads::Threads)
target_compile_definitions(vksim-accuracy-bench PRIVATE
  VKSIM_ACC_BENCH_SHADER_DIR="${VKSIM_ACC_BENCH_SHADER_DIR}"
  VKSIM_ACC_BENCH_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  VKSIM_ACC_BENCH_VKSIM_MANIFEST="${VKSIM_ICD_MANIFEST}")
vksim_set_default_options(vksim-accuracy-bench)
# The long double references must not be contracted either (they are the exact side).
target_compile_options(vksim-accuracy-bench PRIVATE -ffp-contract=off)
add_dependencies(vksim-accuracy-bench vksim_accuracy_bench_shaders)

# Regenerates docs/accuracy-vs-time.md and its plot (a few minutes; needs the vksim ICD built).
add_custom_target(vksim_accuracy_vs_time
  COMMAND vksim-accuracy-bench --markdown ${PROJECT_SOURCE_DIR}/docs/accuracy-vs-time.md
          --svg ${PROJECT_SOURCE_DIR}/docs/accuracy-vs-time.svg
  DEPENDS vksim-accuracy-bench
  COMMENT "vksim-accuracy-bench: docs/accuracy-vs-time.md" VERBATIM)
