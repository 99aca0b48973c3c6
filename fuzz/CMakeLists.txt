# libFuzzer targets (BORESIGHT_FUZZ=ON, clang only; fuzz/README.md). Every
# file compiled in this build is instrumented with
# -fsanitize=fuzzer-no-link,address,undefined (top-level CMakeLists.txt);
# each target adds libFuzzer's main.
#
# The targets link libraries of only the modules they reach (the module
# order of DEVELOPERS.md), so that a fuzz build compiles neither the
# renderer, the campaign executor nor the CLI, and the model and wind
# targets are ready after a fraction of the build.
function(boresight_fuzz_library name)
  set(_sources)
  foreach(item ${ARGN})
    if(item MATCHES "\\.cpp$")
      list(APPEND _sources ${CMAKE_SOURCE_DIR}/${item})
    else()
      file(GLOB _s CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${item}/*.cpp)
      list(APPEND _sources ${_s})
    endif()
  endforeach()
  add_library(${name} STATIC ${_sources})
  # The include folders, definitions and dependencies of the main library.
  foreach(prop INCLUDE_DIRECTORIES COMPILE_DEFINITIONS LINK_LIBRARIES)
    get_target_property(_v boresight ${prop})
    if(_v)
      set_property(TARGET ${name} PROPERTY ${prop} "${_v}")
    endif()
    get_target_property(_i boresight INTERFACE_${prop})
    if(_i)
      set_property(TARGET ${name} PROPERTY INTERFACE_${prop} "${_i}")
    endif()
  endforeach()
endfunction()

if(BORESIGHT_BUILD_TESTS)
  # The instrumented main library is built anyway (for the sanitizer test
  # suite, scripts/sanitize.sh): link it instead of compiling the modules twice.
  foreach(lib common model wind sim)
    add_library(fuzz_lib_${lib} INTERFACE)
    target_link_libraries(fuzz_lib_${lib} INTERFACE boresight)
  endforeach()
else()
  boresight_fuzz_library(fuzz_lib_common src/common)
  boresight_fuzz_library(fuzz_lib_model src/model)
  boresight_fuzz_library(fuzz_lib_wind wind)
  boresight_fuzz_library(fuzz_lib_sim src/lti controllers src/linear src/pointing src/scan src/sim src/campaign/sweep.cpp)
  target_link_libraries(fuzz_lib_model PUBLIC fuzz_lib_common)
  target_link_libraries(fuzz_lib_wind PUBLIC fuzz_lib_common)
  target_link_libraries(fuzz_lib_sim PUBLIC fuzz_lib_model fuzz_lib_wind)
endif()

foreach(pair model:model override:model wind:wind case:sim sweep:sim)
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 target)
  list(GET pair 1 lib)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE fuzz_lib_${lib})
  target_compile_definitions(fuzz_${target} PRIVATE BORESIGHT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
