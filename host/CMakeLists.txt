# The host app: the `tactus` command line. It uses the core only through its public API.
# The rig side of the host (runs, logs, objects): also what the tests and fuzzers link.
add_library(tactus_host_lib STATIC ati_board.cc contact_log.cc explore_run.cc skill_script.cc pil_rig.cc loopback_rig.cc run_journal.cc background_writer.cc object_files.cc
            run_folder.cc shadow_filter.cc mcap_writer.cc ros2_messages.cc run_mcap.cc live_view.cc
            mesh_import.cc mcap_reader.cc)
target_include_directories(tactus_host_lib PUBLIC ${PROJECT_SOURCE_DIR})
# Object meshes other than STL (OBJ, PLY, glTF) are read through Assimp.
find_package(assimp REQUIRED)
# run.mcap's chunks are zstd-compressed (Debian's libzstd-dev); the live view is a WebSocket
# server on Boost.Asio and Boost.Beast (header-only, Debian's libboost-dev), its messages
# JSON (nlohmann).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET GLOBAL libzstd)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
# GCC 12 at -O3 reports -Wnull-dereference inside Asio's scheduler and nlohmann's accessors
# once they are inlined into live_view.cc (their headers', not ours): off for that file only.
set_source_files_properties(live_view.cc PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
target_link_libraries(tactus_host_lib PUBLIC tactus_core tactus_harness tactus_sim tactus_hal_linux
                      PRIVATE assimp::assimp PkgConfig::ZSTD Boost::headers nlohmann_json::nlohmann_json
                              Threads::Threads tactus_build_flags)

# The files the host reads: the TOML configuration and run folders (small, so the fuzzers
# link them without the model).
add_library(tactus_host_files STATIC config.cc run_reader.cc)
target_include_directories(tactus_host_files PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tactus_host_files PUBLIC tactus_host_lib tactus_config_file
                      PRIVATE tactus_build_flags)

# The model: contours, loft, fits, metrics against the simulated truth, export (Assimp);
# reading run folders back; the paper's verification (it fits spheres).
add_library(tactus_model STATIC model/mesh.cc model/mesh_distance.cc model/loft.cc model/fit.cc
            model/surface_model.cc model/coverage.cc
            model/metrics.cc model/topology.cc model/mesh_inside.cc model/export.cc model_files.cc verify.cc
            calibrate.cc teleop.cc)
target_include_directories(tactus_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tactus_model PUBLIC tactus_host_lib tactus_host_files tactus_harness tactus_sim
                      PRIVATE assimp::assimp tactus_build_flags)

# The report: SVG plots and one HTML page whose 3-D view is three.js, bundled by esbuild
# from host/report/node_modules (scripts/bootstrap runs npm ci there) and embedded.
set(viewer_bundle ${CMAKE_CURRENT_BINARY_DIR}/report_viewer.bundle.js)
set(viewer_source ${CMAKE_CURRENT_BINARY_DIR}/report_viewer.cc)
add_custom_command(
  OUTPUT ${viewer_source}
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report/node_modules/.bin/esbuild
          ${CMAKE_CURRENT_SOURCE_DIR}/report/viewer.js --bundle --minify --format=iife
          --target=es2020 --log-level=warning --outfile=${viewer_bundle}
  COMMAND ${CMAKE_COMMAND} -DIN=${viewer_bundle} -DOUT=${viewer_source} -DNAME=kViewerScript
          -DNAMESPACE=tactus::host::report -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/report/viewer.js ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
          ${CMAKE_CURRENT_SOURCE_DIR}/report/package-lock.json
  COMMENT "Bundling the report's 3-D view (three.js) with esbuild"
  VERBATIM)
add_library(tactus_report STATIC report/report.cc report/svg_plot.cc ${viewer_source})
target_include_directories(tactus_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tactus_report PUBLIC tactus_model PRIVATE tactus_build_flags)

# The commands.
add_executable(tactus main.cc ati_command.cc cli_args.cc live_option.cc explore_command.cc object_command.cc replay_command.cc
               verify_command.cc report_command.cc calibrate_command.cc teleop_command.cc
               export_command.cc peer_command.cc)
target_link_libraries(tactus PRIVATE tactus_host_lib tactus_model tactus_report tactus_build_flags)
