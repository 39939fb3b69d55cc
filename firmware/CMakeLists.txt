add_subdirectory(core)
add_subdirectory(config)
if(TACTUS_TARGET_M7)
  add_subdirectory(boards/mps2_an500)
endif()
if(TACTUS_TARGET_M7)
  # The firmware-in-the-loop image: the Controller and the simulated rig on the M7.
  tactus_firmware_image(fil_explore_m7 SOURCES fil/fil_main.cc LIBRARIES tactus_harness tactus_sim tactus_core)
endif()
if(TACTUS_TARGET_M7)
  tactus_firmware_image(uart_echo_probe EXCLUDE_FROM_ALL SOURCES fil/uart_echo_probe.cc)
endif()
if(TACTUS_TARGET_M7)
  # The processor-in-the-loop image: the Controller on the M7, its devices on the host.
  tactus_firmware_image(pil_explore_m7 SOURCES pil/pil_main.cc LIBRARIES tactus_fw_node tactus_robot tactus_core)
endif()

# The firmware node: the Controller with its devices and the host link (heap-free; the
# co-processor's build runs it in tests, tactus-fw on Linux).
add_library(tactus_fw_node STATIC node/fw_node.cc)
target_link_libraries(tactus_fw_node PUBLIC tactus_core tactus_drivers PRIVATE tactus_build_flags)
if(NOT TACTUS_TARGET_M7)
  # tactus_config_file: the run's parameters (config/parameters.h) read from TOML, for tactus-fw
  # and tactus alike (Linux: toml++, Debian's libtomlplusplus-dev; not in the core).
  find_package(tomlplusplus REQUIRED)
  add_library(tactus_config_file STATIC linux/config_file.cc)
  target_include_directories(tactus_config_file PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(tactus_config_file PUBLIC tactus_robot tomlplusplus::tomlplusplus
                        PRIVATE tactus_build_flags)
  # tactus-fw: the node as a Linux process (firmware/linux/fw_main.cc), next to tactus.
  add_executable(tactus-fw linux/fw_main.cc)
  target_link_libraries(tactus-fw PRIVATE tactus_fw_node tactus_hal_linux tactus_robot tactus_config_file
                        tactus_build_flags)
  set_target_properties(tactus-fw PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/host)
endif()
