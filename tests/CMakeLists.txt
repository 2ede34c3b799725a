# The test suite. Folders mirror the sources; each is one set of ctest tests:
#   simt/        unit tests of the simt machine's contracts (lane masks, scalar semantics)
#   graphics/    texel conversions, the format table, ASTC decoding, fixed-function stages
#   spirv_exec/  decoder and instruction semantics            (when that folder exists)
#   ptx_exec/    PTX parser, decoder and semantics; ptxas on the CUDA kernels' PTX
#   spirv_to_ptx/ the SPIR-V -> PTX translator; ptxas on every kernel it writes
#   vulkan/      the ICD's handle plumbing                    (when that folder exists)
#   cases/       data-driven shader cases                     (when that folder exists)
#   e2e/         whole programs through the system Vulkan loader
# Folders written by other engineers are added only once they exist, so the suite configures
# at every step of the project's growth.
# Tests, benchmarks and fuzz targets sit above every layer and share helpers by their
# repository paths (tests/support/..., fuzz/...).
include_directories(${PROJECT_SOURCE_DIR})
include(GoogleTest)

add_subdirectory(simt)
add_subdirectory(graphics)

# The layering check (docs/architecture.md, "Layers"): no include points up the layer list.
# Its own test runs it on a tree with a deliberate upward include, which must fail.
add_test(NAME layering COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-layering.py ${PROJECT_SOURCE_DIR})
add_test(NAME layering.detects_upward_include
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-layering.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/layering/upward_include)
set_tests_properties(layering.detects_upward_include PROPERTIES
                     PASS_REGULAR_EXPRESSION "simt/upward.h:4: simt/ includes \"spirv_exec/program.h\" from a layer above it")
add_test(NAME layering.detects_unlisted_folder
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-layering.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/layering/unlisted_folder)
set_tests_properties(layering.detects_unlisted_folder PROPERTIES
                     PASS_REGULAR_EXPRESSION "newlib/: a library folder missing from LAYERS")
add_test(NAME layering.detects_vulkan_in_graphics
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-layering.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/layering/graphics_uses_vulkan)
set_tests_properties(layering.detects_vulkan_in_graphics PROPERTIES
                     PASS_REGULAR_EXPRESSION "graphics/uses_vulkan.h:4: graphics/ includes vulkan/vulkan_core.h, which it must not know")
foreach(folder IN ITEMS spirv_exec ptx_exec spirv_to_ptx vulkan cases robustness trace tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()
add_subdirectory(e2e)

# After the dual-path suite (cases.*.ptx, e2e.sample.*.both) has run, ptxas must accept every
# kernel the ICD translated for it (tests/spirv_to_ptx/ptxas_check.sh).
get_property(dual_path_tests GLOBAL PROPERTY VKSIM_DUAL_PATH_TESTS)
if(VKSIM_PTXAS AND dual_path_tests)
  add_test(NAME spirv_to_ptx.ptxas_accepts_dual_path_suite
           COMMAND ${VKSIM_PTXAS_CHECK} $<TARGET_FILE:vksim-spirv-to-ptx> ${VKSIM_PTXAS}
                   ${CMAKE_CURRENT_BINARY_DIR}/spirv_to_ptx/suite ${VKSIM_PTX_DUMP_DIR})
  set_tests_properties(spirv_to_ptx.ptxas_accepts_dual_path_suite PROPERTIES
                       TIMEOUT 1800 DEPENDS "${dual_path_tests}")
endif()
add_subdirectory(accuracy)  # TEMPORARY (accuracy engineer): the lead wires this
