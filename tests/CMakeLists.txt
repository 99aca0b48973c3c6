# Tests mirror the source tree: tests/<module>/test_*.cpp become one GoogleTest
# executable per module (tests_<module>), registered with ctest.
set(BORESIGHT_TEST_DATA_DIR ${CMAKE_SOURCE_DIR}/tests/data)

add_library(boresight_test_support STATIC support/test_util.cpp support/reference_model.cpp support/dish_model.cpp)
target_include_directories(boresight_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(boresight_test_support PUBLIC boresight)
# The source folder is compiled into the test support and the benchmarks only,
# so that the library's objects do not depend on where the tree is checked out.
target_compile_definitions(boresight_test_support PRIVATE
  BORESIGHT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  BORESIGHT_BINARY="$<TARGET_FILE:boresight_cli>")

function(boresight_module_tests module)
  file(GLOB _test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/test_*.cpp)
  if(NOT _test_sources)
    return()
  endif()
  add_executable(tests_${module} ${_test_sources})
  target_link_libraries(tests_${module} PRIVATE boresight boresight_test_support GTest::gtest GTest::gtest_main)
  target_include_directories(tests_${module} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(tests_${module} PRIVATE
    BORESIGHT_TEST_DATA_DIR="${BORESIGHT_TEST_DATA_DIR}"
    BORESIGHT_BINARY="$<TARGET_FILE:boresight_cli>")
  add_dependencies(tests_${module} boresight_cli)
  gtest_discover_tests(tests_${module}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ${module})
endfunction()

# BORESIGHT_TEST_MODULES: the modules whose tests are built (default all; the
# sanitizer stage of scripts/test.sh builds the input-facing ones only).
set(_all_test_modules common model lti linear sim pointing scan campaign controllers wind viz cli)
set(BORESIGHT_TEST_MODULES "${_all_test_modules}" CACHE STRING "Test modules to build (a ;-list of: ${_all_test_modules})")
foreach(module ${BORESIGHT_TEST_MODULES})
  if(NOT module IN_LIST _all_test_modules)
    message(FATAL_ERROR "BORESIGHT_TEST_MODULES: unknown module '${module}' (known: ${_all_test_modules})")
  endif()
  boresight_module_tests(${module})
endforeach()
# tests/sim/test_step_allocations.cpp attributes heap allocations to their
# callers by symbol name: the binary's own symbols must be visible to dladdr.
if(TARGET tests_sim)
  target_link_options(tests_sim PRIVATE -rdynamic)
endif()
