# A test of a command's exit status and message.
#   cmake "-DCOMMAND=prog;arg;..." -DEXPECT_RC=2 "-DEXPECT=regex" -P ExpectCommand.cmake
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL EXPECT_RC)
  message(FATAL_ERROR "'${COMMAND}' exited ${rc}, expected ${EXPECT_RC}:\n${out}\n${err}")
endif()
if(NOT "${out}${err}" MATCHES "${EXPECT}")
  message(FATAL_ERROR "'${COMMAND}' did not print '${EXPECT}':\n${out}\n${err}")
endif()
