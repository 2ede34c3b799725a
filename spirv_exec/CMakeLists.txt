# spirv_exec: SPIR-V module -> Program; SPIR-V instruction semantics on the simt machine.

# Instruction tables generated at build time from SPIRV-Headers' grammar files.
set(VKSIM_GRAMMAR_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated/spirv_exec)
add_custom_command(
  OUTPUT ${VKSIM_GRAMMAR_OUT}/grammar_tables.h ${VKSIM_GRAMMAR_OUT}/grammar_tables.cpp
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/grammar/generate_grammar_tables.py
          --core ${VKSIM_SPIRV_GRAMMAR_DIR}/spirv.core.grammar.json
          --glsl ${VKSIM_SPIRV_GRAMMAR_DIR}/extinst.glsl.std.450.grammar.json
          --out-dir ${VKSIM_GRAMMAR_OUT}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/grammar/generate_grammar_tables.py
          ${VKSIM_SPIRV_GRAMMAR_DIR}/spirv.core.grammar.json
          ${VKSIM_SPIRV_GRAMMAR_DIR}/extinst.glsl.std.450.grammar.json
  COMMENT "Generating SPIR-V grammar tables"
  VERBATIM)

add_library(vksim_spirv_exec STATIC
  ${VKSIM_GRAMMAR_OUT}/grammar_tables.cpp
  compute_runner.cpp
  fragment_traits.cpp
  introspection.cpp
  module.cpp
  module_validation.cpp
  optimizer_guards.cpp
  program.cpp
  program_builder.cpp
  program_builder_registers.cpp
  select_arithmetic.cpp
  select_atomic.cpp
  select_composite.cpp
  select_fragment.cpp
  select_glsl450.cpp
  select_image.cpp
  select_integer_dot.cpp
  select_memory.cpp
  select_subgroup.cpp
  source_lines.cpp
  spec_constants.cpp
  stage_runner.cpp
  types.cpp)
vksim_expose_folder(vksim_spirv_exec spirv_exec)
target_include_directories(vksim_spirv_exec PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(vksim_spirv_exec PUBLIC vksim_simt PRIVATE SPIRV-Tools-opt SPIRV-Tools-static)
vksim_set_default_options(vksim_spirv_exec)
# Results must not depend on the compiler fusing multiplies and adds.
target_compile_options(vksim_spirv_exec PRIVATE -ffp-contract=off)
# Handlers are loops over lanes whose result may share a register slot with an operand: -O2's
# "very cheap" vectorizer cost model refuses the run-time overlap check such a loop needs and
# leaves it scalar (the all-lanes-active path of every elementwise operation, simt/warp.h).
# The dynamic model (-O3's) vectorizes them; it changes no result (no reassociation).
target_compile_options(vksim_spirv_exec PRIVATE -fvect-cost-model=dynamic)
