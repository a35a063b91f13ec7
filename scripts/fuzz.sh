#!/usr/bin/env bash
# Fuzzes the readers (issue "Free wording and hostile input"): builds native/fuzz/fuzz_*.cpp
# with clang-14, libFuzzer, AddressSanitizer and UBSan in build-fuzz/, seeds each corpus from
# real files (build/data-cache, the shipped model) and tests/fuzz/<target>/, runs each target
# for MINUTES (default 30) on one core, copies findings to tests/fuzz/<target>/ and appends a
# summary line (executions, coverage, corpus, findings) to docs/results/fuzz/runs.jsonl.
#   scripts/fuzz.sh [--minutes M] [--no-build] [TARGET ...]   (targets: bvh amc npz checkpoint config text)
set -euo pipefail
cd "$(dirname "$0")/.."
MINUTES=30
BUILD=1
TARGETS=()
while [ $# -gt 0 ]; do
  case "$1" in
    --minutes) MINUTES=$2; shift 2 ;;
    --no-build) BUILD=0; shift ;;
    -h|--help) echo "usage: scripts/fuzz.sh [--minutes M] [--no-build] [TARGET ...]"; sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) TARGETS+=("$1"); shift ;;
  esac
done
[ ${#TARGETS[@]} -gt 0 ] || TARGETS=(bvh amc npz checkpoint config text)
[ "$MINUTES" -gt 0 ] 2>/dev/null || { echo "fuzz: --minutes must be a whole number > 0"; exit 2; }
command -v clang++-14 >/dev/null || { echo "fuzz: clang++-14 missing (apt-get install clang-14 libfuzzer-14-dev)"; exit 2; }
CACHE=${SINC_DATA_CACHE:-build/data-cache}
SAN="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1"
[ $BUILD = 0 ] || cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_CXX_FLAGS="$SAN -fsanitize=fuzzer-no-link" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DSINC_FUZZ=ON -DSINC_BUILD_TESTS=OFF -DSINC_BUILD_PYTHON=OFF -DSINC_BUILD_TOOLS=OFF > build-fuzz.log
[ $BUILD = 0 ] || cmake --build build-fuzz -j "$(nproc)" --target $(printf 'fuzz-%s ' "${TARGETS[@]}") >> build-fuzz.log
if [ $BUILD = 0 ]; then  # a stale binary fuzzes old code (it once re-found a bug already fixed)
  for t in "${TARGETS[@]}"; do
    [ -x "build-fuzz/fuzz-$t" ] || { echo "fuzz: build-fuzz/fuzz-$t is missing: run without --no-build" >&2; exit 1; }
    newer=$(find native -newer "build-fuzz/fuzz-$t" -name '*.[ch]*' | head -1)
    [ -z "$newer" ] || { echo "fuzz: build-fuzz/fuzz-$t is older than $newer: run without --no-build" >&2; exit 1; }
  done
fi

seed() {  # seed TARGET DIR: real inputs, cut to 64 KiB (headers and the first frames)
  local t=$1 dir=$2 i=0
  case $t in
    bvh) for f in $(ls "$CACHE"/bandai-namco-*/*/data/*.bvh "$CACHE"/cmu-subset/*/*.bvh 2>/dev/null | awk 'NR % 97 == 1' | head -40); do
           head -c 65536 "$f" > "$dir/real-$((i++)).bvh"; done ;;
    amc) for amc in $(ls "$CACHE"/hdm05-subset/*/*/*/*.amc 2>/dev/null | awk 'NR % 53 == 1' | head -20); do
           asf=$(ls "$(dirname "$amc")"/*.asf "$(dirname "$amc")"/../*.asf 2>/dev/null | head -1) || true
           [ -n "$asf" ] || continue
           { cat "$asf"; printf '\0'; head -c 32768 "$amc"; } > "$dir/real-$((i++)).bin"; done ;;
    npz) PYTHONPATH=python /usr/bin/python3 - "$dir" <<'PY'
import sys, numpy as np, sinc
m = sinc.Motion.rest(30)
m.save_npz(f"{sys.argv[1]}/ours.npz")
np.savez_compressed(f"{sys.argv[1]}/deflated.npz", poses=m.poses.reshape(30, -1), trans=np.zeros((30, 3)),
                    mocap_framerate=np.array(20.0))
PY
         ;;
    checkpoint) f=models/default/model.sinc; n=$(stat -c %s "$f")
           head -c 65536 "$f" > "$dir/head.bin"; head -c $((n - 16)) "$f" > "$dir/whole.bin" ;;
    config) cp models/default/config.txt "$dir/default.txt"; cp models/evaluator/config.txt "$dir/evaluator.txt" 2>/dev/null || true ;;
    text) cut -f1 tests/data/labeler-eval.tsv | head -200 | awk -v d="$dir" '{ f = d "/t" NR ".txt"; printf "%s", $0 > f; close(f) }' ;;
  esac
}

mkdir -p docs/results/fuzz
for t in "${TARGETS[@]}"; do
  work=build/fuzz/$t
  found="$work/findings/$(date -u +%Y%m%dT%H%M%S)"  # this run's artefacts only (older ones are known)
  mkdir -p "$work/corpus" "$found" "tests/fuzz/$t"
  [ -n "$(ls -A "$work/corpus")" ] || seed "$t" "$work/corpus"
  cp -n tests/fuzz/"$t"/* "$work/corpus/" 2>/dev/null || true
  echo "== fuzz-$t for $MINUTES min =="
  set +e
  build-fuzz/fuzz-$t "$work/corpus" -max_total_time=$((MINUTES * 60)) -max_len=131072 -rss_limit_mb=4096 \
    -timeout=10 -print_final_stats=1 -artifact_prefix="$found/" > "$work/log" 2>&1
  rc=$?
  set -e
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/log" | grep -o '[0-9]*$' || echo 0)
  cov=$(grep -o 'cov: [0-9]*' "$work/log" | tail -1 | grep -o '[0-9]*' || echo 0)
  corpus=$(ls "$work/corpus" | wc -l)
  findings=$(ls "$found" | wc -l)
  cp -n "$found"/* "tests/fuzz/$t/" 2>/dev/null || true
  printf '{"target":"%s","date":"%s","minutes":%s,"executions":%s,"coverage_edges":%s,"corpus":%s,"findings":%s,"exit":%s}\n' \
    "$t" "$(date -u +%F)" "$MINUTES" "${execs:-0}" "${cov:-0}" "$corpus" "$findings" "$rc" | tee -a docs/results/fuzz/runs.jsonl
  [ "$findings" -eq 0 ] || { echo "fuzz-$t: findings in $found (copied to tests/fuzz/$t):"; tail -30 "$work/log"; }
done
