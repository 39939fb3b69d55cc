# tactus_common: status codes, math aliases and wire formats shared by firmware and host.
add_library(tactus_common STATIC status.cc host_link.cc pil_messages.cc fw_messages.cc omni_bridge.cc)
target_include_directories(tactus_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tactus_common PUBLIC Eigen3::Eigen tactus_build_flags)
tactus_core_rules(tactus_common)
