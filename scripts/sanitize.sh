#!/usr/bin/env bash
# The sanitizer stage of the test command (scripts/test.sh; docs/reliability.md):
#  1. builds the library, the CLI, tests and the libFuzzer targets with clang,
#     AddressSanitizer + UndefinedBehaviorSanitizer and coverage, -O1
#     (-DBORESIGHT_FUZZ=ON, precompiled headers, no Python module, no benchmarks);
#  2. runs those tests (ctest); every sanitizer report aborts the test that
#     triggered it, leaks included;
#  3. runs each fuzz target for a bounded time from its seed corpus
#     (scripts/fuzz.sh, same build folder).
# Default (CI): the tests of the input-facing modules, common, model, wind and
# cli (which replays the whole hostile-input corpus through the sanitized
# binary), in build-asan/. --full: every module's tests, in build-asan-full/
# (about 40 minutes on 2 cores: docs/reliability.md has the figures).
# Usage: scripts/sanitize.sh [--full] [FUZZ_SECONDS_PER_TARGET]
#   (default 30 s per target; 0 skips fuzzing)
# Needs clang and libclang-rt-14-dev (scripts/install-deps.sh --fuzz).
# Exit 0 if the build, every test and every fuzz run passed.
set -euo pipefail
cd "$(dirname "$0")/.."
full=0
fuzz_seconds=30
for arg in "$@"; do
  case "$arg" in
    --full) full=1 ;;
    -h|--help) sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *)
      [[ $arg =~ ^[0-9]+$ ]] || { echo "sanitize.sh: expected --full or a whole number of seconds per fuzz target (got '$arg')" >&2; exit 2; }
      fuzz_seconds=$arg ;;
  esac
done
command -v clang++ >/dev/null || { echo "sanitize.sh: clang++ not found: scripts/install-deps.sh --fuzz" >&2; exit 2; }
jobs=$(nproc 2>/dev/null || echo 2)
if [[ $full -eq 1 ]]; then
  build=build-asan-full
  modules="common;model;lti;linear;sim;pointing;scan;campaign;controllers;wind;viz;cli"
else
  build=build-asan
  modules="common;model;wind;cli"
fi

stage() { printf '\n== sanitize.sh: %s (%s UTC)\n' "$1" "$(date -u +%H:%M:%S)"; }

stage "build in $build (clang, ASan + UBSan, -O1; tests of: ${modules//;/ })"
CC=clang CXX=clang++ cmake -S . -B $build -DCMAKE_BUILD_TYPE=Release -DBORESIGHT_FUZZ=ON -DBORESIGHT_PCH=ON \
  -DBORESIGHT_PYTHON=OFF -DBORESIGHT_BUILD_BENCH=OFF "-DBORESIGHT_TEST_MODULES=$modules" >/dev/null
cmake --build $build -j "$jobs"

stage "tests under the sanitizers"
# Findings abort with a stack trace (-fno-sanitize-recover=all at compile
# time; halt_on_error here). Leak checking is on: a leak fails its test.
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Third-party once-per-process allocations (Open MPI, Mesa): scripts/lsan.supp.
# Plugins unloaded at exit leave their frames without a module name; Open MPI
# can be told to keep its plugins loaded, so that its suppressions match (Mesa
# cannot: its reports in the rendering tests of --full stay; docs/reliability.md).
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/scripts/lsan.supp:print_suppressions=0}
export OMPI_MCA_mca_base_component_disable_dlclose=1
ctest --test-dir $build --output-on-failure -j "$jobs" --timeout 1500

if [[ $fuzz_seconds -gt 0 ]]; then
  stage "fuzz targets, ${fuzz_seconds} s each"
  FUZZ_BUILD_DIR=$build FUZZ_NO_BUILD=1 FUZZ_PARALLEL=$jobs scripts/fuzz.sh "$fuzz_seconds"
fi
stage "done"
