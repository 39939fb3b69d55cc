# The host app: the `tactus` command line. It uses the core only through its public API.
# The rig side of the host (runs, logs, objects): also what the tests and fuzzers link.
add_library(tactus_host_lib STATIC contact_log.cc explore_run.cc pil_rig.cc object_files.cc
            run_folder.cc)
target_include_directories(tactus_host_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tactus_host_lib PUBLIC tactus_core tactus_sim PRIVATE tactus_build_flags)

# The model: contours, loft, fits, metrics against the simulated truth, export (Assimp);
# reading run folders back; the paper's verification (it fits spheres).
find_package(assimp REQUIRED)
add_library(tactus_model STATIC model/mesh.cc model/mesh_distance.cc model/loft.cc model/fit.cc
            model/metrics.cc model/export.cc model_files.cc run_reader.cc verify.cc
            mcap_writer.cc run_mcap.cc)
target_include_directories(tactus_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tactus_model PUBLIC tactus_host_lib tactus_sim
                      PRIVATE assimp::assimp tactus_build_flags)

# The commands.
add_executable(tactus main.cc explore_command.cc object_command.cc replay_command.cc
               verify_command.cc)
target_link_libraries(tactus PRIVATE tactus_host_lib tactus_model tactus_build_flags)
