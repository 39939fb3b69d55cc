# The fuzz preset builds and runs only the libFuzzer harnesses.
if(TACTUS_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

# Core tests: one set of test bodies, run under GoogleTest on the host and under
# minitest on the Cortex-M7 (QEMU). See tests/support/test.h.
set(TACTUS_CORE_TEST_SOURCES
  unit/common/host_link_test.cc
  unit/config/robot_test.cc
  unit/config/parameters_test.cc
  unit/common/fw_messages_test.cc
  unit/contact/conditioning_test.cc
  unit/controller_test.cc
  unit/contact/friction_test.cc
  unit/contact/solvers_test.cc
  unit/drivers/ati_netcan_test.cc
  unit/drivers/mxt_test.cc
  unit/drivers/omni_bridge_test.cc
  unit/explore/back_off_test.cc
  unit/explore/contact_checks_test.cc
  unit/explore/contact_recorder_test.cc
  unit/explore/dwell_test.cc
  unit/explore/explorer_test.cc
  unit/explore/escape_test.cc
  unit/explore/recovery_test.cc
  unit/explore/follow_test.cc
  unit/explore/guarded_move_test.cc
  unit/explore/host_mission_test.cc
  unit/explore/force_loop_test.cc
  unit/explore/lean_test.cc
  unit/explore/plane_planner_test.cc
  unit/explore/plane_sweep_test.cc
  unit/explore/route_test.cc
  unit/explore/press_test.cc
  unit/explore/skill_configs_test.cc
  unit/explore/sweep_mission_test.cc
  unit/explore/top_probe_test.cc
  unit/explore/transit_test.cc
  unit/explore/transitions_test.cc
  unit/kinematics/kinematics_test.cc
  unit/node/fw_node_test.cc
  unit/motion/jerk_profile_test.cc
  unit/motion/profile_stretch_test.cc
  unit/motion/pose_generator_test.cc
  unit/motion/trajectory_generator_test.cc
  unit/safety/force_guard_test.cc
  unit/safety/supervisor_test.cc
  unit/safety/trapped_release_test.cc
  unit/teleop/teleop_skill_test.cc)

if(TACTUS_TARGET_M7)
  add_library(tactus_minitest STATIC support/minitest.cc support/minitest_main.cc)
  target_compile_definitions(tactus_minitest PUBLIC TACTUS_MINITEST)
  target_include_directories(tactus_minitest PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(tactus_minitest PUBLIC tactus_board_mps2_an500 PRIVATE tactus_build_flags)

  tactus_firmware_image(core_tests_m7
    SOURCES ${TACTUS_CORE_TEST_SOURCES}
    LIBRARIES tactus_fw_node tactus_core tactus_drivers tactus_harness tactus_sim tactus_minitest)
  add_test(NAME m7.core_tests COMMAND core_tests_m7)
  set_tests_properties(m7.core_tests PROPERTIES TIMEOUT 300)

  # The instruction counter itself, against loops of known length.
  tactus_firmware_image(counter_tests_m7 SOURCES target/instruction_counter_test.cc LIBRARIES tactus_minitest)
  add_test(NAME m7.instruction_counter COMMAND counter_tests_m7)

  # Instruction budgets: deterministic under -icount, so a regression test.
  tactus_firmware_image(contact_budget_m7
    SOURCES target/contact_budget_test.cc
    LIBRARIES tactus_core tactus_minitest)
  add_test(NAME m7.contact_budget COMMAND contact_budget_m7)

  # A report, not a test: instructions per trajectory-generator update (docs/motion.md).
  tactus_firmware_image(motion_cost_m7 SOURCES target/motion_cost.cc LIBRARIES tactus_core tactus_minitest)

  # Firmware in the loop (firmware/fil/): the bottle's whole exploration on the M7 with every
  # control step within issue 9's budget of 20,000 instructions (docs/target.md, ~5 s), and
  # its first three planes on the host giving the same transitions and contacts.
  set(fil_budget 20000)  # instructions one Controller::Step may take (m7.fil_budget)
  set(TACTUS_FIL_HOST_TWIN "${PROJECT_SOURCE_DIR}/build/host-release/tests/fil_host"
      CACHE FILEPATH "The host build's fil_host, for m7.fil_equivalence")
  add_test(NAME m7.fil_budget
    COMMAND ${CMAKE_COMMAND} -DQEMU=${PROJECT_SOURCE_DIR}/tests/target/qemu-m7
            -DIMAGE=$<TARGET_FILE:fil_explore_m7> -DOUT=${CMAKE_BINARY_DIR}/fil_budget.txt
            -DPLANES=99 -DMIN_PLANES=20 -DSTEPS=400000 -DBUDGET=${fil_budget} -P ${PROJECT_SOURCE_DIR}/cmake/RunFil.cmake)
  add_test(NAME m7.fil_equivalence
    COMMAND ${CMAKE_COMMAND} -DQEMU=${PROJECT_SOURCE_DIR}/tests/target/qemu-m7
            -DIMAGE=$<TARGET_FILE:fil_explore_m7> -DOUT=${CMAKE_BINARY_DIR}/fil_equivalence.txt
            -DPLANES=3 -DHOST_TWIN=${TACTUS_FIL_HOST_TWIN} -P ${PROJECT_SOURCE_DIR}/cmake/RunFil.cmake)
  set_tests_properties(m7.fil_budget m7.fil_equivalence PROPERTIES TIMEOUT 300)

  # The control step's worst-case stack from GCC's call graphs (docs/target.md), bounded.
  add_test(NAME m7.stack_bound
    COMMAND ${PROJECT_SOURCE_DIR}/tests/target/stack-bound --max 8192 ${CMAKE_BINARY_DIR})

  # Processor in the loop (firmware/pil/): the Controller on the M7 in QEMU, the rig in the
  # host's tactus, every step over the emulated UART; one plane of the cylinder must
  # complete (about a minute: the UART moves ~10 kB/s).
  set(tactus_host "${PROJECT_SOURCE_DIR}/build/host-release/host/tactus")
  add_test(NAME m7.pil_explore
    COMMAND sh -c "test -x '${tactus_host}' || { echo 'm7.pil_explore: ${tactus_host} is missing: build the host-release preset first'; exit 1; }; exec '${tactus_host}' explore --rig qemu --image '$<TARGET_FILE:pil_explore_m7>' --object cylinder --planes 1 --out '${CMAKE_BINARY_DIR}/pil-run' --quiet")
  set_tests_properties(m7.pil_explore PROPERTIES TIMEOUT 600)

  # The no-heap check must bite: an image that allocates may not build.
  tactus_firmware_image(alloc_probe_m7 EXCLUDE_FROM_ALL SOURCES target/alloc_probe.cc)
  add_test(NAME m7.no_heap_check_bites
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DTARGET=alloc_probe_m7
            "-DEXPECT=tactus: forbidden symbol.*(malloc|_Znwj)"
            -P ${PROJECT_SOURCE_DIR}/cmake/ExpectBuildFailure.cmake)
  # Builds in the same tree: keep it apart from tests that read build outputs.
  set_tests_properties(m7.no_heap_check_bites PROPERTIES RUN_SERIAL TRUE TIMEOUT 300)
else()
  find_package(GTest REQUIRED)
  include(GoogleTest)

  add_executable(core_tests ${TACTUS_CORE_TEST_SOURCES})
  target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(core_tests PRIVATE tactus_fw_node tactus_core tactus_drivers tactus_harness tactus_sim GTest::gtest_main tactus_build_flags)
  gtest_discover_tests(core_tests TEST_PREFIX "host." DISCOVERY_TIMEOUT 60)

  add_subdirectory(bench)

  # The simulated rig (hal/sim), host side.
  add_executable(sim_tests unit/sim/ft_sensor_sim_test.cc unit/sim/objects_test.cc
                           unit/sim/shape_generator_test.cc unit/sim/scene_check_test.cc
                           unit/sim/rig_devices_test.cc unit/sim/ati_netcan_sim_test.cc
                           unit/sim/tilted_tool_test.cc
                           unit/linux/udp_port_test.cc unit/linux/unix_port_test.cc unit/linux/rt_loop_test.cc
                           unit/linux/serial_port_test.cc unit/linux/can_link_test.cc)
  target_include_directories(sim_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(sim_tests PRIVATE tactus_harness tactus_sim tactus_hal_linux tactus_host_lib GTest::gtest_main
                        tactus_build_flags)

  # The property runs' table and its merge (tests/bench/property).
  add_executable(property_tests unit/property/table_test.cc)
  target_link_libraries(property_tests PRIVATE tactus_property GTest::gtest_main tactus_build_flags)
  gtest_discover_tests(property_tests TEST_PREFIX "host." DISCOVERY_TIMEOUT 60)

  # The generator's shapes where the explorer broke before (issue 22), end to end.
  add_executable(generated_shapes_tests integration/generated_shapes_test.cc)
  target_link_libraries(generated_shapes_tests PRIVATE tactus_property GTest::gtest_main
                        tactus_build_flags)
  gtest_discover_tests(generated_shapes_tests TEST_PREFIX "host." DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 900)

  # The main job end to end on the simulated rig.
  add_executable(explore_tests integration/explore_test.cc integration/host_mission_test.cc)
  target_include_directories(explore_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(explore_tests PRIVATE tactus_host_lib GTest::gtest_main tactus_build_flags)
  target_compile_definitions(explore_tests PRIVATE TACTUS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  gtest_discover_tests(explore_tests TEST_PREFIX "host." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  gtest_discover_tests(sim_tests TEST_PREFIX "host." DISCOVERY_TIMEOUT 60)

  # The host twin of the firmware-in-the-loop image (the m7 preset's equivalence test runs it).
  add_executable(fil_host fil/fil_host.cc)
  target_include_directories(fil_host PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fil_host PRIVATE tactus_harness tactus_sim tactus_build_flags)

  # The host app.
  add_executable(host_tests unit/host/contact_log_test.cc unit/host/model_mesh_test.cc
                 unit/host/model_build_test.cc unit/host/run_reader_test.cc
                 unit/host/verify_test.cc unit/host/mcap_writer_test.cc unit/host/ros2_messages_test.cc unit/host/live_view_test.cc unit/host/mesh_import_test.cc unit/host/config_test.cc unit/host/ati_board_test.cc
                 unit/host/calibrate_test.cc unit/host/teleop_test.cc unit/host/run_journal_test.cc
                 unit/host/shadow_filter_test.cc unit/host/skill_script_test.cc unit/host/svg_plot_test.cc
                 unit/host/model_topology_test.cc unit/host/surface_model_test.cc)
  target_include_directories(host_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(host_tests PRIVATE tactus_host_lib tactus_model tactus_report PkgConfig::ZSTD Boost::headers
                        GTest::gtest_main tactus_build_flags)
  # The live view's test talks to it with Boost.Beast's client (see host/CMakeLists.txt).
  find_package(Boost 1.74 REQUIRED)
  set_source_files_properties(unit/host/live_view_test.cc PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
  gtest_discover_tests(host_tests TEST_PREFIX "host." DISCOVERY_TIMEOUT 60)
  set(expect ${PROJECT_SOURCE_DIR}/cmake/ExpectCommand.cmake)
  add_test(NAME cli.missing_log COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:tactus>;contact;no-such.csv"
           -DEXPECT_RC=2 "-DEXPECT=tactus: cannot open 'no-such.csv'" -P ${expect})
  add_test(NAME cli.unknown_solver COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:tactus>;contact;--solver;magic;x.csv" -DEXPECT_RC=2
           "-DEXPECT=unknown solver 'magic'" -P ${expect})
  add_test(NAME cli.explore_unknown_object COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:tactus>;explore;--object;teapot;--out;cli-unknown" -DEXPECT_RC=2
           "-DEXPECT=unknown object 'teapot'" -P ${expect})
  # A generated object: written from its seed (and read back by the STL loader when explored),
  # refused with one line for a bad name.
  add_test(NAME cli.object_generated COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:tactus>;object;generated:mug:3;--stl;${CMAKE_BINARY_DIR}/generated-mug.stl"
           -DEXPECT_RC=0 "-DEXPECT=generated mug .seed 3., [0-9]+ triangles" -P ${expect})
  add_test(NAME cli.object_generated_bad_family COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:tactus>;object;generated:teapot:3;--stl;x.stl" -DEXPECT_RC=2
           "-DEXPECT=unknown shape family .teapot. .mug, bowl" -P ${expect})
  add_test(NAME cli.object_generated_bad_seed COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:tactus>;explore;--object;generated:mug:x;--out;cli-gen" -DEXPECT_RC=2
           "-DEXPECT=generated:SEED or generated:FAMILY:SEED" -P ${expect})
  add_test(NAME cli.explore_bad_profile COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:tactus>;explore;--object;${PROJECT_SOURCE_DIR}/tests/data/bad_profile.csv;--out;cli-bad"
           -DEXPECT_RC=2 "-DEXPECT=bad_profile.csv:4: z must increase" -P ${expect})
  file(WRITE ${CMAKE_BINARY_DIR}/open_mesh.stl "solid o\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 10 0 0\nvertex 0 10 0\nendloop\nendfacet\nendsolid o\n")
  add_test(NAME cli.explore_open_stl COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:tactus>;explore;--object;${CMAKE_BINARY_DIR}/open_mesh.stl;--out;cli-open"
           -DEXPECT_RC=2 "-DEXPECT=open_mesh.stl: not closed" -P ${expect})
  add_test(NAME cli.explore_bad_at COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:tactus>;explore;--at;450;--out;cli-at" -DEXPECT_RC=2
           "-DEXPECT=--at wants X,Y" -P ${expect})
  add_test(NAME cli.explore_qemu_without_image COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:tactus>;explore;--rig;qemu;--image;no-such.elf;--out;cli-pil" -DEXPECT_RC=2
           "-DEXPECT=image 'no-such.elf' is missing" -P ${expect})
  add_test(NAME cli.explore_qemu_elsewhere COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:tactus>;explore;--rig;qemu;--at;400,0;--out;cli-pil" -DEXPECT_RC=2
           "-DEXPECT=--rig qemu explores the object at the default place" -P ${expect})
  add_test(NAME cli.explore_bad_planes COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:tactus>;explore;--planes;0;--out;cli-planes" -DEXPECT_RC=2
           "-DEXPECT=--planes wants an integer from 1 to 96" -P ${expect})
  # The host's mission from a script (tactus explore --skills, docs/host.md): every skill of
  # the example ends as it should; a bad line is refused with the file and line; a skill the
  # core refuses (out of the workspace) stops the run with its number and line.
  add_test(NAME cli.explore_skills COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:tactus>;explore;--skills;${PROJECT_SOURCE_DIR}/tests/data/skills/bottle.skills;--out;${CMAKE_BINARY_DIR}/skills-run;--quiet"
           -DEXPECT_RC=0
           "-DEXPECT=11 of 11 skills ended: 7 arrived, 3 touched, 1 missed.*complete, 0 planes, 3 contacts"
           -P ${expect})
  # 61 touches round the bottle: no loft (no planes), the surface model's mesh and metrics alone.
  add_test(NAME cli.explore_skills_survey COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:tactus>;explore;--skills;${PROJECT_SOURCE_DIR}/tests/data/skills/bottle_ring.skills;--out;${CMAKE_BINARY_DIR}/skills-survey;--quiet"
           -DEXPECT_RC=0
           "-DEXPECT=the surface model alone .surface.stl.: chamfer 1.[0-9]+ mm.*191 of 191 skills ended: 130 arrived, 61 touched.*61 contacts"
           -P ${expect})
  add_test(NAME cli.explore_skills_bad_line COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:tactus>;explore;--skills;${PROJECT_SOURCE_DIR}/tests/data/skills/bad_direction.skills;--out;cli-skills"
           -DEXPECT_RC=2 "-DEXPECT=bad_direction.skills:3: a touch's direction is zero" -P ${expect})
  file(WRITE ${CMAKE_BINARY_DIR}/far.skills "move 370 0 60\nmove 900 0 60\n")
  add_test(NAME cli.explore_skills_refused COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:tactus>;explore;--skills;${CMAKE_BINARY_DIR}/far.skills;--out;${CMAKE_BINARY_DIR}/skills-far;--quiet"
           -DEXPECT_RC=1 "-DEXPECT=1 of 2 skills ended: 1 arrived; stopped: the core refused skill 2 .line 2." -P ${expect})
  add_test(NAME cli.explore_skills_qemu COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:tactus>;explore;--rig;qemu;--skills;x.skills;--out;cli-skills"
           -DEXPECT_RC=2 "-DEXPECT=--skills runs with --rig sim or loopback" -P ${expect})
  add_test(NAME cli.explore_help COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:tactus>;explore;--help"
           -DEXPECT_RC=0 "-DEXPECT=Usage: tactus explore.*--object" -P ${expect})
  add_test(NAME cli.replay_missing COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:tactus>;replay;no-such-run" -DEXPECT_RC=2
           "-DEXPECT=cannot open 'no-such-run/summary.json'" -P ${expect})
  file(WRITE ${CMAKE_BINARY_DIR}/truncated-run/summary.json "{\"object\": \"bottle\", \"seed\": 1}\n")
  file(WRITE ${CMAKE_BINARY_DIR}/truncated-run/contacts.csv
       "timestamp_s,x_mm,y_mm,z_mm,nx,ny,nz,normal_force_N,deformation_mm,stiffness_N_per_m,plane,point_sigma_mm,status,surface_error_mm,shaft_touching\n1.0,450,32,12,0,1,0,1.6,0.7,2000,0,2,ok,0.05,0\n1.1,450,32\n")
  # A last line without its newline is a record cut by a crash: skipped, and said.
  file(WRITE ${CMAKE_BINARY_DIR}/cut-run/summary.json "{\"object\": \"bottle\", \"seed\": 1, \"partial\": true}\n")
  file(WRITE ${CMAKE_BINARY_DIR}/cut-run/contacts.csv
       "timestamp_s,x_mm,y_mm,z_mm,nx,ny,nz,normal_force_N,deformation_mm,stiffness_N_per_m,plane,point_sigma_mm,status,surface_error_mm,shaft_touching\n1.0,450,32,12,0,1,0,1.6,0.7,2000,0,2,ok,0.05,0\n1.1,450,32")
  add_test(NAME cli.replay_cut_record COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:tactus>;replay;${CMAKE_BINARY_DIR}/cut-run;--out;${CMAKE_BINARY_DIR}/cut-out"
           -DEXPECT_RC=2 "-DEXPECT=a record cut short.*did not finish.*1 contacts were on disk" -P ${expect})
  add_test(NAME cli.replay_truncated COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:tactus>;replay;${CMAKE_BINARY_DIR}/truncated-run;--out;${CMAKE_BINARY_DIR}/truncated-out"
           -DEXPECT_RC=2 "-DEXPECT=contacts.csv:3: 3 fields, the header has 15" -P ${expect})
  add_test(NAME cli.replay_wrote_nothing COMMAND sh -c "! test -e '${CMAKE_BINARY_DIR}/truncated-out'")
  set_tests_properties(cli.replay_wrote_nothing PROPERTIES DEPENDS cli.replay_truncated)
  add_test(NAME cli.config_unknown_key COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:tactus>;--set;model.segmnts=3;config;--dump" -DEXPECT_RC=2
           "-DEXPECT=unknown key 'model.segmnts'" -P ${expect})
  add_test(NAME cli.config_dump COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:tactus>;--set;explore.object=cone;config;--dump" -DEXPECT_RC=0
           "-DEXPECT=object = \"cone\"" -P ${expect})
  # docs/host.md lists every configuration key as `tactus config --dump` prints it.
  add_test(NAME config.doc_lists_every_key
           COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/integration/config_doc.py
                   $<TARGET_FILE:tactus> ${PROJECT_SOURCE_DIR}/docs/host.md)
  # calibrate saves a configuration that explore then reads and uses (1,000 metric samples,
  # not 20,000: the one-plane run's surface model is far from most of the true surface, and
  # the metrics' distances took over 5 minutes under the sanitizers; 66 s with these).
  add_test(NAME cli.calibrate_then_explore
           COMMAND sh -c "'$<TARGET_FILE:tactus>' calibrate --save '${CMAKE_BINARY_DIR}/calibrated.toml' && grep -q '^valid = true' '${CMAKE_BINARY_DIR}/calibrated.toml' && '$<TARGET_FILE:tactus>' --config '${CMAKE_BINARY_DIR}/calibrated.toml' --set model.samples=1000 explore --planes 1 --quiet --out '${CMAKE_BINARY_DIR}/calibrated-run'")
  # A stylus row whose orientation is not a unit quaternion: named by file and line, exit 2.
  add_test(NAME cli.teleop_bad_orientation
           COMMAND sh -c "printf 'timestamp_s,x_mm,y_mm,z_mm,grey,white,qw,qx,qy,qz\\n0.1,0,0,0,0,0,1,0,0,0\\n0.2,0,0,0,1,0,0.5,0,0,0\\n' > '${CMAKE_BINARY_DIR}/bad-stylus.csv'; out=$('$<TARGET_FILE:tactus>' teleop --stylus '${CMAKE_BINARY_DIR}/bad-stylus.csv' --out '${CMAKE_BINARY_DIR}/bad-teleop' 2>&1); rc=$?; echo \"$out\"; test $rc -eq 2 && echo \"$out\" | grep -q 'bad-stylus.csv:3: the orientation is not a unit quaternion'")
  add_test(NAME cli.help COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:tactus>;--help" -DEXPECT_RC=0
           "-DEXPECT=usage: tactus .*explore.*teleop" -P ${expect})
  add_test(NAME cli.unknown_option COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:tactus>;replay;run;--bogus" -DEXPECT_RC=2
           "-DEXPECT=tactus replay: The following argument was not expected: --bogus" -P ${expect})

  # The default bottle run's model (issue 7's bounds), read by admesh, assimp and the
  # Khronos glTF validator (tests/integration/check_model_files.py). Release only: the
  # debug exploration takes most of a minute (the model code's unit tests run everywhere).
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_test(NAME model.explore_bottle
           COMMAND $<TARGET_FILE:tactus> explore --quiet --out ${CMAKE_BINARY_DIR}/model-run)
  set_tests_properties(model.explore_bottle PROPERTIES FIXTURES_SETUP bottle_run)
  add_test(NAME model.bottle_files
           COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/integration/check_model_files.py
                   ${CMAKE_BINARY_DIR}/model-run --chamfer 0.3 --hausdorff 1.5 --volume 1
                   --js ${PROJECT_SOURCE_DIR}/tests/js)
  set_tests_properties(model.bottle_files PROPERTIES FIXTURES_REQUIRED bottle_run)
  # The run's MCAP through Foxglove's own reader (@mcap/core, tests/js/read_mcap.mjs).
  add_test(NAME model.bottle_mcap COMMAND node ${PROJECT_SOURCE_DIR}/tests/js/read_mcap.mjs
                                          ${CMAKE_BINARY_DIR}/model-run)
  set_tests_properties(model.bottle_mcap PROPERTIES FIXTURES_REQUIRED bottle_run)
  # The live view (issue 26): Foxglove's WebSocket client subscribed to a 60 s run in real
  # time gets the first wrench within 100 ms and no gap over 50 ms. Serial: it runs against
  # the wall clock.
  add_test(NAME model.live_view
           COMMAND node ${PROJECT_SOURCE_DIR}/tests/js/live_view.mjs $<TARGET_FILE:tactus>
                   ${CMAKE_BINARY_DIR}/live-run 60)
  add_test(NAME model.teleop_live
           COMMAND node ${PROJECT_SOURCE_DIR}/tests/js/live_view.mjs $<TARGET_FILE:tactus>
                   ${CMAKE_BINARY_DIR}/teleop-live 0 teleop)
  # replay --live plays the default run's run.mcap, 20 times its pace (11 s).
  add_test(NAME model.replay_live
           COMMAND node ${PROJECT_SOURCE_DIR}/tests/js/live_view.mjs $<TARGET_FILE:tactus>
                   ${CMAKE_BINARY_DIR}/model-run 20 replay)
  set_tests_properties(model.replay_live PROPERTIES FIXTURES_REQUIRED bottle_run)
  set_tests_properties(model.live_view model.teleop_live model.replay_live
                       PROPERTIES RUN_SERIAL TRUE TIMEOUT 180)
  # A run killed mid-way (SIGKILL) leaves an MCAP that reads to within 1 s of the kill.
  add_test(NAME model.mcap_after_sigkill
           COMMAND sh ${PROJECT_SOURCE_DIR}/tests/integration/check_mcap_cut.sh
                   $<TARGET_FILE:tactus> ${CMAKE_BINARY_DIR}/killed-run ${PROJECT_SOURCE_DIR}/tests/js)
  # The HTML report draws its 3-D view in headless Chromium, offline.
  add_test(NAME model.bottle_report COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/integration/check_report.py
                                            ${CMAKE_BINARY_DIR}/model-run)
  set_tests_properties(model.bottle_report PROPERTIES FIXTURES_REQUIRED bottle_run TIMEOUT 300)
  # export writes the model in one format; admesh reads the STL back as one closed part.
  add_test(NAME model.export_stl
           COMMAND sh -c "'$<TARGET_FILE:tactus>' export '${CMAKE_BINARY_DIR}/model-run' --format stl --out '${CMAKE_BINARY_DIR}/exported.stl' && admesh '${CMAKE_BINARY_DIR}/exported.stl' | grep -Eq 'Number of parts +: +1 ' && '$<TARGET_FILE:tactus>' export '${CMAKE_BINARY_DIR}/model-run' --format gltf --out '${CMAKE_BINARY_DIR}/exported.glb' && node '${PROJECT_SOURCE_DIR}/tests/js/validate_gltf.mjs' '${CMAKE_BINARY_DIR}/exported.glb'")
  set_tests_properties(model.export_stl PROPERTIES FIXTURES_REQUIRED bottle_run)
  add_test(NAME cli.export_bad_format COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:tactus>;export;somewhere;--format;dxf" -DEXPECT_RC=2
           "-DEXPECT=unknown format 'dxf'" -P ${expect})
  # replay rebuilds the same model and metrics from the folder alone.
  add_test(NAME model.replay_bottle
           COMMAND sh -c "'$<TARGET_FILE:tactus>' replay '${CMAKE_BINARY_DIR}/model-run' --out '${CMAKE_BINARY_DIR}/model-replay' && test -s '${CMAKE_BINARY_DIR}/model-replay/report.html' && python3 -c \"import json,sys; a=json.load(open(sys.argv[1])); b=json.load(open(sys.argv[2])); bad=[k for k in ('chamfer_mm','hausdorff_mm','p95_mm','volume_error_pct') if abs(a[k]-b[k]) > 1e-4*max(1.0,abs(a[k]))]; print('replay', {k: b[k] for k in ('chamfer_mm','hausdorff_mm','volume_error_pct')}); sys.exit(1 if bad or a['watertight'] != b['watertight'] else 0)\" '${CMAKE_BINARY_DIR}/model-run/metrics.json' '${CMAKE_BINARY_DIR}/model-replay/metrics.json'")
  set_tests_properties(model.replay_bottle PROPERTIES FIXTURES_REQUIRED bottle_run)
  # The paper's verification: within issue 7's bounds, and a tip 0.2 mm off its model caught.
  add_test(NAME verify.check COMMAND $<TARGET_FILE:tactus> verify --check --out ${CMAKE_BINARY_DIR}/verify)
  add_test(NAME verify.catches_a_wrong_tip COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:tactus>;verify;--check;--friction;0;--tip-error;0.2;--out;${CMAKE_BINARY_DIR}/verify-wrong-tip"
           -DEXPECT_RC=1 "-DEXPECT=OUTSIDE the bounds" -P ${expect})
  # The configuration's robot is the one verified: the lab file's 8 mm tip on its 130 mm shaft.
  add_test(NAME verify.lab_tool
           COMMAND sh -c "'$<TARGET_FILE:tactus>' --config '${CMAKE_SOURCE_DIR}/tests/data/config/lab.toml' verify --check --friction 0.3 --out '${CMAKE_BINARY_DIR}/verify-lab' && grep -q '\"true_radius\": 8[,}]' '${CMAKE_BINARY_DIR}/verify-lab/verify.json'")
  endif()

  if(NOT TACTUS_SANITIZE)
    # The loopback rig (issue 8): tactus-fw with the real drivers, `tactus peer` (the MELFA
    # controller on MXT, the ATI board on CAN over UDP) and tactus as separate processes in
    # real time. Two planes of the cylinder complete; lost or late MXT replies mid-run end in
    # a hold (arm timeout), never a jump (the simulated controller stops on one); a lost
    # sensor trips the F/T watchdog. Serial: they run against the wall clock, and up to
    # three times (cmake/ExpectCommand.cmake's ATTEMPTS): on a busy machine a stall can trip
    # a watchdog before the fault (1 run in 12 of late-mxt here, and once in CI).
    add_test(NAME loopback.two_planes COMMAND ${CMAKE_COMMAND}
             "-DCOMMAND=$<TARGET_FILE:tactus>;explore;--rig;loopback;--object;cylinder;--planes;2;--out;${CMAKE_BINARY_DIR}/loopback-run;--quiet"
             -DEXPECT_RC=0 "-DEXPECT=trip none; peer: .*arm_stopped=0.*complete, 2 planes"
             -DATTEMPTS=3 -P ${expect})
    foreach(fault lose-mxt late-mxt lose-can)
      set(trip arm_timeout)
      if(fault STREQUAL "lose-can")
        set(trip ft_timeout)
      endif()
      add_test(NAME loopback.${fault}_holds COMMAND ${CMAKE_COMMAND}
               "-DCOMMAND=$<TARGET_FILE:tactus>;explore;--rig;loopback;--object;cylinder;--planes;2;--fault;${fault}@3;--out;${CMAKE_BINARY_DIR}/loopback-${fault};--quiet"
               -DEXPECT_RC=1 "-DEXPECT=trip ${trip}; peer: .*arm_stopped=0" -DATTEMPTS=3
               -P ${expect})
    endforeach()
    # The arm's controller back after a lost link (issue 25): tactus-fw makes the MXT
    # handshake again, the hold stays latched until the operator's reset, and the run starts
    # again from where the arm is, never a jump. (Incomplete: a run with a trip is not.)
    add_test(NAME loopback.lose-mxt_comes_back COMMAND ${CMAKE_COMMAND}
             "-DCOMMAND=$<TARGET_FILE:tactus>;explore;--rig;loopback;--object;cylinder;--planes;1;--fault;lose-mxt@3-4;--operator-reset;2;--out;${CMAKE_BINARY_DIR}/loopback-back;--quiet"
             -DEXPECT_RC=1 "-DEXPECT=0 refused, 1 links lost, 1 handshakes again.*trip none; peer: .*arm_stopped=0.*INCOMPLETE, 1 planes"
             -DATTEMPTS=3 -P ${expect})
    # A lab's own robot (issue 25): tactus-fw and the simulated devices read one
    # configuration file with an arm, limits and tool other than the defaults (an RV-4FR, an
    # 8 mm tip 130 mm out); the contacts are right for that tool. (With the default robot in
    # tactus-fw against that rig the first touch drove the force to 81 N.)
    add_test(NAME loopback.lab_config COMMAND ${CMAKE_COMMAND}
             "-DCOMMAND=$<TARGET_FILE:tactus>;explore;--rig;loopback;--config;${PROJECT_SOURCE_DIR}/tests/data/config/lab.toml;--object;cylinder;--at;380,0;--planes;2;--out;${CMAKE_BINARY_DIR}/loopback-lab;--quiet"
             -DEXPECT_RC=0 "-DEXPECT=tactus-fw: RV-4FR, tip radius 8.00 mm at \\[0.0, 0.0, 130.0\\] mm, tool 0.085 kg.*trip none.*complete, 2 planes, [0-9]+ contacts, surface error RMS 0\\.0[0-9]* mm"
             -DATTEMPTS=3 -P ${expect})
    # Crash-safe logs (issue 10): the host killed with SIGKILL mid-run loses at most the
    # last 100 ms of records, its processes end with it, and replay reads the folder;
    # run.mcap reads to within 1 s of the kill (issue 26).
    # The host's mission over the link: the script's skills as kSkill frames to tactus-fw.
    add_test(NAME loopback.skills COMMAND ${CMAKE_COMMAND}
             "-DCOMMAND=$<TARGET_FILE:tactus>;explore;--rig;loopback;--skills;${PROJECT_SOURCE_DIR}/tests/data/skills/cap.skills;--out;${CMAKE_BINARY_DIR}/loopback-skills;--quiet"
             -DEXPECT_RC=0 "-DEXPECT=trip none; peer: .*arm_stopped=0.*2 of 2 skills ended: 1 arrived, 1 touched.*complete, 0 planes, 1 contacts"
             -DATTEMPTS=3 -P ${expect})
    # The F/T board's watchdog reset (status bit 0) from 2 s on: the run goes on (not
    # critical), and summary.json and a row of events.csv say so (issue 25).
    add_test(NAME loopback.ft-watchdog COMMAND ${CMAKE_COMMAND}
             "-DCOMMAND=$<TARGET_FILE:tactus>;explore;--rig;loopback;--object;cylinder;--planes;1;--fault;ft-watchdog@2;--out;${CMAKE_BINARY_DIR}/loopback-watchdog;--quiet"
             -DEXPECT_RC=0 "-DEXPECT=samples after a watchdog reset.*trip none.*the F/T board reset by its watchdog.*complete, 1 planes"
             -DATTEMPTS=3 -P ${expect})
    add_test(NAME loopback.ft-watchdog_in_events
             COMMAND sh -c "grep -q ',ft_watchdog_reset,none,' '${CMAKE_BINARY_DIR}/loopback-watchdog/events.csv' && grep -q '\"ft_watchdog_reset\": true' '${CMAKE_BINARY_DIR}/loopback-watchdog/summary.json'")
    set_tests_properties(loopback.ft-watchdog PROPERTIES RUN_SERIAL TRUE TIMEOUT 120)
    set_tests_properties(loopback.ft-watchdog_in_events PROPERTIES DEPENDS loopback.ft-watchdog)
    # The host link on Unix-domain datagram sockets (issue 25): the same run as two_planes.
    add_test(NAME loopback.unix_link COMMAND ${CMAKE_COMMAND}
             "-DCOMMAND=$<TARGET_FILE:tactus>;explore;--rig;loopback;--link;unix;--object;cylinder;--planes;2;--out;${CMAKE_BINARY_DIR}/loopback-unix;--quiet"
             -DEXPECT_RC=0 "-DEXPECT=trip none; peer: .*arm_stopped=0.*complete, 2 planes"
             -DATTEMPTS=3 -P ${expect})
    set_tests_properties(loopback.unix_link PROPERTIES RUN_SERIAL TRUE TIMEOUT 120)
    # tactus ati (issue 25): the board's identity and a new base ID over CAN in UDP, against
    # the peer's simulated board (written from the manual's tables).
    add_test(NAME ati.peer_board
             COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/integration/ati_peer.py $<TARGET_FILE:tactus>)
    set_tests_properties(ati.peer_board PROPERTIES RUN_SERIAL TRUE TIMEOUT 60)
    add_test(NAME loopback.sigkill_replay
             COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/integration/crash_safe.py
                     $<TARGET_FILE:tactus> ${CMAKE_BINARY_DIR}/loopback-killed
                     ${PROJECT_SOURCE_DIR}/tests/js)
    set_tests_properties(loopback.two_planes loopback.lose-mxt_holds loopback.late-mxt_holds
                         loopback.lose-can_holds loopback.sigkill_replay loopback.skills
                         loopback.lose-mxt_comes_back loopback.lab_config PROPERTIES RUN_SERIAL TRUE
                         TIMEOUT 120)
    # The fault matrix (issue 10): every component x failure at every phase through the
    # drivers and the node, in lock-step; it writes its table into docs/reliability.md.
    add_executable(fault_matrix faults/fault_matrix.cc)
    target_include_directories(fault_matrix PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(fault_matrix PRIVATE tactus_fw_node tactus_harness tactus_sim tactus_build_flags)
    add_test(NAME faults.matrix
             COMMAND fault_matrix --doc ${PROJECT_SOURCE_DIR}/docs/reliability.md)
    set_tests_properties(faults.matrix PROPERTIES TIMEOUT 600)
    # tactus-fw's clear errors for a set-up that cannot work.
    add_test(NAME cli.fw_unreachable_arm COMMAND ${CMAKE_COMMAND}
             "-DCOMMAND=$<TARGET_FILE:tactus-fw>;--can-udp;127.0.0.1:9;--host;127.0.0.1:9"
             -DEXPECT_RC=2 "-DEXPECT=cannot be reached from --device-bind 127.0.0.1" -P ${expect})
    add_test(NAME cli.fw_needs_a_sensor_bus COMMAND ${CMAKE_COMMAND}
             "-DCOMMAND=$<TARGET_FILE:tactus-fw>;--mxt;127.0.0.1:9;--host;127.0.0.1:9"
             -DEXPECT_RC=2 "-DEXPECT=give the F/T sensor's bus" -P ${expect})
    add_test(NAME cli.explore_bad_fault COMMAND ${CMAKE_COMMAND}
             "-DCOMMAND=$<TARGET_FILE:tactus>;explore;--rig;loopback;--fault;melt@1;--out;cli-fault"
             -DEXPECT_RC=2 "-DEXPECT=--fault wants lose-mxt@S" -P ${expect})
  endif()

  if(NOT TACTUS_SANITIZE)
    # The SocketCAN backend against a real kernel's CAN stack: a static program run in
    # Debian's kernel under qemu-system-x86_64 with vcan0 (tests/kernel/run-guest).
    add_executable(socketcan_guest kernel/socketcan_guest.cc)
    target_include_directories(socketcan_guest PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(socketcan_guest PRIVATE tactus_hal_linux tactus_drivers tactus_harness tactus_sim tactus_build_flags)
    target_link_options(socketcan_guest PRIVATE -static)
    add_test(NAME kernel.socketcan
             COMMAND ${PROJECT_SOURCE_DIR}/tests/kernel/run-guest $<TARGET_FILE:socketcan_guest>)
    set_tests_properties(kernel.socketcan PROPERTIES TIMEOUT 180)

    add_executable(no_allocation_test unit/no_allocation_test.cc)
    target_include_directories(no_allocation_test PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(no_allocation_test PRIVATE tactus_core tactus_host_lib GTest::gtest_main tactus_build_flags)
    gtest_discover_tests(no_allocation_test TEST_PREFIX "host." DISCOVERY_TIMEOUT 60)
  endif()
endif()
