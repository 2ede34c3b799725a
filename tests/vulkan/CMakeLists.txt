# Tests of the ICD (vulkan/). Three executables:
#   vksim_vulkan_unit_test     internals: handles, proc tables, descriptors, caches, queries,
#                              the VkFormat <-> graphics format table
#   vksim_vulkan_loader_test   through the real loader, no shader execution needed;
#                              core_features_test.cpp: the mandatory Vulkan 1.0-1.3 features
#   vksim_vulkan_compute_test  through the loader, dispatching shaders (needs spirv_exec);
#                              compute_features_test.cpp: device addresses, descriptor indexing;
#                              client_features_test.cpp: what real clients asked for (issue 10)
#                              bindless_test.cpp: runtime descriptor arrays, non-uniform indices
#   vksim_vulkan_memory_model_test  acquire/release and barriers between workgroups
# The loader tests also run with VK_LAYER_KHRONOS_validation, which must stay silent.
include(GoogleTest)

add_executable(vksim_vulkan_unit_test handle_test.cpp descriptor_test.cpp format_map_test.cpp
                                      transfer_checks_test.cpp)
target_link_libraries(vksim_vulkan_unit_test PRIVATE vksim_vulkan GTest::gtest_main)
# format_map_test compares with vulkan_format_traits.hpp, which pulls in vulkan.hpp (no dispatch).
target_compile_definitions(vksim_vulkan_unit_test PRIVATE VULKAN_HPP_DISPATCH_LOADER_DYNAMIC=1
                                                          VULKAN_HPP_NO_EXCEPTIONS)
target_compile_definitions(vksim_vulkan_unit_test PRIVATE
                           VKSIM_CORE_COMMAND_LIST="${VKSIM_CORE_COMMAND_LIST}")
add_dependencies(vksim_vulkan_unit_test vksim_core_command_list)
vksim_set_default_options(vksim_vulkan_unit_test)
gtest_discover_tests(vksim_vulkan_unit_test TEST_PREFIX "vulkan_unit.")

vksim_add_shaders(vksim_vulkan_test_shaders OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/shaders
                  SOURCES shaders/add.comp shaders/scale.comp shaders/spin.comp shaders/bda.comp
                          shaders/indexed.comp shaders/stress.comp
                          shaders/subgroup_uniform_control_flow.comp shaders/inline_uniform.comp
                          shaders/broadcast_dynamic.comp shaders/message_passing_vmm.comp
                          shaders/message_passing_glsl450.comp shaders/spin_lock_vmm.comp
                          shaders/spin_lock_glsl450.comp shaders/bindless.comp shaders/image_ops.comp
                          shaders/graphics_color.vert shaders/graphics_color.frag
                          shaders/image_cube.comp shaders/image_bc.comp shaders/image_bptc.comp
                          shaders/image_depth_compare.comp shaders/bindless_images.comp
                          shaders/storage_roundtrip_float.comp shaders/storage_roundtrip_uint.comp
                          shaders/storage_roundtrip_sint.comp shaders/graphics_counter.frag
                          shaders/graphics_counter_early.frag shaders/graphics_discard.frag
                          shaders/graphics_frag_depth.frag shaders/graphics_private_stores.frag
                          shaders/graphics_point.vert shaders/graphics_point_coord.frag
                          shaders/graphics_sample_id.frag shaders/graphics_sample_mask_in.frag
                          shaders/graphics_sample_mask_out.frag shaders/graphics_subpass_read.frag
                          shaders/graphics_subpass_read_ms.frag shaders/graphics_dual_source.frag)

# The features Vulkan 1.0-1.3 make mandatory, from the Khronos profiles file (core_features_test).
set(mandatory_features ${CMAKE_CURRENT_BINARY_DIR}/generated/mandatory_features.h)
add_custom_command(
  OUTPUT ${mandatory_features}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/generate_mandatory_features.py
          --profiles ${VKSIM_VULKAN_PROFILES} --out ${mandatory_features}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/generate_mandatory_features.py ${VKSIM_VULKAN_PROFILES}
  COMMENT "Generating the list of mandatory Vulkan features"
  VERBATIM)

# combined_program: the issue-4 "done when" program; stress: threads submitting thousands of
# small dispatches; image: image, view and sampler objects, format queries, refusals by rule;
# memory_model: acquire/release and barriers between workgroups on threads; graphics: render
# passes, dynamic rendering, pipelines, draws (graphics_test.cpp).
foreach(name loader compute combined_program stress image memory_model graphics)
  set(target vksim_vulkan_${name}_test)
  add_executable(${target} ${name}_test.cpp)
  if(name STREQUAL "compute")
    target_sources(${target} PRIVATE compute_features_test.cpp client_features_test.cpp bindless_test.cpp
                                     bindless_images_test.cpp storage_formats_test.cpp
                                     image_shader_test.cpp image_cube_test.cpp image_bc_test.cpp
                                     image_depth_compare_test.cpp)
  endif()
  if(name STREQUAL "graphics")
    target_sources(${target} PRIVATE graphics_state_test.cpp graphics_raster_test.cpp graphics_subpass_test.cpp
                                     graphics_blend_test.cpp)
  endif()
  if(name STREQUAL "loader")
    target_sources(${target} PRIVATE core_features_test.cpp ${mandatory_features})
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
  endif()
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE PkgConfig::VULKAN_LOADER GTest::gtest_main
                                          ${CMAKE_DL_LIBS} Threads::Threads)
  target_compile_definitions(${target} PRIVATE
    VKSIM_ICD_MANIFEST="${VKSIM_ICD_MANIFEST}"
    VKSIM_ICD_LIBRARY="$<TARGET_FILE:vksim_icd>"
    VKSIM_TEST_SHADER_DIR="${CMAKE_CURRENT_BINARY_DIR}/shaders")
  add_dependencies(${target} vksim_icd vksim_vulkan_test_shaders)
  vksim_set_default_options(${target})
  # The watchdog budget keeps the runaway-shader test short; XDG_RUNTIME_DIR quiets loader WSI.
  set(env "VKSIM_INSTRUCTION_BUDGET=50000000")
  if(name STREQUAL "memory_model")
    # Workgroups on four host threads, so they overlap even on two cores.
    set(env "VKSIM_INSTRUCTION_BUDGET=1000000000;VKSIM_THREADS=4")
  endif()
  gtest_discover_tests(${target} TEST_PREFIX "vulkan_${name}." PROPERTIES ENVIRONMENT "${env}")
  gtest_discover_tests(${target} TEST_PREFIX "vulkan_${name}_validation."
                       PROPERTIES ENVIRONMENT "${env};VKSIM_TEST_VALIDATION=1")
endforeach()
# Images on the PTX path (issue 15): the image tests whose shaders the translator takes run with
# VKSIM_EXECUTOR=both, so every dispatch also runs as PTX (tex, tld4, suld, sust) from the same
# memory and any byte that differs loses the device: BC textures fetched and filtered, cube and
# cube-array sampling and gathers, an Rgba8 storage cube.
gtest_discover_tests(vksim_vulkan_compute_test TEST_PREFIX "vulkan_compute_both."
                     TEST_FILTER "Formats/ImageBcTest.*:ImageCubeTest.*"
                     PROPERTIES ENVIRONMENT "VKSIM_INSTRUCTION_BUDGET=50000000;VKSIM_EXECUTOR=both;VKSIM_PTX_DUMP_DIR=${VKSIM_PTX_DUMP_DIR}")
