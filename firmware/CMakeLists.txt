add_subdirectory(core)
if(TACTUS_TARGET_M7)
  add_subdirectory(boards/mps2_an500)
endif()
if(TACTUS_TARGET_M7)
  # The firmware-in-the-loop image: the Controller and the simulated rig on the M7.
  tactus_firmware_image(fil_explore_m7 SOURCES fil/fil_main.cc LIBRARIES tactus_sim tactus_core)
endif()
