# Compiles GLSL sources to SPIR-V with glslang at build time and checks each module with spirv-val.
#   vksim_add_shaders(<target> OUTPUT_DIR <dir> [TARGET_ENV <env>] SOURCES <file.comp>...)
# Each <name>.<stage> becomes <dir>/<name>.<stage>.spv; <target> depends on all of them.
# Sources ending in .spvasm are SPIR-V assembly, assembled with spirv-as (<name>.spvasm.spv);
# they are not validated, so tests can hold modules the validator rejects on purpose.
# TARGET_ENV (default vulkan1.3, i.e. SPIR-V 1.6) is glslang's and spirv-val's --target-env.
# Programs that ask for an older Vulkan version need an older one: SPIR-V 1.6 from glslang uses
# LocalSizeId, which the validation layer rejects unless maintenance4 is enabled.
function(vksim_add_shaders target)
  cmake_parse_arguments(ARG "" "OUTPUT_DIR;TARGET_ENV" "SOURCES" ${ARGN})
  if(NOT ARG_TARGET_ENV)
    set(ARG_TARGET_ENV vulkan1.3)
  endif()
  set(outputs)
  foreach(src IN LISTS ARG_SOURCES)
    get_filename_component(abs ${src} ABSOLUTE)
    get_filename_component(name ${src} NAME)
    set(out ${ARG_OUTPUT_DIR}/${name}.spv)
    if(name MATCHES "\\.spvasm$")
      add_custom_command(
        OUTPUT ${out}
        COMMAND ${CMAKE_COMMAND} -E make_directory ${ARG_OUTPUT_DIR}
        COMMAND ${SPIRV_AS} --target-env ${ARG_TARGET_ENV} -o ${out} ${abs}
        DEPENDS ${abs}
        COMMENT "spirv-as ${name}"
        VERBATIM)
      list(APPEND outputs ${out})
      continue()
    endif()
    add_custom_command(
      OUTPUT ${out}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${ARG_OUTPUT_DIR}
      COMMAND ${GLSLANG_VALIDATOR} --quiet --target-env ${ARG_TARGET_ENV} -g -o ${out} ${abs}
      COMMAND ${SPIRV_VAL} --target-env ${ARG_TARGET_ENV} ${out}
      DEPENDS ${abs}
      COMMENT "glslang ${name}"
      VERBATIM)
    list(APPEND outputs ${out})
  endforeach()
  add_custom_target(${target} ALL DEPENDS ${outputs})
endfunction()
