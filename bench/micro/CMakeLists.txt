# Microbenchmarks of the interpreter's hot paths (Google Benchmark), on the executor directly.
vksim_add_shaders(vksim_micro_bench_shaders OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/shaders
  SOURCES
    shaders/mandelbrot.comp
    shaders/matmul_tiled.comp
    shaders/reduce_subgroup.comp
    shaders/saxpy.comp
    shaders/vecadd.comp)
add_executable(vksim-micro-bench interpreter_bench.cpp)
target_link_libraries(vksim-micro-bench PRIVATE vksim_spirv_exec benchmark::benchmark)
target_compile_definitions(vksim-micro-bench PRIVATE VKSIM_BENCH_SHADER_DIR="${CMAKE_CURRENT_BINARY_DIR}/shaders")
add_dependencies(vksim-micro-bench vksim_micro_bench_shaders)
vksim_set_default_options(vksim-micro-bench)

# The cost of observing: each workload unobserved and with trace statistics, side by side.
add_executable(vksim-trace-bench trace_bench.cpp)
target_link_libraries(vksim-trace-bench PRIVATE vksim_trace benchmark::benchmark)
target_compile_definitions(vksim-trace-bench PRIVATE VKSIM_BENCH_SHADER_DIR="${CMAKE_CURRENT_BINARY_DIR}/shaders")
add_dependencies(vksim-trace-bench vksim_micro_bench_shaders)
vksim_set_default_options(vksim-trace-bench)

# Dynamic instruction pairs of vksim-bench's compute workloads (superinstruction candidates).
add_executable(vksim-pair-count pair_count.cpp)
target_link_libraries(vksim-pair-count PRIVATE vksim_spirv_exec)
target_compile_definitions(vksim-pair-count PRIVATE VKSIM_BENCH_SHADER_DIR="${CMAKE_BINARY_DIR}/bench/shaders")
add_dependencies(vksim-pair-count vksim_bench_shaders)
vksim_set_default_options(vksim-pair-count)
