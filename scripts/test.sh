#!/usr/bin/env bash
# Set-up command 2 (and .ci/run): install what is missing (including the
# test-only tools and clang for the sanitizer stage), build, and run
#  1. the whole test suite on the Release build (build/, ctest);
#  2. the sanitizer stage (scripts/sanitize.sh): the suite again on a clang
#     ASan + UBSan build (build-asan/) and each libFuzzer target for
#     FUZZ_SECONDS (default 30) s from its seed corpus.
# Usage: scripts/test.sh [--no-sanitize]   (--no-sanitize: stage 1 only, for a
#   quick local check; CI runs both stages; docs/reliability.md, DEVELOPERS.md)
set -euo pipefail
cd "$(dirname "$0")/.."
sanitize=1
for arg in "$@"; do
  case "$arg" in
    --no-sanitize) sanitize=0 ;;
    -h|--help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "test.sh: unknown option '$arg' (--no-sanitize, --help)" >&2; exit 2 ;;
  esac
done
if [[ $sanitize -eq 1 ]]; then scripts/install-deps.sh --test --fuzz; else scripts/install-deps.sh --test; fi
scripts/build.sh
jobs=$(nproc 2>/dev/null || echo 2)
ctest --test-dir build --output-on-failure -j "$jobs" --timeout 1500
if [[ $sanitize -eq 1 ]]; then
  scripts/sanitize.sh "${FUZZ_SECONDS:-30}"
fi
