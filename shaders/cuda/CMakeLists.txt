# CUDA kernels for the PTX path (issue 15): compiled to PTX at build time by nvcc (found at
# configure time in PATH or /usr/local/cuda/bin) and by clang's NVPTX backend, into
# ${CMAKE_BINARY_DIR}/shaders/cuda/<kernel>.{nvcc,clang}.ptx. Either compiler may be missing:
# its PTX is then skipped, and everything that runs the kernels falls back to the committed
# copies in ptx/ (made by regenerate.sh with the same flags). With ptxas installed, a ctest
# (ptx_ptxas_accepts) assembles every committed and generated file for sm_90.
set(VKSIM_CUDA_KERNELS vec_add matmul warp_reduce histogram)
set(VKSIM_PTX_DIR ${CMAKE_BINARY_DIR}/shaders/cuda CACHE INTERNAL "Where the build's PTX goes")
set(VKSIM_COMMITTED_PTX_DIR ${CMAKE_CURRENT_SOURCE_DIR}/ptx CACHE INTERNAL "Committed PTX")

find_program(VKSIM_NVCC nvcc PATHS /usr/local/cuda/bin)
find_program(VKSIM_PTXAS ptxas PATHS /usr/local/cuda/bin)
find_program(VKSIM_CLANG_CUDA NAMES clang clang-16 clang-15 clang-14)

# Does this clang have the NVPTX backend? (Debian's does.)
set(VKSIM_CLANG_NVPTX OFF)
if(VKSIM_CLANG_CUDA)
  execute_process(COMMAND ${VKSIM_CLANG_CUDA} -print-targets OUTPUT_VARIABLE clang_targets
                  ERROR_QUIET RESULT_VARIABLE clang_status)
  if(clang_status EQUAL 0 AND clang_targets MATCHES "nvptx64")
    set(VKSIM_CLANG_NVPTX ON)
  endif()
endif()
message(STATUS "CUDA kernels to PTX: nvcc ${VKSIM_NVCC}, clang NVPTX ${VKSIM_CLANG_NVPTX}, "
               "ptxas ${VKSIM_PTXAS}")

set(ptx_outputs)
set(VKSIM_BUILT_PTX "" CACHE INTERNAL "PTX files the build makes")
set(built)
foreach(kernel IN LISTS VKSIM_CUDA_KERNELS)
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/${kernel}.cu)
  if(VKSIM_NVCC)
    set(out ${VKSIM_PTX_DIR}/${kernel}.nvcc.ptx)
    add_custom_command(
      OUTPUT ${out}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${VKSIM_PTX_DIR}
      COMMAND ${VKSIM_NVCC} -ptx -arch=sm_90 ${source} -o ${out}
      DEPENDS ${source} ${CMAKE_CURRENT_SOURCE_DIR}/cuda_compat.h
      COMMENT "nvcc ${kernel}.cu"
      VERBATIM)
    list(APPEND built ${out})
  endif()
  if(VKSIM_CLANG_NVPTX)
    set(out ${VKSIM_PTX_DIR}/${kernel}.clang.ptx)
    add_custom_command(
      OUTPUT ${out}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${VKSIM_PTX_DIR}
      COMMAND ${VKSIM_CLANG_CUDA} -x cuda --cuda-device-only -nocudainc -nocudalib -S -O2
              --cuda-gpu-arch=sm_80 -Xclang -target-feature -Xclang +ptx70
              -DVKSIM_CLANG_NO_CUDA_HEADERS -ffp-contract=off -Wno-unknown-cuda-version ${source} -o ${out}
      DEPENDS ${source} ${CMAKE_CURRENT_SOURCE_DIR}/cuda_compat.h
      COMMENT "clang NVPTX ${kernel}.cu"
      VERBATIM)
    list(APPEND built ${out})
  endif()
endforeach()
set(VKSIM_BUILT_PTX "${built}" CACHE INTERNAL "PTX files the build makes")
add_custom_target(vksim_cuda_ptx ALL DEPENDS ${built})

# The committed PTX next to the samples' SPIR-V (<shader dir>/ptx/), for samples/ptx_vecadd.cpp.
file(GLOB committed_ptx_files ${VKSIM_COMMITTED_PTX_DIR}/*.ptx)
foreach(ptx IN LISTS committed_ptx_files)
  get_filename_component(name ${ptx} NAME)
  configure_file(${ptx} ${VKSIM_SHADER_DIR}/ptx/${name} COPYONLY)
endforeach()
