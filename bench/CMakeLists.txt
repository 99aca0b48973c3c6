# Benchmarks: executables that measure, never assert. See docs/performance.md.
file(GLOB _bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${_bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE boresight CLI11::CLI11)
  target_compile_definitions(${name} PRIVATE BORESIGHT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()
# The wind-on-dish benchmark builds the tests' shared dish model.
target_sources(bench_dish_wind PRIVATE ${CMAKE_SOURCE_DIR}/tests/support/dish_model.cpp)
target_include_directories(bench_dish_wind PRIVATE ${CMAKE_SOURCE_DIR}/tests)
