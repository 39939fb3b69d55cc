# Board support for QEMU's mps2-an500 (Cortex-M7): reset and vectors, semihosting
# console and exit status, the SysTick instruction counter. An OBJECT library: its
# objects are always linked (the _sbrk guard must win over libnosys), and
# --gc-sections still drops whatever an image does not use.
add_library(tactus_board_mps2_an500 OBJECT
  instruction_counter.cc newlib_stubs.cc semihosting.cc startup.cc uart.cc)
target_include_directories(tactus_board_mps2_an500 PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tactus_board_mps2_an500 PRIVATE tactus_build_flags)
