# Capture mode on an unmodified program through the loader (docs/trace.md): runs PROGRAM once
# plainly and once with VKSIM_CAPTURE, both with ARGS (e.g. --validate, which fails the run on any
# validation message), and checks that the two print the same results (every line but the
# timing) and that the capture wrote its files with the statistics they should hold.
#   cmake -DPROGRAM=<exe> "-DARGS=a;b" -DCAPTURE_DIR=<dir> -DCAPTURE=<settings> \
#         "-DEXPECT=regex;regex" -P check_capture.cmake
# CAPTURE is VKSIM_CAPTURE without dir= (added from CAPTURE_DIR). Each EXPECT regex must match
# the captured dispatch-0.json, or each of the captures STEMS names ("draw-0.vertex;draw-0.fragment"
# for a draw's stages). -DEXECUTOR=ptx runs both with VKSIM_EXECUTOR=ptx.
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${CAPTURE_DIR}")
if(EXECUTOR)
  set(ENV{VKSIM_EXECUTOR} "${EXECUTOR}")
endif()
execute_process(COMMAND "${PROGRAM}" ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE plain ERROR_VARIABLE plain_err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} exited with ${rc}\n${plain}\n${plain_err}")
endif()
set(ENV{VKSIM_CAPTURE} "dir=${CAPTURE_DIR},${CAPTURE}")
execute_process(COMMAND "${PROGRAM}" ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE captured ERROR_VARIABLE captured_err)
unset(ENV{VKSIM_CAPTURE})
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} with VKSIM_CAPTURE exited with ${rc}\n${captured}\n${captured_err}")
endif()
if(captured_err MATCHES "ignoring VKSIM_CAPTURE")
  message(FATAL_ERROR "the capture settings were refused:\n${captured_err}")
endif()
# The results, without the timing lines.
string(REGEX REPLACE "(^|\n)time:[^\n]*" "" plain_results "${plain}")
string(REGEX REPLACE "(^|\n)time:[^\n]*" "" captured_results "${captured}")
if(NOT plain_results STREQUAL captured_results)
  message(FATAL_ERROR "results differ with capture on:\n--- plain\n${plain_results}\n--- captured\n${captured_results}")
endif()
if(NOT STEMS)
  set(STEMS dispatch-0)
endif()
foreach(stem IN LISTS STEMS)
  foreach(suffix .txt .json .html)
    if(NOT EXISTS "${CAPTURE_DIR}/${stem}${suffix}")
      file(GLOB written "${CAPTURE_DIR}/*")
      message(FATAL_ERROR "no ${CAPTURE_DIR}/${stem}${suffix}; written: ${written}")
    endif()
  endforeach()
  file(READ "${CAPTURE_DIR}/${stem}.json" json)
  foreach(expect IN LISTS EXPECT)
    if(NOT json MATCHES "${expect}")
      message(FATAL_ERROR "${stem}.json does not match '${expect}'")
    endif()
  endforeach()
endforeach()
message(STATUS "capture ok: results identical, files in ${CAPTURE_DIR}")
