# libFuzzer harnesses (preset fuzz: clang, ASan + UBSan + the fuzzer's coverage on every
# target). Each ctest entry fuzzes one harness for TACTUS_FUZZ_SECONDS from the seed corpus
# in tests/fuzz/corpus/NAME (read only; what the fuzzer finds goes to build/fuzz/corpus/NAME).
# docs/reliability.md lists the harnesses and the properties each checks.
set(TACTUS_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz test runs (issue 10: 60)")
# A fixed seed makes a run repeatable (the same inputs in the same order, as far as the time
# allows); set another to explore further.
set(TACTUS_FUZZ_SEED 1 CACHE STRING "libFuzzer's -seed for the fuzz tests")

function(tactus_fuzzer name)
  cmake_parse_arguments(ARG "" "CORPUS" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES} tactus_build_flags)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(found ${CMAKE_BINARY_DIR}/corpus/${ARG_CORPUS})
  add_test(NAME fuzz.${ARG_CORPUS}
           COMMAND sh -c "mkdir -p '${found}' && exec '$<TARGET_FILE:${name}>' \
-max_total_time=${TACTUS_FUZZ_SECONDS} -seed=${TACTUS_FUZZ_SEED} -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
-print_final_stats=1 '${found}' '${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/${ARG_CORPUS}'")
  set_tests_properties(fuzz.${ARG_CORPUS} PROPERTIES TIMEOUT 600)
endfunction()

tactus_fuzzer(fuzz_host_link SOURCES fuzz_host_link.cc LIBRARIES tactus_common CORPUS host_link)
tactus_fuzzer(fuzz_profile_csv SOURCES fuzz_profile_csv.cc LIBRARIES tactus_host_lib
              CORPUS profile_csv)
tactus_fuzzer(fuzz_stl SOURCES fuzz_stl.cc LIBRARIES tactus_sim CORPUS stl)
tactus_fuzzer(fuzz_mesh SOURCES fuzz_mesh.cc LIBRARIES tactus_host_lib CORPUS mesh)
tactus_fuzzer(fuzz_mcap SOURCES fuzz_mcap.cc LIBRARIES tactus_host_lib CORPUS mcap)
tactus_fuzzer(fuzz_contact_log SOURCES fuzz_contact_log.cc LIBRARIES tactus_host_lib
              CORPUS contact_log)
tactus_fuzzer(fuzz_ati SOURCES fuzz_ati.cc LIBRARIES tactus_drivers CORPUS ati)
tactus_fuzzer(fuzz_mxt SOURCES fuzz_mxt.cc LIBRARIES tactus_drivers CORPUS mxt)
tactus_fuzzer(fuzz_omni SOURCES fuzz_omni.cc LIBRARIES tactus_common CORPUS omni)
tactus_fuzzer(fuzz_config SOURCES fuzz_config.cc LIBRARIES tactus_host_files CORPUS config)
tactus_fuzzer(fuzz_run_reader SOURCES fuzz_run_reader.cc LIBRARIES tactus_host_files
              CORPUS run_reader)

# Regenerates tests/fuzz/corpus/host_link from the real encoders (not run by the tests).
add_executable(write_host_link_seeds write_host_link_seeds.cc)
target_include_directories(write_host_link_seeds PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(write_host_link_seeds PRIVATE tactus_common tactus_build_flags)
target_link_options(write_host_link_seeds PRIVATE -fsanitize=fuzzer-no-link)
