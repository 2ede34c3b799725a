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
