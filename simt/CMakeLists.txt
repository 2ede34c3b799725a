# simt: the machine both executors run on. Knows nothing of SPIR-V, PTX or Vulkan.
add_library(vksim_simt STATIC
  control_flow.cpp
  fault.cpp
  grid_scheduler.cpp
  machine_config.cpp
  register_allocation.cpp
  observer.cpp
  scalar_semantics.cpp
  workgroup_runner.cpp)
vksim_expose_folder(vksim_simt simt)
target_link_libraries(vksim_simt PUBLIC TBB::tbb Threads::Threads)
vksim_set_default_options(vksim_simt)
# Results must not depend on the compiler fusing multiplies and adds.
target_compile_options(vksim_simt PRIVATE -ffp-contract=off)
# Handlers are loops over lanes whose result may share a register slot with an operand: -O2's
# "very cheap" vectorizer cost model refuses the run-time overlap check such a loop needs and
# leaves it scalar (the all-lanes-active path of every elementwise operation, simt/warp.h).
# The dynamic model (-O3's) vectorizes them; it changes no result (no reassociation).
target_compile_options(vksim_simt PRIVATE -fvect-cost-model=dynamic)
