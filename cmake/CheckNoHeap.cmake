# Fails the build when a linked Cortex-M7 image contains heap or exception machinery.
#   cmake -DNM=arm-none-eabi-nm -DIMAGE=x.elf -DMAP=x.map -P CheckNoHeap.cmake
# With --gc-sections only what is reachable from the reset vector survives, so any of
# these symbols in the image means some code path can allocate or throw.
foreach(var NM IMAGE MAP)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "CheckNoHeap.cmake: -D${var}=... is required")
  endif()
endforeach()

execute_process(COMMAND ${NM} --defined-only ${IMAGE} OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "CheckNoHeap.cmake: ${NM} failed on ${IMAGE}")
endif()

set(forbidden_regex
  "^(malloc|_malloc_r|calloc|_calloc_r|realloc|_realloc_r|free|_free_r|_sbrk|_sbrk_r|__cxa_allocate_exception|__cxa_throw|__cxa_begin_catch|_Znwj|_Znaj|_ZnwjSt11align_val_t|_ZnajSt11align_val_t|_ZdlPv|_ZdaPv|_ZdlPvj|_ZdaPvj|_ZdlPvSt11align_val_t|_ZdlPvjSt11align_val_t)$")
set(found "")
string(REPLACE "\n" ";" lines "${symbols}")
foreach(line IN LISTS lines)
  string(REGEX REPLACE "^[0-9a-fA-F]+ [A-Za-z] " "" name "${line}")
  if(name MATCHES "${forbidden_regex}")
    list(APPEND found ${name})
  endif()
endforeach()

if(found)
  list(REMOVE_DUPLICATES found)
  # The map's "Archive member included" section says which object asked for each.
  set(why "")
  if(EXISTS ${MAP})
    file(STRINGS ${MAP} map_lines)
    set(previous "")
    foreach(line IN LISTS map_lines)
      foreach(sym IN LISTS found)
        if(line MATCHES "\\(${sym}\\)$")
          string(APPEND why "\n    ${previous}\n    ${line}")
        endif()
      endforeach()
      set(previous "${line}")
    endforeach()
  endif()
  list(JOIN found ", " found_text)
  message(FATAL_ERROR
    "tactus: forbidden symbol in ${IMAGE}: ${found_text}\n"
    "The firmware image may not allocate or throw. Archive members pulled in for them:${why}\n"
    "(Full cross-reference in ${MAP}.)")
endif()
