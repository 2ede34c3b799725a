# vksim-run: one compute shader on the SIMT machine, with buffers from files or patterns, and
# the trace library's reports. The argument parsers and the runner are a library, so the tests
# can hold malformed inputs to clear errors.
add_library(vksim_run_lib STATIC glsl_compiler.cpp ptx_path.cpp run_spec.cpp runner.cpp)
vksim_expose_folder(vksim_run_lib tools)
target_link_libraries(vksim_run_lib
  PUBLIC vksim_spirv_exec vksim_trace vksim_ptx_exec vksim_spirv_to_ptx
  PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
vksim_set_default_options(vksim_run_lib)

add_executable(vksim-run main.cpp)
target_link_libraries(vksim-run PRIVATE vksim_run_lib CLI11::CLI11)
vksim_set_default_options(vksim-run)
