# libFuzzer targets for vksim's parsers of outside input (issue 7, item 5). Needs clang 15 or
# newer (clang 14 has no _Float16 on x86-64, which spirv_exec uses; apt-get install clang-15):
#   CC=clang-15 CXX=clang++-15 cmake -S . -B build-fuzz -G Ninja -DVKSIM_BUILD_FUZZERS=ON \
#     -DVKSIM_SANITIZE=address,undefined -DVKSIM_BUILD_TESTS=OFF -DVKSIM_BUILD_BENCH=OFF
#   cmake --build build-fuzz --target vksim_fuzzers
# fuzz/run.sh does all of that, seeds the corpora with the repository's compiled shaders and
# runs each target for a while. Inputs that once crashed live in tests/robustness/ and run
# in the ordinary test suite (vksim_fuzz_inputs below is linked there too, without libFuzzer).
# Tests, benchmarks and fuzz targets sit above every layer and share helpers by their
# repository paths (tests/support/..., fuzz/...).
include_directories(${PROJECT_SOURCE_DIR})
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VKSIM_BUILD_FUZZERS needs clang (CC=clang-15 CXX=clang++-15)")
endif()

# Every vksim library is compiled with coverage instrumentation for libFuzzer.
foreach(library vksim_simt vksim_spirv_exec vksim_ptx_exec vksim_graphics vksim_vulkan)
  target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

add_custom_target(vksim_fuzzers)
foreach(name spirv_module pipeline_cache image)
  set(target vksim_fuzz_${name})
  add_executable(${target} ${name}_fuzzer.cpp fuzz_inputs.cpp image_inputs.cpp)
  target_link_libraries(${target} PRIVATE vksim_vulkan)
  vksim_set_default_options(${target})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  add_dependencies(vksim_fuzzers ${target})
endforeach()

# Hostile draw parameters and vertex data through graphics/ (fuzz/draw_inputs.h).
add_executable(vksim_fuzz_draw draw_fuzzer.cpp draw_inputs.cpp)
target_link_libraries(vksim_fuzz_draw PRIVATE vksim_graphics)
vksim_set_default_options(vksim_fuzz_draw)
target_compile_options(vksim_fuzz_draw PRIVATE -fsanitize=fuzzer)
target_link_options(vksim_fuzz_draw PRIVATE -fsanitize=fuzzer)
add_dependencies(vksim_fuzzers vksim_fuzz_draw)

# PTX text through the PTX parser (ptx_exec/), seeded with shaders/cuda/ptx/*.ptx by run.sh.
add_executable(vksim_fuzz_ptx_module ptx_module_fuzzer.cpp)
target_link_libraries(vksim_fuzz_ptx_module PRIVATE vksim_ptx_exec)
vksim_set_default_options(vksim_fuzz_ptx_module)
target_compile_options(vksim_fuzz_ptx_module PRIVATE -fsanitize=fuzzer)
target_link_options(vksim_fuzz_ptx_module PRIVATE -fsanitize=fuzzer)
add_dependencies(vksim_fuzzers vksim_fuzz_ptx_module)
