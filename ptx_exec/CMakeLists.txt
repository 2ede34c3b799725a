# ptx_exec: PTX text -> syntax tree -> Program; PTX instruction semantics on the simt machine.
# Depends only on simt/ (docs/architecture.md).
add_library(vksim_ptx_exec STATIC
  decode.cpp
  handlers.cpp
  handlers_f16.cpp
  handlers_texture.cpp
  instruction.cpp
  lexer.cpp
  parser.cpp
  program.cpp)
vksim_expose_folder(vksim_ptx_exec ptx_exec)
target_link_libraries(vksim_ptx_exec PUBLIC vksim_simt)
vksim_set_default_options(vksim_ptx_exec)
# Results must not depend on the compiler fusing multiplies and adds.
target_compile_options(vksim_ptx_exec PRIVATE -ffp-contract=off)
