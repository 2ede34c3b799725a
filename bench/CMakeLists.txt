# Benchmarks. vksim-bench (side_by_side/) runs Vulkan compute workloads on vksim and on lavapipe
# in one run, each in its own child process selected by VK_DRIVER_FILES, and prints the table that
# docs/performance.md records (issue 5). It is an ordinary Vulkan program: it links the system
# loader and nothing of vksim's. micro/ (Google Benchmark of the interpreter's hot paths) has its
# own CMakeLists.txt.
# Tests, benchmarks and fuzz targets sit above every layer and share helpers by their
# repository paths (tests/support/..., fuzz/...).
include_directories(${PROJECT_SOURCE_DIR})
find_package(CLI11 CONFIG QUIET)
if(NOT CLI11_FOUND)
  find_path(VKSIM_CLI11_INCLUDE_DIR CLI/CLI.hpp)
  vksim_require(VKSIM_CLI11_INCLUDE_DIR libcli11-dev "CLI11 (command-line parsing)")
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  target_include_directories(CLI11::CLI11 INTERFACE ${VKSIM_CLI11_INCLUDE_DIR})
endif()

# SPIR-V 1.3 (Vulkan 1.1) for subgroup arithmetic; both drivers accept it.
set(VKSIM_BENCH_SHADER_DIR ${CMAKE_CURRENT_BINARY_DIR}/shaders)
vksim_add_shaders(vksim_bench_shaders
  OUTPUT_DIR ${VKSIM_BENCH_SHADER_DIR}
  TARGET_ENV vulkan1.1
  SOURCES
    shaders/vector_add.comp
    shaders/saxpy.comp
    shaders/matmul_tiled.comp
    shaders/mandelbrot.comp
    shaders/reduce_shared.comp
    shaders/reduce_subgroup.comp
    shaders/scan_block.comp
    shaders/scan_add_offsets.comp
    shaders/bench_scene.vert
    shaders/bench_scene.frag
    shaders/bench_textured.frag
    ${PROJECT_SOURCE_DIR}/shaders/thesis_triangle.vert
    ${PROJECT_SOURCE_DIR}/shaders/thesis_triangle.frag
    shaders/large_grid.comp
    accuracy/shaders/nbody.comp
    accuracy/shaders/blackscholes.comp
    accuracy/shaders/dot.comp
    accuracy/shaders/fft2d.comp
    accuracy/shaders/jacobi.comp)

add_executable(vksim-bench
  side_by_side/main.cpp
  side_by_side/child_process.cpp
  side_by_side/graphics_workloads.cpp
  side_by_side/host_stream.cpp
  side_by_side/report.cpp
  side_by_side/vulkan_harness.cpp
  side_by_side/workloads.cpp
  accuracy/workloads.cpp)
target_include_directories(vksim-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vksim-bench PRIVATE PkgConfig::VULKAN_LOADER CLI11::CLI11 Threads::Threads)
# The build tree's shaders and vksim manifest are the defaults; --shader-dir and --driver
# override them.
target_compile_definitions(vksim-bench PRIVATE
  VKSIM_BENCH_SHADER_DIR="${VKSIM_BENCH_SHADER_DIR}"
  VKSIM_BENCH_VKSIM_MANIFEST="${VKSIM_ICD_MANIFEST}")
vksim_set_default_options(vksim-bench)
# The CPU references round every multiply and add separately, as the `precise` shaders do; GCC
# would otherwise fuse them into FMAs in C++ wherever the target has FMA (-march=native).
target_compile_options(vksim-bench PRIVATE -ffp-contract=off)
add_dependencies(vksim-bench vksim_bench_shaders)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/micro/CMakeLists.txt)
  add_subdirectory(micro)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/accuracy/CMakeLists.txt)
  add_subdirectory(accuracy)
endif()
