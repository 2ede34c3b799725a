# The data-driven shader suite: every <family>/<name>.case under this folder runs through the
# real Vulkan loader. One ctest entry per family (and, on vksim, per simulated warp width),
# so failures name their instruction family and ctest -j spreads the work.
#   VKSIM_CASES_DRIVER  ICD manifest the tests load (default: the vksim one in the build tree;
#                       /usr/share/vulkan/icd.d/lvp_icd.x86_64.json runs the suite on lavapipe)
#   VKSIM_CASES_WARP_SIZES  warp widths run as separate entries when the driver is vksim
# Shaders are compiled (glslangValidator / spirv-as, then spirv-val) when a test first runs and
# cached by content hash under spv_cache/ in this build folder; see README.md for the format.
set(VKSIM_CASES_DRIVER "${CMAKE_BINARY_DIR}/vksim_icd.json" CACHE FILEPATH
    "Vulkan ICD manifest that the shader case suite runs on")
set(VKSIM_CASES_WARP_SIZES "8;32;64" CACHE STRING "VKSIM_WARP_SIZE values the case suite runs with")
# Families whose results cannot depend on the warp width run once, at the default width, to keep
# the suite fast (large_grid dispatches over a million workgroups).
set(VKSIM_CASES_WARP_INDEPENDENT "large_grid;bitcast;folding;spec_ops" CACHE STRING "Case families run at one warp width only")
# Families whose results must not depend on the precision mode (what is folded at pipeline
# creation equals what runs): also run with VKSIM_PRECISION=fast on vksim.
set(VKSIM_CASES_BOTH_PRECISIONS "bitcast;folding;spec_ops" CACHE STRING "Case families also run in fast precision mode")

add_executable(vksim_case_runner case_runner.cpp case_file.cpp)
vksim_set_default_options(vksim_case_runner)
target_include_directories(vksim_case_runner PRIVATE ${VKSIM_VULKAN_INCLUDE_DIR})
target_link_libraries(vksim_case_runner PRIVATE GTest::gtest PkgConfig::VULKAN_LOADER)
target_compile_definitions(vksim_case_runner PRIVATE
  VKSIM_GLSLANG="${GLSLANG_VALIDATOR}"
  VKSIM_SPIRV_AS="${SPIRV_AS}"
  VKSIM_SPIRV_VAL="${SPIRV_VAL}"
  VKSIM_CASES_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  VKSIM_CASES_CACHE_DIR="${CMAKE_CURRENT_BINARY_DIR}/spv_cache")

# Building the runner also builds the driver it loads, when the driver's target is known.
foreach(icd_target IN ITEMS ${VKSIM_ICD_TARGET} vksim_icd vksim_vulkan)
  if(TARGET ${icd_target})
    add_dependencies(vksim_case_runner ${icd_target})
    break()
  endif()
endforeach()

# Families are the subfolders holding .case files (gen/ holds only the generators).
file(GLOB case_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.case)
set(families)
foreach(file IN LISTS case_files)
  get_filename_component(dir ${file} DIRECTORY)
  get_filename_component(family ${dir} NAME)
  list(APPEND families ${family})
endforeach()
list(REMOVE_DUPLICATES families)
list(SORT families)

if(VKSIM_CASES_DRIVER STREQUAL "${CMAKE_BINARY_DIR}/vksim_icd.json")
  set(warp_sizes ${VKSIM_CASES_WARP_SIZES})
else()
  set(warp_sizes "")  # another driver has its own fixed subgroup size
endif()

foreach(family IN LISTS families)
  set(family_warps ${warp_sizes})
  if(family IN_LIST VKSIM_CASES_WARP_INDEPENDENT)
    set(family_warps 32)
  endif()
  if(warp_sizes)
    foreach(warp IN LISTS family_warps)
      add_test(NAME cases.${family}.warp${warp}
               COMMAND vksim_case_runner --gtest_filter=${family}.* --gtest_brief=1)
      set_tests_properties(cases.${family}.warp${warp} PROPERTIES
        LABELS "cases"
        TIMEOUT 300
        ENVIRONMENT "VK_DRIVER_FILES=${VKSIM_CASES_DRIVER};VKSIM_WARP_SIZE=${warp}")
    endforeach()
    # The dual-path suite (issue 15): the case through SPIR-V -> PTX -> the PTX executor, at
    # the PTX path's warp width, against the same expectations; ptx_path_known.txt lists the
    # cases it cannot run yet, with the reason.
    add_test(NAME cases.${family}.ptx
             COMMAND vksim_case_runner --gtest_filter=${family}.* --gtest_brief=1)
    set_tests_properties(cases.${family}.ptx PROPERTIES
      LABELS "cases;dual_path"
      TIMEOUT 600
      ENVIRONMENT "VK_DRIVER_FILES=${VKSIM_CASES_DRIVER};VKSIM_WARP_SIZE=32;VKSIM_EXECUTOR=ptx;VKSIM_CASES_PTX_KNOWN=${CMAKE_CURRENT_SOURCE_DIR}/ptx_path_known.txt;VKSIM_PTX_DUMP_DIR=${VKSIM_PTX_DUMP_DIR}")
    set_property(GLOBAL APPEND PROPERTY VKSIM_DUAL_PATH_TESTS cases.${family}.ptx)
    if(family IN_LIST VKSIM_CASES_BOTH_PRECISIONS)
      add_test(NAME cases.${family}.fast
               COMMAND vksim_case_runner --gtest_filter=${family}.* --gtest_brief=1)
      set_tests_properties(cases.${family}.fast PROPERTIES
        LABELS "cases"
        TIMEOUT 300
        ENVIRONMENT "VK_DRIVER_FILES=${VKSIM_CASES_DRIVER};VKSIM_PRECISION=fast")
    endif()
  else()
    add_test(NAME cases.${family}
             COMMAND vksim_case_runner --gtest_filter=${family}.* --gtest_brief=1)
    set_tests_properties(cases.${family} PROPERTIES
      LABELS "cases"
      TIMEOUT 300
      ENVIRONMENT "VK_DRIVER_FILES=${VKSIM_CASES_DRIVER}")
  endif()
endforeach()

# Register slots shared by liveness must not change a single bit of any result: the suite (less
# large_grid, a million workgroups) runs with VKSIM_REGISTER_REUSE on and off and the buffers are
# compared byte for byte (compare_runs.cmake), at narrow and wide warps.
set(VKSIM_CASES_REUSE_WARP_SIZES "4;8;32" CACHE STRING "Warp widths the register-reuse comparison runs at")
if(warp_sizes)
  foreach(warp IN LISTS VKSIM_CASES_REUSE_WARP_SIZES)
    add_test(NAME cases.register_reuse.warp${warp}
             COMMAND ${CMAKE_COMMAND} -DRUNNER=$<TARGET_FILE:vksim_case_runner>
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/register_reuse/warp${warp}
                     -DFILTER=-large_grid.* -DMIN_TESTS=500
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_runs.cmake)
    set_tests_properties(cases.register_reuse.warp${warp} PROPERTIES
      LABELS "cases"
      TIMEOUT 1200
      ENVIRONMENT "VK_DRIVER_FILES=${VKSIM_CASES_DRIVER};VKSIM_WARP_SIZE=${warp}")
  endforeach()
endif()
