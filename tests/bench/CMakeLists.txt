# Benchmarks: binaries that report figures (tables, --json). The tests that assert
# the figures run them with --check and fewer trials.
add_executable(contact_bench contact_bench.cc contact_crb.cc)
target_include_directories(contact_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(contact_bench PRIVATE tactus_core tactus_build_flags)
# 4000 trials in Release (docs/contact.md's figures); 1000 in the debug and sanitized builds,
# where the same checks hold (seeded) and 4000 took 220 s under ASan.
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  set(contact_trials 4000)
else()
  set(contact_trials 1000)
endif()
# The figures are the same in every build (seeded); the sanitized build, where they take a
# minute, leaves them to host-release (the unit tests run that code sanitized).
if(NOT TACTUS_SANITIZE)
  add_test(NAME bench.contact_figures COMMAND contact_bench --trials ${contact_trials} --check)
  set_tests_properties(bench.contact_figures PROPERTIES TIMEOUT 600)
endif()

add_executable(motion_bench motion_bench.cc)
target_include_directories(motion_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(motion_bench PRIVATE tactus_core tactus_build_flags)
add_test(NAME bench.motion_figures COMMAND motion_bench --cases 100000 --check)
set_tests_properties(bench.motion_figures PROPERTIES TIMEOUT 600)

find_package(benchmark REQUIRED)
add_executable(motion_gbench motion_gbench.cc)
target_include_directories(motion_gbench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(motion_gbench PRIVATE tactus_core benchmark::benchmark tactus_build_flags)
add_executable(surface_gbench surface_gbench.cc)
target_include_directories(surface_gbench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(surface_gbench PRIVATE tactus_model benchmark::benchmark tactus_build_flags)

add_executable(sim_bench sim_bench.cc)
target_include_directories(sim_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sim_bench PRIVATE tactus_harness tactus_sim tactus_host_lib tactus_build_flags)
if(NOT TACTUS_SANITIZE)
  add_test(NAME bench.sim_figures COMMAND sim_bench --seconds 2 --check)
  set_tests_properties(bench.sim_figures PROPERTIES TIMEOUT 600)
endif()

# Time-optimality of the one-axis profiles against an independent LP relaxation (GLPK).
find_library(GLPK_LIBRARY glpk REQUIRED)
add_executable(motion_minimality motion_minimality.cc)
target_include_directories(motion_minimality PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(motion_minimality PRIVATE tactus_core ${GLPK_LIBRARY} tactus_build_flags)
add_test(NAME bench.motion_minimality
         COMMAND motion_minimality --cases 6 --intervals 200 --max-gap 0.02 --check)
set_tests_properties(bench.motion_minimality PROPERTIES TIMEOUT 600)
# Issue 27's starts: braking towards a target between the two stops (one pulse).
add_test(NAME bench.motion_minimality_braking
         COMMAND motion_minimality --braking --cases 6 --intervals 200 --max-gap 0.02 --check)
set_tests_properties(bench.motion_minimality_braking PROPERTIES TIMEOUT 600)

# Property runs: randomised explorations (issue 10). Release only: a debug exploration is
# ~100 times slower.
add_library(tactus_property STATIC property/scenario.cc property/table.cc)
target_include_directories(tactus_property PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tactus_property PUBLIC tactus_host_lib tactus_host_files PRIVATE tactus_build_flags)
add_executable(explore_property explore_property.cc)
target_link_libraries(explore_property PRIVATE tactus_property tactus_build_flags)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_test(NAME bench.explore_property COMMAND explore_property --runs 200 --objects builtin --check --check-force)
  set_tests_properties(bench.explore_property PROPERTIES TIMEOUT 900)
  # 200 of the generator's shapes (issue 22): none above the hard limit, none that does not
  # terminate, no shaft point, none refused; the peak under 5.5 N (4.98 N the largest in 400).
  add_test(NAME bench.explore_property_generated
           COMMAND explore_property --runs 200 --objects generated --families --check --check-force
                   --check-peak 5.5)
  set_tests_properties(bench.explore_property_generated PROPERTIES TIMEOUT 900)
  add_test(NAME bench.explore_property_shards
           COMMAND ${CMAKE_COMMAND} -DPROPERTY=$<TARGET_FILE:explore_property>
                   -DDIR=${CMAKE_CURRENT_BINARY_DIR}/property-shards
                   -P ${PROJECT_SOURCE_DIR}/cmake/PropertyShards.cmake)
  set_tests_properties(bench.explore_property_shards PROPERTIES TIMEOUT 300)
endif()

# The wrist along a lean carried round a circle (docs/motion.md, "The wrist near upright").
add_executable(wrist_reach wrist_reach.cc)
target_include_directories(wrist_reach PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(wrist_reach PRIVATE tactus_robot tactus_core tactus_build_flags)

# The surface model against Open3D's screened Poisson on the same contacts (issue 24; Debian's
# libopen3d-dev). The ctest explores four planes of the sphere and compares on them.
find_package(Open3D REQUIRED)
add_executable(poisson_compare poisson_compare.cc)
target_include_directories(poisson_compare PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(poisson_compare PRIVATE tactus_model Open3D::Open3D tactus_build_flags)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  set(poisson_run ${CMAKE_CURRENT_BINARY_DIR}/poisson-run)
  add_test(NAME bench.poisson_compare
           COMMAND sh -c "rm -rf '${poisson_run}' && '$<TARGET_FILE:tactus>' explore --quiet \
--object sphere --planes 4 --out '${poisson_run}' && exec '$<TARGET_FILE:poisson_compare>' \
--depth 7 --check '${poisson_run}'")
  set_tests_properties(bench.poisson_compare PROPERTIES TIMEOUT 300)
endif()
