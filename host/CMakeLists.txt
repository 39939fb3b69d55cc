# The host app: the `tactus` command line. It uses the core only through its public API.
add_library(tactus_host_lib STATIC contact_log.cc explore_command.cc explore_run.cc object_command.cc pil_rig.cc
            object_files.cc
            run_folder.cc)
target_include_directories(tactus_host_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tactus_host_lib PUBLIC tactus_core tactus_sim PRIVATE tactus_build_flags)

add_executable(tactus main.cc)
target_link_libraries(tactus PRIVATE tactus_host_lib tactus_build_flags)
