# End-to-end tests: whole programs through the system Vulkan loader, with VK_DRIVER_FILES naming
# the driver under test. That is vksim's manifest by default; point VKSIM_E2E_DRIVER at another
# driver's manifest (e.g. Mesa's lavapipe) to check the tests themselves, and set
# VKSIM_E2E_DEVICE_NAME to a regex matching that driver's device name. For example:
#   -DVKSIM_E2E_DRIVER=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json -DVKSIM_E2E_DEVICE_NAME=llvmpipe
# (invalid_module only passes on a driver that validates SPIR-V and prefixes its messages with
# VKSIM_E2E_MESSAGE_PREFIX: lavapipe accepts corrupt modules, so it fails there by design.)
set(VKSIM_E2E_DRIVER "${CMAKE_BINARY_DIR}/vksim_icd.json" CACHE FILEPATH
    "ICD manifest the end-to-end tests load through VK_DRIVER_FILES")
set(VKSIM_E2E_DEVICE_NAME "vksim" CACHE STRING
    "Regex the device name reported by the e2e driver must match")
set(VKSIM_E2E_MESSAGE_PREFIX "vksim:" CACHE STRING
    "Prefix of the driver's diagnostics on stderr (checked by e2e.invalid_module)")

# Every e2e test: the driver under test and nothing else, and a time limit so that a hung
# simulation fails the test instead of the CI job.
set(e2e_environment "VK_DRIVER_FILES=${VKSIM_E2E_DRIVER}")
function(vksim_e2e_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "COMMAND;ENVIRONMENT" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_test(NAME ${name} COMMAND ${ARG_COMMAND})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${e2e_environment};${ARG_ENVIRONMENT}"
                                          TIMEOUT ${ARG_TIMEOUT} LABELS e2e)
endfunction()

# The samples as a user runs them, then under the validation layer (any warning or error fails
# the run), then on machine shapes other than the default (VKSIM_* is ignored by other drivers).
# e2e_args_<sample> is what the plain run passes: nothing (the full size of README command (a))
# unless that takes vksim well over ten seconds. e2e_small_args_<sample> is the size for the
# other runs: small enough for the validation layer, 4-lane warps and one host thread, yet not a
# multiple of the workgroup or tile size, and (prefix_sum) still three levels deep.
set(e2e_args_matmul --size 512)  # 1024 takes ~15 s on vksim
set(e2e_small_args_matmul --size 100)
set(e2e_small_args_mandelbrot --size 200)
set(e2e_small_args_reduction --size 300001)
set(e2e_small_args_subgroup_reduction --size 300001)
set(e2e_small_args_prefix_sum --size 1100001)
set(e2e_small_args_large_grid --size 16)  # still 65,535 workgroups along each axis
foreach(sample IN LISTS VKSIM_SAMPLES)
  set(args ${e2e_args_${sample}})
  set(small ${e2e_small_args_${sample}})
  vksim_e2e_test(e2e.sample.${sample} COMMAND $<TARGET_FILE:${sample}> ${args})
  vksim_e2e_test(e2e.sample.${sample}.validation COMMAND $<TARGET_FILE:${sample}> --validate
                                                         ${small})
  vksim_e2e_test(e2e.sample.${sample}.warp4 COMMAND $<TARGET_FILE:${sample}> ${small}
                 ENVIRONMENT VKSIM_WARP_SIZE=4)
  vksim_e2e_test(e2e.sample.${sample}.warp64_one_thread COMMAND $<TARGET_FILE:${sample}> ${small}
                 ENVIRONMENT VKSIM_WARP_SIZE=64 VKSIM_THREADS=1)
endforeach()
# The dual-path suite (issue 15): every sample's dispatches run on both paths, SPIR-V and
# SPIR-V -> PTX -> the PTX executor, which must leave every buffer byte for byte the same
# (VKSIM_EXECUTOR=both loses the device at the first difference). Only vksim has the PTX path.
if(VKSIM_E2E_DRIVER STREQUAL "${CMAKE_BINARY_DIR}/vksim_icd.json")
  foreach(sample IN LISTS VKSIM_SAMPLES)
    vksim_e2e_test(e2e.sample.${sample}.both COMMAND $<TARGET_FILE:${sample}> ${e2e_small_args_${sample}}
                   ENVIRONMENT VKSIM_EXECUTOR=both VKSIM_PTX_DUMP_DIR=${VKSIM_PTX_DUMP_DIR})
    set_property(GLOBAL APPEND PROPERTY VKSIM_DUAL_PATH_TESTS e2e.sample.${sample}.both)
  endforeach()
endif()

# vulkaninfo lists the device, and its full report has no error lines.
set(check_vulkaninfo ${CMAKE_CURRENT_SOURCE_DIR}/check_vulkaninfo.cmake)
vksim_e2e_test(e2e.vulkaninfo.summary_lists_device
               COMMAND ${CMAKE_COMMAND} -DVULKANINFO=${VULKANINFO} -DMODE=summary
                       -DDEVICE_NAME=${VKSIM_E2E_DEVICE_NAME}
                       -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR} -P ${check_vulkaninfo})
vksim_e2e_test(e2e.vulkaninfo.full_report_has_no_errors
               COMMAND ${CMAKE_COMMAND} -DVULKANINFO=${VULKANINFO} -DMODE=full
                       -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR} -P ${check_vulkaninfo})

# Corrupt SPIR-V is rejected at vkCreateShaderModule with a failing VkResult and a message.
add_executable(vksim_e2e_invalid_module invalid_module.cpp)
target_link_libraries(vksim_e2e_invalid_module PRIVATE vksim_sample_common)
vksim_set_default_options(vksim_e2e_invalid_module)
add_dependencies(vksim_e2e_invalid_module vksim_sample_shaders)
vksim_e2e_test(e2e.invalid_module_is_rejected
               COMMAND $<TARGET_FILE:vksim_e2e_invalid_module>
                       ${VKSIM_SHADER_DIR}/vecadd.comp.spv ${VKSIM_E2E_MESSAGE_PREFIX})

# Someone else's compute program, with its SPIR-V embedded the way many applications ship it
# (glslangValidator --vn), built for Vulkan 1.0 / SPIR-V 1.0 and checked with spirv-val first.
set(foreign_spv ${CMAKE_CURRENT_BINARY_DIR}/foreign_compute.comp.spv)
set(foreign_header ${CMAKE_CURRENT_BINARY_DIR}/foreign_compute_spv.h)
add_custom_command(
  OUTPUT ${foreign_header}
  COMMAND ${GLSLANG_VALIDATOR} --quiet --target-env vulkan1.0 -o ${foreign_spv}
          ${CMAKE_CURRENT_SOURCE_DIR}/foreign_compute.comp
  COMMAND ${SPIRV_VAL} --target-env vulkan1.0 ${foreign_spv}
  COMMAND ${GLSLANG_VALIDATOR} --quiet --target-env vulkan1.0 --vn kForeignComputeSpv
          -o ${foreign_header} ${CMAKE_CURRENT_SOURCE_DIR}/foreign_compute.comp
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/foreign_compute.comp
  COMMENT "glslang foreign_compute.comp (embedded SPIR-V)"
  VERBATIM)
add_executable(vksim_e2e_foreign_compute foreign_compute.cpp ${foreign_header})
target_include_directories(vksim_e2e_foreign_compute PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(vksim_e2e_foreign_compute PRIVATE PkgConfig::VULKAN_LOADER)
vksim_set_default_options(vksim_e2e_foreign_compute)
vksim_e2e_test(e2e.foreign_compute COMMAND $<TARGET_FILE:vksim_e2e_foreign_compute>)
# Three instances one after another: the loader unloads the driver after each vkDestroyInstance
# and loads it again, so worker threads or globals that outlive the library show up here.
vksim_e2e_test(e2e.foreign_compute.reload
               COMMAND $<TARGET_FILE:vksim_e2e_foreign_compute> --instances 3)
# The same program under the validation layer, enabled from outside as a user would: the layer
# logs to stdout when the application installs no messenger.
vksim_e2e_test(e2e.foreign_compute.validation COMMAND $<TARGET_FILE:vksim_e2e_foreign_compute>
               ENVIRONMENT VK_INSTANCE_LAYERS=VK_LAYER_KHRONOS_validation)
set_tests_properties(e2e.foreign_compute.validation PROPERTIES
                     FAIL_REGULAR_EXPRESSION "Validation (Error|Warning|Performance Warning)")

# Someone else's headless rendering program (render pass, vertex and index buffers, depth buffer,
# copy of the image to a buffer), SPIR-V embedded for Vulkan 1.0; also under the validation layer.
set(headless_headers)
foreach(stage vert frag)
  set(spv ${CMAKE_CURRENT_BINARY_DIR}/headless_render.${stage}.spv)
  set(header ${CMAKE_CURRENT_BINARY_DIR}/headless_render_${stage}_spv.h)
  string(SUBSTRING ${stage} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${stage} 1 -1 rest)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${GLSLANG_VALIDATOR} --quiet --target-env vulkan1.0 -o ${spv}
            ${CMAKE_CURRENT_SOURCE_DIR}/headless_render.${stage}
    COMMAND ${SPIRV_VAL} --target-env vulkan1.0 ${spv}
    COMMAND ${GLSLANG_VALIDATOR} --quiet --target-env vulkan1.0 --vn kHeadlessRender${first}${rest}Spv
            -o ${header} ${CMAKE_CURRENT_SOURCE_DIR}/headless_render.${stage}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/headless_render.${stage}
    COMMENT "glslang headless_render.${stage} (embedded SPIR-V)"
    VERBATIM)
  list(APPEND headless_headers ${header})
endforeach()
add_executable(vksim_e2e_headless_render headless_render.cpp ${headless_headers})
target_include_directories(vksim_e2e_headless_render PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(vksim_e2e_headless_render PRIVATE PkgConfig::VULKAN_LOADER)
vksim_set_default_options(vksim_e2e_headless_render)
vksim_e2e_test(e2e.headless_render COMMAND $<TARGET_FILE:vksim_e2e_headless_render>)
vksim_e2e_test(e2e.headless_render.validation COMMAND $<TARGET_FILE:vksim_e2e_headless_render>
               ENVIRONMENT VK_INSTANCE_LAYERS=VK_LAYER_KHRONOS_validation)
set_tests_properties(e2e.headless_render.validation PROPERTIES
                     FAIL_REGULAR_EXPRESSION "Validation (Error|Warning|Performance Warning)")

# Buffer blocks declared as fixed arrays of more than 2^20 elements (a 16 MiB storage block):
# pipeline creation accepts them and the shader reaches both ends of the range; also under the
# validation layer.
vksim_add_shaders(vksim_e2e_shaders OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/shaders TARGET_ENV vulkan1.1
  SOURCES large_fixed_arrays.comp)
add_executable(vksim_e2e_large_fixed_arrays large_fixed_arrays.cpp)
target_link_libraries(vksim_e2e_large_fixed_arrays PRIVATE vksim_sample_common)
vksim_set_default_options(vksim_e2e_large_fixed_arrays)
add_dependencies(vksim_e2e_large_fixed_arrays vksim_e2e_shaders)
vksim_e2e_test(e2e.large_fixed_arrays
               COMMAND $<TARGET_FILE:vksim_e2e_large_fixed_arrays>
                       --shader-dir ${CMAKE_CURRENT_BINARY_DIR}/shaders)
vksim_e2e_test(e2e.large_fixed_arrays.validation
               COMMAND $<TARGET_FILE:vksim_e2e_large_fixed_arrays> --validate
                       --shader-dir ${CMAKE_CURRENT_BINARY_DIR}/shaders)

# Real clients (issue 10): ordinary programs through the loader that check what outside
# applications and test harnesses ran into. Each needs a driver that reports through the debug
# messenger with ids starting "vksim" (they fail on other drivers by design).
function(vksim_client_program name)
  add_executable(vksim_e2e_${name} ${name}.cpp)
  target_link_libraries(vksim_e2e_${name} PRIVATE PkgConfig::VULKAN_LOADER)
  vksim_set_default_options(vksim_e2e_${name})
endfunction()
# Every core command resolves and is callable; unimplemented ones fail with
# VK_ERROR_FEATURE_NOT_PRESENT and a message (item 6).
vksim_client_program(unimplemented_commands)
add_dependencies(vksim_e2e_unimplemented_commands vksim_core_command_list)
vksim_e2e_test(e2e.client.unimplemented_commands
               COMMAND $<TARGET_FILE:vksim_e2e_unimplemented_commands> ${VKSIM_CORE_COMMAND_LIST})
vksim_e2e_test(e2e.client.unimplemented_commands.validation
               COMMAND $<TARGET_FILE:vksim_e2e_unimplemented_commands> ${VKSIM_CORE_COMMAND_LIST}
                       --validate)
# Invalid queue requests fail at vkCreateDevice (item 11).
vksim_client_program(queue_requests)
vksim_e2e_test(e2e.client.queue_requests COMMAND $<TARGET_FILE:vksim_e2e_queue_requests>)
# A newer compiler's debug words do not make a valid module fail; an invalid one still fails
# (item 3). The kernel is compiled with glslang -g (OpSource) and -gV (NonSemantic.Shader.DebugInfo.100).
set(newer_compiler_spv ${CMAKE_CURRENT_BINARY_DIR}/newer_compiler-g.spv
                       ${CMAKE_CURRENT_BINARY_DIR}/newer_compiler-gV.spv)
add_custom_command(
  OUTPUT ${newer_compiler_spv}
  COMMAND ${GLSLANG_VALIDATOR} --quiet --target-env vulkan1.3 -g
          -o ${CMAKE_CURRENT_BINARY_DIR}/newer_compiler-g.spv
          ${CMAKE_CURRENT_SOURCE_DIR}/newer_compiler.comp
  COMMAND ${GLSLANG_VALIDATOR} --quiet --target-env vulkan1.3 -gV
          -o ${CMAKE_CURRENT_BINARY_DIR}/newer_compiler-gV.spv
          ${CMAKE_CURRENT_SOURCE_DIR}/newer_compiler.comp
  COMMAND ${SPIRV_VAL} --target-env vulkan1.3 ${CMAKE_CURRENT_BINARY_DIR}/newer_compiler-g.spv
  COMMAND ${SPIRV_VAL} --target-env vulkan1.3 ${CMAKE_CURRENT_BINARY_DIR}/newer_compiler-gV.spv
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/newer_compiler.comp
  COMMENT "glslang -g / -gV newer_compiler.comp"
  VERBATIM)
add_custom_target(vksim_e2e_newer_compiler_spv DEPENDS ${newer_compiler_spv})
add_executable(vksim_e2e_newer_compiler_module newer_compiler_module.cpp)
target_link_libraries(vksim_e2e_newer_compiler_module PRIVATE vksim_sample_common)
vksim_set_default_options(vksim_e2e_newer_compiler_module)
add_dependencies(vksim_e2e_newer_compiler_module vksim_e2e_newer_compiler_spv)
vksim_e2e_test(e2e.client.newer_compiler_module
               COMMAND $<TARGET_FILE:vksim_e2e_newer_compiler_module> ${newer_compiler_spv})

# Image transfers on the driver under test: every advertised transfer format round-trips
# through upload, copy and download; blits and clears against CPU references; an honest linear
# layout. Also under the validation layer, which must stay silent.
add_executable(vksim_e2e_image_transfers image_transfers.cpp)
target_link_libraries(vksim_e2e_image_transfers PRIVATE vksim_sample_common)
vksim_set_default_options(vksim_e2e_image_transfers)
vksim_e2e_test(e2e.image_transfers COMMAND $<TARGET_FILE:vksim_e2e_image_transfers>)
vksim_e2e_test(e2e.image_transfers.validation COMMAND $<TARGET_FILE:vksim_e2e_image_transfers>
                                                       --validate)

# Capture mode (VKSIM_CAPTURE, docs/trace.md) on unmodified samples under the validation layer:
# the same printed results as without it, and statistics with the GLSL source lines.
set(check_capture ${CMAKE_CURRENT_SOURCE_DIR}/check_capture.cmake)
if(VKSIM_E2E_DRIVER STREQUAL "${CMAKE_BINARY_DIR}/vksim_icd.json")
  vksim_e2e_test(e2e.capture.reduction
                 COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:reduction> "-DARGS=--validate;--size;300001"
                         -DCAPTURE_DIR=${CMAKE_CURRENT_BINARY_DIR}/capture_reduction
                         -DCAPTURE=dispatch=0,outputs=listing+json+html+timeline+trace
                         "-DEXPECT=\"barrier_arrivals\": [1-9];\"source\": \" *barrier\\(\\);"
                         -P ${check_capture})
  vksim_e2e_test(e2e.capture.matmul
                 COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:matmul> "-DARGS=--validate;--size;64"
                         -DCAPTURE_DIR=${CMAKE_CURRENT_BINARY_DIR}/capture_matmul -DCAPTURE=pipeline=main
                         "-DEXPECT=\"warp_width\": 32;\"simd_efficiency\": 1.0"
                         -P ${check_capture}
                 TIMEOUT 900)  # 45 s of CPU: 203 s on a machine with load 10, over the default 300
  # A draw's vertex and fragment shaders (the thesis's triangle): statistics of each stage.
  vksim_e2e_test(e2e.capture.triangle_draw
                 COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:thesis_triangle> "-DARGS=--validate"
                         -DCAPTURE_DIR=${CMAKE_CURRENT_BINARY_DIR}/capture_triangle -DCAPTURE=draw=0
                         "-DSTEMS=draw-0.vertex;draw-0.fragment"
                         "-DEXPECT=\"warp_instructions\": [1-9];\"warp_width\": 32;draw 0 of the process"
                         -P ${check_capture})
  # On the PTX path: the thesis's PTX module (not under the validation layer, which knows only
  # SPIR-V modules), and a SPIR-V sample translated (VKSIM_EXECUTOR=ptx); figures by PTX line.
  vksim_e2e_test(e2e.capture.ptx_module
                 COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:ptx_vecadd> "-DARGS="
                         -DCAPTURE_DIR=${CMAKE_CURRENT_BINARY_DIR}/capture_ptx_module -DCAPTURE=outputs=listing+json+html+trace
                         "-DEXPECT=\"source\": \"[^\"]*ld\\.global;\"executions\": [1-9]"
                         -P ${check_capture})
  vksim_e2e_test(e2e.capture.reduction_on_ptx
                 COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:reduction> "-DARGS=--validate;--size;300001"
                         -DCAPTURE_DIR=${CMAKE_CURRENT_BINARY_DIR}/capture_reduction_ptx -DCAPTURE=dispatch=0 -DEXECUTOR=ptx
                         "-DEXPECT=\"barrier_arrivals\": [1-9];\"source\": \"[^\"]*bar(rier)?\\.sync"
                         -P ${check_capture})
endif()
