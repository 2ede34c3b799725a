# Runs the case suite twice on vksim, with register slots shared by liveness and phi copies
# coalesced (VKSIM_REGISTER_REUSE=on, the default) and superinstructions (on by default), and
# with one slot per value and no fusion (VKSIM_REGISTER_REUSE=off, VKSIM_SUPERINSTRUCTIONS=off),
# and requires every buffer of every test to be bit-identical between the two runs
# (simt/register_allocation.h, simt/superinstruction.h).
# Both runs use one worker thread, so results that depend on the order workgroups run in
# (atomic counters handing out slots) are the same too. Each run must also pass on its own.
#   -DRUNNER=<vksim_case_runner> -DOUT=<scratch folder> -DFILTER=<gtest filter>
#   -DMIN_TESTS=<the fewest dumped tests that count as a real comparison>
foreach(mode IN ITEMS on off)
  file(REMOVE_RECURSE ${OUT}/${mode})
  file(MAKE_DIRECTORY ${OUT}/${mode})
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env VKSIM_REGISTER_REUSE=${mode} VKSIM_SUPERINSTRUCTIONS=${mode} VKSIM_THREADS=1
            VKSIM_CASES_DUMP=${OUT}/${mode}
            ${RUNNER} --gtest_filter=${FILTER} --gtest_brief=1
    RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "the case suite failed with VKSIM_REGISTER_REUSE=${mode}:\n${output}")
  endif()
endforeach()
file(GLOB dumps RELATIVE ${OUT}/on ${OUT}/on/*.bin)
file(GLOB dumps_off RELATIVE ${OUT}/off ${OUT}/off/*.bin)
list(LENGTH dumps count)
list(LENGTH dumps_off count_off)
if(NOT count EQUAL count_off OR count LESS MIN_TESTS)
  message(FATAL_ERROR "${count} tests dumped with reuse on, ${count_off} with it off (at least ${MIN_TESTS} expected)")
endif()
set(differing "")
foreach(dump IN LISTS dumps)
  if(NOT EXISTS ${OUT}/off/${dump})
    list(APPEND differing ${dump})
    continue()
  endif()
  file(SHA256 ${OUT}/on/${dump} on_hash)
  file(SHA256 ${OUT}/off/${dump} off_hash)
  if(NOT on_hash STREQUAL off_hash)
    list(APPEND differing ${dump})
  endif()
endforeach()
if(differing)
  message(FATAL_ERROR "results differ with and without register reuse and superinstructions: ${differing}")
endif()
message(STATUS "${count} tests: bit-identical results with and without register reuse and superinstructions")
