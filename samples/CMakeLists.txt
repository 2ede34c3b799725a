# Ordinary Vulkan programs that know nothing of vksim: they link the system loader
# (libvulkan.so) and run on whichever driver VK_DRIVER_FILES names. Their shaders come from
# shaders/; the build tree's shader directory is compiled in as the default.
add_library(vksim_sample_common STATIC common/sample_app.cpp common/render_app.cpp)
target_include_directories(vksim_sample_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vksim_sample_common PUBLIC PkgConfig::VULKAN_LOADER)
target_compile_definitions(vksim_sample_common
                           PRIVATE SAMPLE_DEFAULT_SHADER_DIR="${VKSIM_SHADER_DIR}")
vksim_set_default_options(vksim_sample_common)

# One list, so that a new sample is built, run by scripts/run-samples.sh and tested by tests/e2e
# by adding it here. run-samples.sh reads the list from samples/samples.txt in the build tree.
set(VKSIM_SAMPLES vecadd saxpy matmul mandelbrot reduction subgroup_reduction prefix_sum large_grid
    texture_mips thesis_triangle textured_scene stencil_scene
    CACHE INTERNAL "Sample executables")
list(JOIN VKSIM_SAMPLES "\n" samples_lines)
file(WRITE ${CMAKE_BINARY_DIR}/samples/samples.txt "${samples_lines}\n")

foreach(sample IN LISTS VKSIM_SAMPLES)
  add_executable(${sample} ${sample}.cpp)
  target_link_libraries(${sample} PRIVATE vksim_sample_common)
  vksim_set_default_options(${sample})
  set_target_properties(${sample} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/samples)
  add_dependencies(${sample} vksim_sample_shaders)
endforeach()


# mandelbrot checks its counts exactly against the CPU, so the CPU must round every multiply
# and add separately, as the shader's `precise` operations do (whatever the default options).
set_source_files_properties(mandelbrot.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

# The thesis's mode, PTX text as shader code: vksim only, so not in VKSIM_SAMPLES (which also
# run on other drivers and under the validation layer); tests/ptx_exec runs it.
add_executable(ptx_vecadd ptx_vecadd.cpp)
target_link_libraries(ptx_vecadd PRIVATE vksim_sample_common)
vksim_set_default_options(ptx_vecadd)
set_target_properties(ptx_vecadd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/samples)
add_dependencies(ptx_vecadd vksim_cuda_ptx)
