# A test that a build step fails for the expected reason.
#   cmake -DBUILD_DIR=... -DTARGET=... -DEXPECT="regex" -P ExpectBuildFailure.cmake
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target ${TARGET}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "building ${TARGET} succeeded; it was expected to fail with '${EXPECT}'")
endif()
if(NOT "${out}${err}" MATCHES "${EXPECT}")
  message(FATAL_ERROR "building ${TARGET} failed, but not with '${EXPECT}':\n${out}\n${err}")
endif()
string(REGEX MATCH "tactus: forbidden symbol[^\n]*" first "${out}${err}")
message(STATUS "build of ${TARGET} failed as expected: ${first}")
