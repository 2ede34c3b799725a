# Runs vulkaninfo against the driver named by VK_DRIVER_FILES (set by the test) and checks it.
#   cmake -DVULKANINFO=<path> -DMODE=summary|full [-DDEVICE_NAME=<regex>] -DWORK_DIR=<dir> -P ...
# MODE=summary: `vulkaninfo --summary` succeeds and some deviceName matches DEVICE_NAME.
# MODE=full:    plain `vulkaninfo` succeeds and no line of its output reports a problem (error,
#               failed, cannot, warning, invalid, fault, abort), in stdout or stderr.
# vulkaninfo also probes the windowing systems; on a headless machine libwayland prints
# "error: XDG_RUNTIME_DIR is invalid" through no fault of the driver, so the test gives it a
# private, empty runtime directory when the environment lacks one.
cmake_minimum_required(VERSION 3.25)

if(NOT DEFINED ENV{XDG_RUNTIME_DIR} OR NOT IS_DIRECTORY "$ENV{XDG_RUNTIME_DIR}")
  set(runtime_dir "${WORK_DIR}/xdg-runtime")
  file(MAKE_DIRECTORY "${runtime_dir}")
  file(CHMOD "${runtime_dir}" DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
  set(ENV{XDG_RUNTIME_DIR} "${runtime_dir}")
endif()

if(MODE STREQUAL "summary")
  set(args --summary)
elseif(MODE STREQUAL "full")
  set(args)
else()
  message(FATAL_ERROR "MODE must be summary or full, not '${MODE}'")
endif()

execute_process(COMMAND "${VULKANINFO}" ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
message(STATUS "VK_DRIVER_FILES=$ENV{VK_DRIVER_FILES}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "vulkaninfo ${args} exited with ${rc}\n--- stdout\n${out}\n--- stderr\n${err}")
endif()

if(MODE STREQUAL "summary")
  string(REGEX MATCHALL "deviceName[ \t]*=[^\n]*" names "${out}")
  message(STATUS "devices: ${names}")
  set(found FALSE)
  foreach(line IN LISTS names)
    if(line MATCHES "${DEVICE_NAME}")
      set(found TRUE)
    endif()
  endforeach()
  if(NOT found)
    message(FATAL_ERROR "no deviceName matching '${DEVICE_NAME}' in vulkaninfo --summary:\n${out}\n${err}")
  endif()
else()
  # Line by line, lower-cased (CMake regexes have no case-insensitive mode or word boundary).
  string(REPLACE ";" "\\;" text "${out}\n${err}")
  string(REPLACE "\n" ";" lines "${text}")
  set(problems "")
  foreach(line IN LISTS lines)
    string(TOLOWER "${line}" lower)
    if(lower MATCHES "(^|[^a-z_])(error|failed|cannot|warning|invalid|fault|abort)")
      string(APPEND problems "  ${line}\n")
    endif()
  endforeach()
  string(LENGTH "${out}" out_length)
  if(NOT problems STREQUAL "")
    message(FATAL_ERROR "vulkaninfo printed problem lines:\n${problems}")
  endif()
  if(out_length LESS 1000)
    message(FATAL_ERROR "vulkaninfo printed suspiciously little:\n${out}\n${err}")
  endif()
  message(STATUS "vulkaninfo: ${out_length} characters, no problem lines")
endif()
