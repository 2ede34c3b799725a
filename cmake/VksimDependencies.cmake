# Finds every dependency. All come from Debian 12 packages; a missing one stops configuration
# with the name of the package to install (scripts/install-deps.sh installs them all).
include(FindPackageHandleStandardArgs)

macro(vksim_require found debian_package what)
  if(NOT ${found})
    message(FATAL_ERROR "vksim needs ${what}: install the Debian package '${debian_package}' "
                        "(or run scripts/install-deps.sh)")
  endif()
endmacro()

find_package(PkgConfig QUIET)
vksim_require(PKG_CONFIG_FOUND pkg-config "pkg-config")

find_package(Threads REQUIRED)
find_package(Python3 COMPONENTS Interpreter QUIET)
vksim_require(Python3_Interpreter_FOUND python3 "Python 3 (build-time code generation)")

find_package(TBB CONFIG QUIET)
vksim_require(TBB_FOUND libtbb-dev "oneTBB")

find_package(SPIRV-Tools CONFIG QUIET)
vksim_require(SPIRV-Tools_FOUND spirv-tools "SPIRV-Tools")
find_package(SPIRV-Tools-opt CONFIG QUIET)
vksim_require(SPIRV-Tools-opt_FOUND spirv-tools "SPIRV-Tools optimizer")

find_path(VKSIM_SPIRV_GRAMMAR_DIR spirv.core.grammar.json PATH_SUFFIXES spirv/unified1
          PATHS /usr/include /usr/share/include)
vksim_require(VKSIM_SPIRV_GRAMMAR_DIR spirv-headers "the SPIR-V grammar files (SPIRV-Headers)")

# The SPIR-V -> PTX translator reads modules' resource interface with SPIRV-Cross' reflection
# (spirv_to_ptx/spirv_module.cpp), its C++ core library from the C API's development package.
find_path(VKSIM_SPIRV_CROSS_INCLUDE_DIR spirv_cross.hpp PATH_SUFFIXES spirv_cross)
find_library(VKSIM_SPIRV_CROSS_CORE NAMES libspirv-cross-core.a spirv-cross-core)
vksim_require(VKSIM_SPIRV_CROSS_CORE libspirv-cross-c-shared-dev "SPIRV-Cross (its core library)")
vksim_require(VKSIM_SPIRV_CROSS_INCLUDE_DIR libspirv-cross-c-shared-dev "SPIRV-Cross' headers")

# ASTC textures are decoded by ARM's reference codec (graphics/astc_decoder.cpp).
find_package(astcenc CONFIG QUIET)
vksim_require(astcenc_FOUND libastcenc-dev "ARM's ASTC codec (astcenc)")
# BC1-BC5 are decoded by graphics/bc_decoder.cpp; its test compares the block layouts with
# libsquish's decoder (which rounds to 8 bits, so it is a check, not the decoder).
# (Debian's libsquish.pc has an empty prefix, so the header and library are found directly.)
find_path(VKSIM_SQUISH_INCLUDE_DIR squish.h)
find_library(VKSIM_SQUISH_LIBRARY squish)
vksim_require(VKSIM_SQUISH_LIBRARY libsquish-dev "libsquish (BC decoding check in tests/graphics)")
vksim_require(VKSIM_SQUISH_INCLUDE_DIR libsquish-dev "libsquish's header")

find_package(VulkanHeaders CONFIG QUIET)
find_path(VKSIM_VULKAN_INCLUDE_DIR vulkan/vulkan.h)
vksim_require(VKSIM_VULKAN_INCLUDE_DIR libvulkan-dev "the Vulkan headers")
find_file(VKSIM_VULKAN_REGISTRY vk.xml PATHS /usr/share/vulkan/registry)
vksim_require(VKSIM_VULKAN_REGISTRY libvulkan-dev "the Vulkan registry (vk.xml)")
find_file(VKSIM_VULKAN_PROFILES VP_KHR_roadmap_2022.json PATHS /usr/share/vulkan/registry/profiles)
vksim_require(VKSIM_VULKAN_PROFILES libvulkan-dev "the Khronos profiles (VP_KHR_roadmap_2022.json)")
pkg_check_modules(VULKAN_LOADER QUIET IMPORTED_TARGET vulkan)
vksim_require(VULKAN_LOADER_FOUND libvulkan-dev "the Vulkan loader (libvulkan.so)")

# The trace tool (tools/): JSON output, the command line, GLSL renderings and GLSL compilation.
find_package(nlohmann_json CONFIG QUIET)
vksim_require(nlohmann_json_FOUND nlohmann-json3-dev "nlohmann/json")
find_package(CLI11 CONFIG QUIET)
vksim_require(CLI11_FOUND libcli11-dev "CLI11")
pkg_check_modules(SPIRV_CROSS_C QUIET IMPORTED_TARGET spirv-cross-c-shared)
vksim_require(SPIRV_CROSS_C_FOUND libspirv-cross-c-shared-dev "SPIRV-Cross's C API")
find_package(glslang CONFIG QUIET)
vksim_require(glslang_FOUND glslang-dev "the glslang library")

find_program(GLSLANG_VALIDATOR glslangValidator)
vksim_require(GLSLANG_VALIDATOR glslang-tools "glslangValidator")
find_program(SPIRV_VAL spirv-val)
vksim_require(SPIRV_VAL spirv-tools "spirv-val")
find_program(SPIRV_AS spirv-as)
vksim_require(SPIRV_AS spirv-tools "spirv-as")

if(VKSIM_BUILD_TESTS)
  find_package(GTest CONFIG QUIET)
  if(NOT GTest_FOUND)
    find_package(GTest QUIET)
  endif()
  vksim_require(GTest_FOUND libgtest-dev "GoogleTest")
endif()
if(VKSIM_BUILD_BENCH)
  find_package(benchmark CONFIG QUIET)
  vksim_require(benchmark_FOUND libbenchmark-dev "Google Benchmark")
endif()

find_program(VULKANINFO vulkaninfo)
vksim_require(VULKANINFO vulkan-tools "vulkaninfo")
