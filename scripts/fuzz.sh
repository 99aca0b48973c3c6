#!/usr/bin/env bash
# Build the libFuzzer targets (clang, ASan + UBSan; fuzz/README.md) and run
# each for a bounded time from a seed corpus made of the shipped files.
# Usage: scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]
#   default 60 s each; targets: model override case sweep wind (default all)
# A finding (crash, sanitizer report, timeout, memory beyond 2 GiB, an
# exception other than InputError) fails the script; the reproducer is kept
# in build-fuzz/findings/<target>/ and printed. Exit 0 if nothing was found.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
[[ ${#targets[@]} -eq 0 ]] && targets=(model override case sweep wind)

# FUZZ_BUILD_DIR: the build folder (default build-fuzz; scripts/sanitize.sh uses build-asan).
build=${FUZZ_BUILD_DIR:-build-fuzz}
command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found: scripts/install-deps.sh --fuzz" >&2; exit 2; }
if [[ ! -f $build/CMakeCache.txt ]]; then
  CC=clang CXX=clang++ cmake -S . -B $build -DCMAKE_BUILD_TYPE=Release -DBORESIGHT_FUZZ=ON \
    -DBORESIGHT_BUILD_TESTS=OFF -DBORESIGHT_BUILD_BENCH=OFF \
    $(command -v ccache >/dev/null && echo -DCMAKE_CXX_COMPILER_LAUNCHER=ccache) >/dev/null
fi
# FUZZ_NO_BUILD=1: use the targets as built (another build is running in $build).
[[ -n ${FUZZ_NO_BUILD:-} ]] || cmake --build $build -j "${FUZZ_JOBS:-2}" --target $(printf 'fuzz_%s ' "${targets[@]}")

# Seed corpora from the shipped files (rebuilt each time; what a run adds
# stays in $build/corpus/<target>/ for the next one).
seed() {
  local t=$1
  mkdir -p "$build/corpus/$t"
  case $t in
    model)
      cp models/*/*.urdf tests/data/hostile/*.urdf "$build/corpus/$t/" 2>/dev/null || true
      for f in tests/data/hostile/*.urdf.gz; do { zcat "$f" || true; } | head -c 4096 > "$build/corpus/$t/$(basename "$f" .gz)"; done ;;
    override)
      local i=0
      for o in 'link[bus]/inertial/mass@value=4000' 'bs:drive[az]@stiffness=3e8' 'joint[el]/limit@upper=1.5' \
               'bs:compliance[bus_mount]@stiffness=5e8 3e8 3e8 2e9 1e9 1e9' 'link[*]/inertial/origin@xyz=0 0 1' \
               'bs:optics/m1@focal_length=2.5' 'joint[az]/origin@rpy=0 0 0.1' 'bs:beam[*]/section@iz=5e-4'; do
        printf '%s\n' "$o" > "$build/corpus/$t/seed$i"; i=$((i + 1))
      done ;;
    case) cp cases/track-*.yaml cases/scan-*.yaml cases/wind-*.yaml tests/data/hostile/case-*.yaml "$build/corpus/$t/" ;;
    sweep) cp cases/campaign-*.yaml tests/data/hostile/sweep-*.yaml "$build/corpus/$t/" ;;
    wind)
      for f in data/wind/*.dat; do head -n 60 "$f" > "$build/corpus/$t/$(basename "$f")" || true; done
      printf 'time,u,v,w\n0,1,2,0.1\n0.05,1.1,2,0.1\n0.1,1.2,2.1,0\n0.15,1,2,0.1\n' > "$build/corpus/$t/plain.csv" ;;
  esac
}

# FUZZ_PARALLEL: targets fuzzed at once (default 1; each uses one core).
parallel=${FUZZ_PARALLEL:-1}
[[ $parallel =~ ^[1-9][0-9]*$ ]] || { echo "fuzz.sh: FUZZ_PARALLEL must be a whole number >= 1 (got '$parallel')" >&2; exit 2; }

# One target: its exit status in $build/findings/<target>/status.
fuzz_one() {
  local t=$1 rc=0
  (cd "$build/findings/$t" && TMPDIR=/tmp "../../fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=20 \
     -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 "../../corpus/$t" >"fuzz.log" 2>&1) || rc=$?
  echo $rc > "$build/findings/$t/status"
}

# Report one target, in the order given: statistics, or the finding and its
# reproducer, so that a CI log is enough to replay it
# (base64 -d > FILE; build-fuzz/fuzz/fuzz_<target> FILE).
report() {
  local t=$1 log="$build/findings/$1/fuzz.log"
  echo "fuzz_$t: ${seconds} s"
  if [[ $(cat "$build/findings/$t/status") != 0 ]]; then
    status=1
    echo "fuzz_$t: FINDING; reproducer(s) in $build/findings/$t:"
    grep -E 'ERROR|runtime error|uncaught|SUMMARY' "$log" | head -20 || true
    for r in "$build/findings/$t"/{crash,leak,timeout,oom}-*; do
      [[ -f $r ]] || continue
      echo "--- reproducer $r ($(stat -c %s "$r") bytes), base64 of the first 8 KiB:"
      head -c 8192 "$r" | base64
    done
  fi
  grep -E '^stat::number_of_executed_units|^stat::average_exec_per_sec|^stat::peak_rss_mb' "$log" | sed "s/^/fuzz_$t: /" || true
}

status=0
for ((i = 0; i < ${#targets[@]}; i += parallel)); do
  batch=("${targets[@]:i:parallel}")
  for t in "${batch[@]}"; do
    seed "$t"
    mkdir -p "$build/findings/$t"
    rm -f "$build/findings/$t/status"
    fuzz_one "$t" &
  done
  wait
  for t in "${batch[@]}"; do report "$t"; done
done
exit $status
