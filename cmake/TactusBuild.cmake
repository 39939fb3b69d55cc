# Build flags and helpers shared by every target.

# Warnings as errors on every preset. Third-party headers (Eigen, GoogleTest) come in as
# system includes and are exempt.
add_library(tactus_build_flags INTERFACE)
target_compile_options(tactus_build_flags INTERFACE
  -Wall -Wextra -Wshadow -Wdouble-promotion -Wconversion -Wsign-conversion -Wnon-virtual-dtor
  -Wcast-align -Wnull-dereference -Werror)
# errno is never read; without this every sqrt carries a library-call fallback.
target_compile_options(tactus_build_flags INTERFACE -fno-math-errno)

if(TACTUS_SANITIZE)
  target_compile_options(tactus_build_flags INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(tactus_build_flags INTERFACE -fsanitize=address,undefined)
endif()

if(TACTUS_FUZZ)
  # Preset fuzz (clang): every target carries the fuzzer's coverage and the sanitizers;
  # only the harnesses in tests/fuzz/ link the fuzzer's main.
  target_compile_options(tactus_build_flags INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(tactus_build_flags INTERFACE -fsanitize=address,undefined)
endif()

if(TACTUS_TARGET_M7)
  # The core must not pull in the C library's heap: -fno-exceptions/-fno-rtti come from
  # the toolchain file; tactus_firmware_image checks the linked image.
  target_compile_definitions(tactus_build_flags INTERFACE EIGEN_NO_IO EIGEN_DONT_VECTORIZE)
  # Each function's stack frame (.su) and its call graph with the frames (.ci) next to its
  # object: tests/target/stack-bound adds them up along the deepest path (docs/target.md).
  target_compile_options(tactus_build_flags INTERFACE -fstack-usage -fcallgraph-info=su)
else()
  # Host builds of the core can turn Eigen's own allocation check on at run time
  # (tests/unit/no_allocation_test.cc); defined everywhere so every TU agrees.
  target_compile_definitions(tactus_build_flags INTERFACE EIGEN_RUNTIME_NO_MALLOC)
endif()

# The rules of the core: no exceptions, no RTTI on every build of it.
function(tactus_core_rules target)
  target_compile_options(${target} PRIVATE -fno-exceptions -fno-rtti)
endfunction()

if(TACTUS_TARGET_M7)
  # tactus_firmware_image(NAME SOURCES ... LIBRARIES ... [EXCLUDE_FROM_ALL])
  # A bootable mps2-an500 image. The link is followed by a check that fails the build
  # when the image holds any heap or exception machinery (cmake/CheckNoHeap.cmake).
  function(tactus_firmware_image name)
    cmake_parse_arguments(ARG "EXCLUDE_FROM_ALL" "" "SOURCES;LIBRARIES" ${ARGN})
    if(ARG_EXCLUDE_FROM_ALL)
      add_executable(${name} EXCLUDE_FROM_ALL ${ARG_SOURCES})
    else()
      add_executable(${name} ${ARG_SOURCES})
    endif()
    set_target_properties(${name} PROPERTIES SUFFIX ".elf")
    target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES} tactus_board_mps2_an500 tactus_build_flags)
    target_link_options(${name} PRIVATE
      -T${PROJECT_SOURCE_DIR}/firmware/boards/mps2_an500/mps2_an500.ld
      -Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map -Wl,--cref)
    add_custom_command(TARGET ${name} POST_BUILD
      COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DIMAGE=$<TARGET_FILE:${name}>
              -DMAP=$<TARGET_FILE_DIR:${name}>/${name}.map
              -P ${PROJECT_SOURCE_DIR}/cmake/CheckNoHeap.cmake
      COMMAND ${CMAKE_SIZE} $<TARGET_FILE:${name}>
      VERBATIM)
  endfunction()
endif()
