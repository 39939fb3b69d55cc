# The property runs split into shards and merged give what one run gives (issue 22):
#   cmake -DPROPERTY=explore_property -DDIR=dir -P PropertyShards.cmake
# Runs 6 runs in one process and as 3 shards, merges the shards' tables and compares the
# two summaries (wall time aside); then checks that a merge missing a shard, or holding one
# twice, is refused.
set(args --runs 6 --seed 3 --objects all --planes 1)
file(MAKE_DIRECTORY ${DIR})
execute_process(COMMAND ${PROPERTY} ${args} --table ${DIR}/whole.csv RESULT_VARIABLE rc
                OUTPUT_VARIABLE whole)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the unsharded run exited ${rc}:\n${whole}")
endif()
foreach(k 1 2 3)
  execute_process(COMMAND ${PROPERTY} ${args} --shard ${k}/3 --table ${DIR}/shard${k}.csv
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "shard ${k}/3 exited ${rc}:\n${out}")
  endif()
endforeach()
execute_process(COMMAND ${PROPERTY} --merge ${DIR}/shard1.csv ${DIR}/shard2.csv ${DIR}/shard3.csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE merged)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the merge exited ${rc}:\n${merged}")
endif()
# The figures after the run count and the wall time must agree.
string(REGEX REPLACE ".*6 runs \\([0-9]+ s robot, [0-9.]+ s wall\\)" "" whole_figures "${whole}")
string(REGEX REPLACE ".*6 runs \\([0-9]+ s robot, [0-9.]+ s wall\\)" "" merged_figures "${merged}")
if(NOT whole_figures STREQUAL merged_figures OR whole_figures STREQUAL "")
  message(FATAL_ERROR "merged shards differ from the whole run:\n${whole}\n---\n${merged}")
endif()
execute_process(COMMAND ${PROPERTY} --merge ${DIR}/shard1.csv ${DIR}/shard3.csv
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "are missing")
  message(FATAL_ERROR "a merge without shard 2 was not refused (exit ${rc}): ${err}")
endif()
execute_process(COMMAND ${PROPERTY} --merge ${DIR}/shard1.csv ${DIR}/shard1.csv ${DIR}/shard2.csv
                ${DIR}/shard3.csv RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "appears twice")
  message(FATAL_ERROR "a merge with shard 1 twice was not refused (exit ${rc}): ${err}")
endif()
message(STATUS "shards merged: ${merged}")
