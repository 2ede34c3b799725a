# The accuracy suite (issue 6): float operations through the SPIR-V executor against an MPFR
# reference (accuracy_test in CI, vksim-accuracy for the full table and the exhaustive fp32
# sweeps), and stability stress tests (stability_test).
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)

set(VKSIM_ACCURACY_SHADER_DIR ${CMAKE_CURRENT_BINARY_DIR}/shaders)
# The .comp files #include the *_body.glsl, common_types.glsl and ops_*.def files next to them.
vksim_add_shaders(vksim_accuracy_shaders OUTPUT_DIR ${VKSIM_ACCURACY_SHADER_DIR}
  SOURCES
    shaders/unary_f16.comp shaders/unary_f32.comp shaders/unary_f64.comp
    shaders/binary_f16.comp shaders/binary_f32.comp shaders/binary_f64.comp
    shaders/ternary_f16.comp shaders/ternary_f32.comp shaders/ternary_f64.comp
    shaders/geometry_f16.comp shaders/geometry_f32.comp shaders/geometry_f64.comp
    shaders/convert.comp shaders/pack.comp
    shaders/stability_cancellation.comp shaders/stability_summation.comp
    shaders/stability_logistic.comp shaders/stability_solve.comp shaders/stability_extremes.comp)

add_library(vksim_accuracy_suite STATIC accuracy_reference.cpp accuracy_operations.cpp accuracy_suite.cpp)
target_include_directories(vksim_accuracy_suite PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vksim_accuracy_suite PUBLIC vksim_spirv_exec PkgConfig::MPFR Threads::Threads)
target_compile_definitions(vksim_accuracy_suite PUBLIC VKSIM_ACCURACY_SHADER_DIR="${VKSIM_ACCURACY_SHADER_DIR}")
add_dependencies(vksim_accuracy_suite vksim_accuracy_shaders)
vksim_set_default_options(vksim_accuracy_suite)

add_executable(vksim-accuracy accuracy_main.cpp)
target_link_libraries(vksim-accuracy PRIVATE vksim_accuracy_suite)
target_compile_definitions(vksim-accuracy PRIVATE VKSIM_ACCURACY_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
vksim_set_default_options(vksim-accuracy)

add_executable(vksim_accuracy_tests accuracy_test.cpp stability_test.cpp)
target_link_libraries(vksim_accuracy_tests PRIVATE vksim_accuracy_suite GTest::gtest_main)
vksim_set_default_options(vksim_accuracy_tests)
# The timeout only guards against a hang: EveryOperationWithinItsBounds takes ~40 s on an idle
# 2-core machine and ran past 120 s once with both cores shared by four builds.
gtest_discover_tests(vksim_accuracy_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# Regenerates docs/accuracy.md: `cmake --build <dir> --target vksim_accuracy_markdown`.
add_custom_target(vksim_accuracy_markdown
  COMMAND vksim-accuracy --markdown ${PROJECT_SOURCE_DIR}/docs/accuracy.md
  DEPENDS vksim-accuracy
  COMMENT "vksim-accuracy --markdown docs/accuracy.md" VERBATIM)

# The stability tests compare shaders with the same loops in host fp32, rounded as written.
set_source_files_properties(stability_test.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
