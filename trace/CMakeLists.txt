# vksim_trace, the trace/ layer (above the executors, below vulkan/ and tools/): observers that
# count what a dispatch did (statistics), a timeline, an instruction trace, a write log to find
# where two runs first differ, and the reports
# (listing, JSON, HTML heat map). Used by vksim-run and by the ICD's capture mode (VKSIM_CAPTURE).
add_library(vksim_trace STATIC
  glsl_rendering.cpp
  instruction_trace.cpp
  report.cpp
  statistics.cpp
  timeline.cpp
  write_log.cpp)
vksim_expose_folder(vksim_trace trace)
target_link_libraries(vksim_trace
  PUBLIC vksim_spirv_exec vksim_ptx_exec nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::SPIRV_CROSS_C)
vksim_set_default_options(vksim_trace)
