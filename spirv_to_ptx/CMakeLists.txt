# spirv_to_ptx: the SPIR-V -> PTX translator (issue 15, item 4). A sibling of ptx_exec/ rather
# than a part of it: it reads SPIR-V (SPIRV-Tools' parser, SPIRV-Cross' reflection) and writes
# PTX text, so the PTX executor keeps depending on simt/ alone and never links a SPIR-V reader,
# and the translator depends on neither executor (docs/ptx.md).
add_library(vksim_spirv_to_ptx STATIC
  spirv_module.cpp
  translate.cpp
  translate_alu.cpp
  translate_f16.cpp
  translate_glsl.cpp
  translate_image.cpp
  translate_pointers.cpp
  translate_sync.cpp)
target_include_directories(vksim_spirv_to_ptx PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vksim_spirv_to_ptx PRIVATE SPIRV-Tools-static ${VKSIM_SPIRV_CROSS_CORE})
vksim_set_default_options(vksim_spirv_to_ptx)

# spirv-to-ptx IN.spv ENTRY [OUT.ptx]: the translator on the command line (for reading its PTX,
# and for tests/ptx_exec/run_on_nvidia.sh).
add_executable(vksim-spirv-to-ptx main.cpp)
target_link_libraries(vksim-spirv-to-ptx PRIVATE vksim_spirv_to_ptx)
vksim_set_default_options(vksim-spirv-to-ptx)
