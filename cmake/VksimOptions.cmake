# The one place that sets compile options for every vksim target.
# Warnings are errors when VKSIM_WERROR is on (CI turns it on).
option(VKSIM_WERROR "Treat compiler warnings as errors" OFF)
# The interpreter's handlers are loops over the lanes of a warp; with the build machine's vector
# units (AVX2/AVX-512) they run about 3x faster. Turn off to build binaries for other machines.
option(VKSIM_NATIVE "Tune for the build machine's CPU (-march=native)" ON)
set(VKSIM_SANITIZE "" CACHE STRING "Sanitizers to build with: '', 'address,undefined' or 'thread'")

function(vksim_set_default_options target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON
                                             CXX_VISIBILITY_PRESET hidden
                                             VISIBILITY_INLINES_HIDDEN ON)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wshadow -Wnon-virtual-dtor
                                           -Wimplicit-fallthrough -Wno-missing-field-initializers)
  # GCC 12 at -O3 reports false -Wrestrict/-Wstringop-overflow inside libstdc++'s std::string
  # (GCC bugs 105329, 105651); they are not about our code.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-restrict -Wno-stringop-overflow)
  endif()
  if(VKSIM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(VKSIM_NATIVE)
    target_compile_options(${target} PRIVATE -march=native)
  endif()
  if(VKSIM_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${VKSIM_SANITIZE} -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=${VKSIM_SANITIZE})
  endif()
endfunction()

# Each library exposes only its own folder (docs/architecture.md, "Layers"): the build tree's
# include/<folder>/<folder> is a link to the source folder, and only that include directory is
# public. So `#include "simt/warp.h"` resolves only in targets that link the library owning
# simt/ (directly or through a dependency), and an include pointing up the layer list fails to
# compile, besides being reported by scripts/check-layering.py.
function(vksim_expose_folder target folder)
  set(dir ${PROJECT_BINARY_DIR}/include/${folder})
  file(MAKE_DIRECTORY ${dir})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${dir}/${folder} SYMBOLIC)
  target_include_directories(${target} PUBLIC ${dir})
endfunction()
