cmake_minimum_required(VERSION 3.25)
project(tactus VERSION 0.1.0 DESCRIPTION "Blind haptic shape perception with a wrist F/T sensor"
        LANGUAGES C CXX ASM)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TACTUS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TACTUS_FUZZ "Build the libFuzzer harnesses (clang; tests/fuzz) and only their tests" OFF)
option(TACTUS_CCACHE "Compile through ccache when it is installed" ON)

# ccache, shared by every clone on the machine (docs/building.md): paths under the source
# tree are hashed relative to it and the build directory is not hashed, so a fresh clone
# elsewhere hits what another clone compiled. A miss only costs the compile. Not for the M7:
# its compiles write GCC's call graphs (-fcallgraph-info) for m7.stack_bound, which ccache
# does not keep, so a hit would leave them out.
if(TACTUS_CCACHE AND NOT TACTUS_TARGET_M7)
  find_program(TACTUS_CCACHE_PROGRAM ccache)
  if(TACTUS_CCACHE_PROGRAM)
    set(tactus_launcher ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
                        CCACHE_NOHASHDIR=1 ${TACTUS_CCACHE_PROGRAM})
    set(CMAKE_C_COMPILER_LAUNCHER ${tactus_launcher})
    set(CMAKE_CXX_COMPILER_LAUNCHER ${tactus_launcher})
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(TactusBuild)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

enable_testing()

# The rooms of the architecture, one target each (docs/architecture.md):
#   tactus_common        common/             shared by firmware and host
#   tactus_core          firmware/core/      the allocation-free control core
#   tactus_board_*       firmware/boards/    board support (startup, console, counters)
#   tactus_hal_*         hal/                device interfaces, drivers and backends
#   tactus_sim           hal/sim/            the simulated rig
#   tactus_harness       hal/harness/        the controller against the rig in lock-step
#   tactus_robot         firmware/config/    the robot description and its controller config
#   tactus (host app)    host/               the command line
add_subdirectory(common)
add_subdirectory(firmware)
add_subdirectory(hal)
if(NOT TACTUS_TARGET_M7)
  add_subdirectory(host)
endif()
add_subdirectory(tests)

# The real firmware never links the simulator or its harness (issue 23): checked over the
# link graph at configure time, so that a dependency added anywhere below fails the build.
function(tactus_forbid_links target)
  set(pending ${target})
  set(seen "")
  while(pending)
    list(POP_FRONT pending current)
    if(current IN_LIST seen OR NOT TARGET ${current})
      continue()
    endif()
    list(APPEND seen ${current})
    if(current STREQUAL "tactus_sim" OR current STREQUAL "tactus_harness")
      message(FATAL_ERROR "${target} links ${current}: the real firmware must not link the simulator")
    endif()
    get_target_property(links ${current} LINK_LIBRARIES)
    get_target_property(interface ${current} INTERFACE_LINK_LIBRARIES)
    foreach(l IN LISTS links interface)
      if(l AND NOT l MATCHES "NOTFOUND$" AND NOT l MATCHES "^\\$<")
        list(APPEND pending ${l})
      endif()
    endforeach()
  endwhile()
endfunction()
foreach(t tactus-fw pil_explore_m7 tactus_fw_node tactus_robot)
  if(TARGET ${t})
    tactus_forbid_links(${t})
  endif()
endforeach()
