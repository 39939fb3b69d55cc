# A test of a command's exit status and message.
#   cmake "-DCOMMAND=prog;arg;..." -DEXPECT_RC=2 "-DEXPECT=regex" [-DATTEMPTS=N] -P ExpectCommand.cmake
# ATTEMPTS (default 1): runs the command up to N times and passes on the first run that
# matches; each failed run is printed. Only for the loopback rig's tests, which run in real
# time against the OS scheduler: a stall of the unprivileged processes (a busy machine) can
# trip a watchdog before the injected fault, which is the supervisor doing its job, not the
# behaviour under test. A behaviour that is wrong every time still fails.
if(NOT DEFINED ATTEMPTS)
  set(ATTEMPTS 1)
endif()
set(failures "")
foreach(attempt RANGE 1 ${ATTEMPTS})
  execute_process(COMMAND ${COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL EXPECT_RC)
    set(failure "'${COMMAND}' exited ${rc}, expected ${EXPECT_RC}:\n${out}\n${err}")
  elseif(NOT "${out}${err}" MATCHES "${EXPECT}")
    set(failure "'${COMMAND}' did not print '${EXPECT}':\n${out}\n${err}")
  else()
    if(NOT failures STREQUAL "")
      message(WARNING "passed on attempt ${attempt} of ${ATTEMPTS}; before it:\n${failures}")
    endif()
    return()
  endif()
  string(APPEND failures "attempt ${attempt}: ${failure}\n")
endforeach()
message(FATAL_ERROR "${failures}")
