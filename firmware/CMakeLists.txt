add_subdirectory(core)
if(TACTUS_TARGET_M7)
  add_subdirectory(boards/mps2_an500)
endif()
