# Compiles GLSL sources to SPIR-V with glslang at build time and checks each module with spirv-val.
#   vksim_add_shaders(<target> OUTPUT_DIR <dir> SOURCES <file.comp>...)
# Each <name>.<stage> becomes <dir>/<name>.<stage>.spv; <target> depends on all of them.
function(vksim_add_shaders target)
  cmake_parse_arguments(ARG "" "OUTPUT_DIR" "SOURCES" ${ARGN})
  set(outputs)
  foreach(src IN LISTS ARG_SOURCES)
    get_filename_component(abs ${src} ABSOLUTE)
    get_filename_component(name ${src} NAME)
    set(out ${ARG_OUTPUT_DIR}/${name}.spv)
    add_custom_command(
      OUTPUT ${out}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${ARG_OUTPUT_DIR}
      COMMAND ${GLSLANG_VALIDATOR} --quiet --target-env vulkan1.3 -g -o ${out} ${abs}
      COMMAND ${SPIRV_VAL} --target-env vulkan1.3 ${out}
      DEPENDS ${abs}
      COMMENT "glslang ${name}"
      VERBATIM)
    list(APPEND outputs ${out})
  endforeach()
  add_custom_target(${target} ALL DEPENDS ${outputs})
endfunction()
