# vulkan: the ICD. API objects, command recording and replay, queues.
#
# vksim_vulkan is an object library holding the whole driver, so unit tests can link the
# internals; vksim_icd is the shared library the Vulkan loader opens. Only the three vk_icd*
# symbols are exported (hidden visibility plus the version script vksim_icd.map).
# Stand-ins for the core commands vksim does not implement, generated from the Khronos registry
# (libvulkan-dev's vk.xml); core_commands.txt lists every Vulkan 1.0-1.3 command for the tests.
set(VKSIM_VULKAN_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(VKSIM_CORE_COMMAND_LIST ${VKSIM_VULKAN_GENERATED}/core_commands.txt CACHE INTERNAL
    "Every Vulkan 1.0-1.3 command, one per line")
add_custom_command(
  OUTPUT ${VKSIM_VULKAN_GENERATED}/unimplemented_commands.cpp ${VKSIM_CORE_COMMAND_LIST}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${VKSIM_VULKAN_GENERATED}
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/generate_unimplemented_commands.py
          --registry ${VKSIM_VULKAN_REGISTRY}
          --out ${VKSIM_VULKAN_GENERATED}/unimplemented_commands.cpp
          --names ${VKSIM_CORE_COMMAND_LIST}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/generate_unimplemented_commands.py ${VKSIM_VULKAN_REGISTRY}
  COMMENT "Generating stand-ins for unimplemented Vulkan commands"
  VERBATIM)
add_custom_target(vksim_core_command_list DEPENDS ${VKSIM_CORE_COMMAND_LIST})

add_library(vksim_vulkan OBJECT
  ${VKSIM_VULKAN_GENERATED}/unimplemented_commands.cpp
  buffer.cpp
  buffer_view.cpp
  capture.cpp
  command_buffer.cpp
  commands.cpp
  debug.cpp
  descriptor.cpp
  device.cpp
  draw_commands.cpp
  draw_recording.cpp
  dual_path.cpp
  entry_points.cpp
  format_map.cpp
  format_properties.cpp
  graphics_pipeline.cpp
  image.cpp
  instance.cpp
  memory.cpp
  object.cpp
  physical_device.cpp
  pipeline.cpp
  ptx_pipeline.cpp
  query.cpp
  queue.cpp
  render_pass.cpp
  sampler.cpp
  shader_module.cpp
  stats.cpp
  sync.cpp
  transfer_commands.cpp
  unimplemented.cpp)
vksim_expose_folder(vksim_vulkan vulkan)
target_include_directories(vksim_vulkan PUBLIC ${VKSIM_VULKAN_INCLUDE_DIR})
target_compile_definitions(vksim_vulkan PUBLIC VK_NO_PROTOTYPES)
target_link_libraries(vksim_vulkan PUBLIC vksim_graphics_shading vksim_graphics vksim_trace vksim_spirv_exec vksim_ptx_exec vksim_spirv_to_ptx vksim_simt
                      Threads::Threads)
vksim_set_default_options(vksim_vulkan)

add_library(vksim_icd SHARED)
target_link_libraries(vksim_icd PRIVATE vksim_vulkan)
vksim_set_default_options(vksim_icd)
set(VKSIM_ICD_MAP ${CMAKE_CURRENT_SOURCE_DIR}/vksim_icd.map)
# -z nodelete: the loader dlcloses the ICD at vkDestroyInstance, but oneTBB's worker threads
# outlive it and may still be running (or parked in) code of ours; unmapping it would crash them.
target_link_options(vksim_icd PRIVATE -Wl,--version-script=${VKSIM_ICD_MAP} -Wl,--no-undefined
                    -Wl,-Bsymbolic -Wl,-z,nodelete)
set_target_properties(vksim_icd PROPERTIES LINK_DEPENDS ${VKSIM_ICD_MAP}
                                           LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# Manifests (loader "ICD manifest file format" 1.0.0). library_path is relative to the manifest:
# the build-tree one sits at the top of the build directory, the installed one in
# share/vulkan/icd.d, each pointing at the library where that layout puts it.
set(VKSIM_ICD_API_VERSION "1.3.239")
function(vksim_write_icd_manifest output library_path)
  file(WRITE ${output}
    "{\n"
    "    \"file_format_version\": \"1.0.0\",\n"
    "    \"ICD\": {\n"
    "        \"library_path\": \"${library_path}\",\n"
    "        \"api_version\": \"${VKSIM_ICD_API_VERSION}\"\n"
    "    }\n"
    "}\n")
endfunction()
file(RELATIVE_PATH VKSIM_BUILD_LIB_REL ${CMAKE_BINARY_DIR}
     ${CMAKE_CURRENT_BINARY_DIR}/libvksim_icd.so)
vksim_write_icd_manifest(${CMAKE_BINARY_DIR}/vksim_icd.json "./${VKSIM_BUILD_LIB_REL}")
set(VKSIM_ICD_MANIFEST ${CMAKE_BINARY_DIR}/vksim_icd.json CACHE INTERNAL
    "The build-tree ICD manifest (VK_DRIVER_FILES)")

# For the install layout: a path from <prefix>/share/vulkan/icd.d to <prefix>/<libdir>.
file(RELATIVE_PATH VKSIM_INSTALL_LIB_REL /prefix/${CMAKE_INSTALL_DATADIR}/vulkan/icd.d
     /prefix/${CMAKE_INSTALL_LIBDIR}/libvksim_icd.so)
vksim_write_icd_manifest(${CMAKE_CURRENT_BINARY_DIR}/install/vksim_icd.json
                         "${VKSIM_INSTALL_LIB_REL}")
install(TARGETS vksim_icd LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/install/vksim_icd.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/vulkan/icd.d)
