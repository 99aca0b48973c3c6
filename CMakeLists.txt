cmake_minimum_required(VERSION 3.22)
project(boresight VERSION 0.1.0 LANGUAGES C CXX)

# boresight: dynamic pointing simulator for large radio/submm telescopes.
# Layout: the library `boresight` gathers sources from src/ (core), controllers/,
# wind/ and viz/; the executable `boresight` (target boresight_cli) is src/cli/.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BORESIGHT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(BORESIGHT_BUILD_BENCH "Build the benchmarks in bench/" ON)
# Sanitizers (docs/reliability.md): ASan + UBSan for everything built here.
option(BORESIGHT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# libFuzzer targets in fuzz/ (clang; implies BORESIGHT_SANITIZE).
option(BORESIGHT_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
# Precompiled headers (Simbody, Eigen, nlohmann/json, yaml-cpp, the standard
# library) for every target: about a third less compile time. Used by the
# sanitizer build (scripts/sanitize.sh); off by default because ccache caches
# translation units that use one only with its pch sloppiness settings.
option(BORESIGHT_PCH "Precompile the heavy third-party headers for every target" OFF)

# --- Python module (python/, docs/python.md) ---
# Built for Debian's /usr/bin/python3, which sees the python3-* packages
# (numpy, pytest, pandas); the python3 first on PATH may be another build that
# does not (a pyenv one on the development machines). Override with
# -DPython3_EXECUTABLE=... . On by default when pybind11 and that Python with
# numpy are found.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the boresight module is built for and tested with")
endif()
find_package(Python3 3.9 QUIET COMPONENTS Interpreter Development.Module NumPy)
if(Python3_FOUND AND Python3_NumPy_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(Python3_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND)
  set(_boresight_python_default ON)
else()
  set(_boresight_python_default OFF)
  message(STATUS "boresight: Python module off: needs pybind11-dev, python3-dev and python3-numpy for "
                 "${Python3_EXECUTABLE} (Python3 found: ${Python3_FOUND}, NumPy: ${Python3_NumPy_FOUND}, "
                 "pybind11: ${pybind11_FOUND}); scripts/install-deps.sh installs them")
endif()
option(BORESIGHT_PYTHON "Build the Python module boresight (python/) into build/python" ${_boresight_python_default})
if(BORESIGHT_PYTHON AND NOT _boresight_python_default)
  message(FATAL_ERROR "BORESIGHT_PYTHON is ON but pybind11, Python3 (${Python3_EXECUTABLE}) with numpy or its "
                      "development files were not found: install pybind11-dev python3-dev python3-numpy")
endif()

# --- Dependencies (all from Debian 12 packages; see scripts/install-deps.sh) ---
find_package(Simbody REQUIRED)           # not pkg-config: it forces -std=c++11
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(assimp REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(OpenSSL REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(NLopt REQUIRED)
find_package(Freetype REQUIRED)          # overlay text in rendered frames (viz/)
find_package(MPI COMPONENTS C)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
pkg_check_modules(EGL IMPORTED_TARGET egl)
pkg_check_modules(OPENGL IMPORTED_TARGET opengl)

find_package(Git QUIET)
set(BORESIGHT_GIT_COMMIT "unknown")
if(GIT_FOUND AND EXISTS "${CMAKE_SOURCE_DIR}/.git")
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
                  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                  OUTPUT_VARIABLE BORESIGHT_GIT_COMMIT
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT BORESIGHT_GIT_COMMIT)
    set(BORESIGHT_GIT_COMMIT "unknown")
  endif()
endif()
configure_file(src/common/version.hpp.in ${CMAKE_BINARY_DIR}/generated/boresight/version.hpp @ONLY)

# Debian's Simbody 3.7 is built WITHOUT NDEBUG, and the layout of its inline
# State internals (SimTKcommon/internal/StateImpl.h) depends on NDEBUG. Code
# that includes Simbody headers must therefore not define NDEBUG, or the
# library calls into our differently laid-out copies and crashes in
# realizeTopology(). So Release here means -O2 with assertions kept.
set(CMAKE_CXX_FLAGS_RELEASE "-O2" CACHE STRING "" FORCE)
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g" CACHE STRING "" FORCE)
set(CMAKE_C_FLAGS_RELEASE "-O2" CACHE STRING "" FORCE)

add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-deprecated-declarations -Wno-array-bounds)
# Eigen's own range checks are for development builds; assertions elsewhere stay.
add_compile_definitions($<$<CONFIG:Release>:EIGEN_NO_DEBUG>)

if(BORESIGHT_SANITIZE OR BORESIGHT_FUZZ)
  # Every finding aborts (no recovery), so that a test or a fuzz run fails on it.
  set(_sanitize -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  if(BORESIGHT_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      message(FATAL_ERROR "BORESIGHT_FUZZ needs clang (CC=clang CXX=clang++; Debian: clang libclang-rt-14-dev)")
    endif()
    # -O1: the usual level for fuzzing, and a much faster build of the template-heavy sources.
    list(APPEND _sanitize -fsanitize=fuzzer-no-link -O1)
  endif()
  add_compile_options(${_sanitize})
  add_link_options(-fsanitize=address,undefined)
endif()

add_library(boresight STATIC)
if(BORESIGHT_PYTHON)
  # The Python module is a shared object that links the library.
  set_target_properties(boresight PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()
target_include_directories(boresight PUBLIC
  ${CMAKE_SOURCE_DIR}
  ${CMAKE_BINARY_DIR}/generated
  ${Simbody_INCLUDE_DIR})
target_link_libraries(boresight PUBLIC
  ${Simbody_LIBRARIES}
  Eigen3::Eigen
  yaml-cpp
  nlohmann_json::nlohmann_json
  assimp::assimp
  HDF5::HDF5
  OpenSSL::Crypto
  SQLite::SQLite3
  PNG::PNG
  ZLIB::ZLIB
  NLopt::nlopt
  Freetype::Freetype
  PkgConfig::URDFDOM
  PkgConfig::TINYXML)
# Off-screen rendering (viz/): EGL surfaceless + OpenGL core through GLVND.
if(EGL_FOUND AND OPENGL_FOUND)
  target_link_libraries(boresight PUBLIC PkgConfig::EGL PkgConfig::OPENGL)
  target_compile_definitions(boresight PUBLIC BORESIGHT_HAVE_EGL=1)
endif()
# Distributed campaigns: only src/campaign/mpi_link.cpp includes mpi.h (its
# flags are set in src/campaign/); MPI starts only under mpirun.
if(MPI_C_FOUND)
  target_link_libraries(boresight PUBLIC $<LINK_ONLY:MPI::MPI_C>)
endif()

add_subdirectory(src)
add_subdirectory(controllers)
add_subdirectory(wind)
add_subdirectory(viz)

if(BORESIGHT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(BORESIGHT_PYTHON)
  add_subdirectory(python)
endif()

if(BORESIGHT_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(BORESIGHT_FUZZ)
  add_subdirectory(fuzz)
endif()

if(BORESIGHT_PCH)
  # Each target compiles its own header (the test executables' flags differ
  # from the library's); headers included by most translation units only.
  set(_pch_headers <Simbody.h> <Eigen/Dense> <nlohmann/json.hpp> <yaml-cpp/yaml.h>
      <algorithm> <cmath> <filesystem> <functional> <map> <memory> <sstream> <string> <vector>)
  set(_pch_targets boresight boresight_cli boresight_test_support)
  foreach(m common model lti linear sim pointing scan campaign controllers wind viz cli)
    list(APPEND _pch_targets tests_${m})
  endforeach()
  foreach(f model override wind case sweep)
    list(APPEND _pch_targets fuzz_${f})
  endforeach()
  foreach(l common model wind sim)
    list(APPEND _pch_targets fuzz_lib_${l})
  endforeach()
  foreach(t ${_pch_targets})
    if(TARGET ${t})
      get_target_property(_type ${t} TYPE)
      if(NOT _type STREQUAL "INTERFACE_LIBRARY")
        target_precompile_headers(${t} PRIVATE ${_pch_headers})
      endif()
    endif()
  endforeach()
endif()
