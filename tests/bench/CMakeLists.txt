# Benchmarks: binaries that report figures (tables, --json). The tests that assert
# the figures run them with --check and fewer trials.
add_executable(contact_bench contact_bench.cc contact_crb.cc)
target_include_directories(contact_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(contact_bench PRIVATE tactus_core tactus_build_flags)
add_test(NAME bench.contact_figures COMMAND contact_bench --trials 4000 --check)
set_tests_properties(bench.contact_figures PROPERTIES TIMEOUT 600)

add_executable(motion_bench motion_bench.cc)
target_include_directories(motion_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(motion_bench PRIVATE tactus_core tactus_build_flags)
add_test(NAME bench.motion_figures COMMAND motion_bench --cases 100000 --check)
set_tests_properties(bench.motion_figures PROPERTIES TIMEOUT 600)

find_package(benchmark REQUIRED)
add_executable(motion_gbench motion_gbench.cc)
target_include_directories(motion_gbench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(motion_gbench PRIVATE tactus_core benchmark::benchmark tactus_build_flags)

add_executable(sim_bench sim_bench.cc)
target_include_directories(sim_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sim_bench PRIVATE tactus_sim tactus_host_lib tactus_build_flags)
add_test(NAME bench.sim_figures COMMAND sim_bench --seconds 2 --check)
set_tests_properties(bench.sim_figures PROPERTIES TIMEOUT 600)
