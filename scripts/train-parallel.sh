#!/usr/bin/env bash
# Data-parallel training on this machine: N ranks of sinc-train (or sinc-train-prior) over
# loopback, with torchrun's environment (RANK, WORLD_SIZE, LOCAL_RANK, MASTER_ADDR, MASTER_PORT).
#   scripts/train-parallel.sh N [--tool sinc-train-prior] ARGS...
# ARGS are the tool's own; --batch-size is per rank (N x B clips a step). Rank 0 prints progress
# and writes checkpoints and logs; the others print only errors, prefixed "[rank R]". When a rank
# fails the others are stopped, and the script exits with the failed rank's status.
# MASTER_PORT may be set; else a free port is taken. SINC_BUILD names the build folder (build).
set -uo pipefail
usage="usage: $0 N [--tool sinc-train|sinc-train-prior] ARGS... (N: ranks, at least 1; ARGS: the tool's, see its --help)"
if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then echo "$usage"; exit 0; fi
if [[ $# -lt 1 || ! "$1" =~ ^[1-9][0-9]*$ ]]; then echo "$usage" >&2; exit 2; fi
ranks=$1; shift
tool=sinc-train
if [[ "${1:-}" == "--tool" ]]; then tool=$2; shift 2; fi
case "$tool" in sinc-train|sinc-train-prior) ;; *) echo "$0: --tool must be sinc-train or sinc-train-prior" >&2; exit 2;; esac
here=$(cd "$(dirname "$0")/.." && pwd)
binary="${here}/${SINC_BUILD:-build}/${tool}"
[[ -x "$binary" ]] || { echo "$0: $binary is not built (make build)" >&2; exit 2; }
port=${MASTER_PORT:-$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')}

pids=()
for ((r = 0; r < ranks; r++)); do
  if ((r == 0)); then
    RANK=$r LOCAL_RANK=$r WORLD_SIZE=$ranks MASTER_ADDR=127.0.0.1 MASTER_PORT=$port "$binary" "$@" &
  else
    RANK=$r LOCAL_RANK=$r WORLD_SIZE=$ranks MASTER_ADDR=127.0.0.1 MASTER_PORT=$port "$binary" "$@" \
      > >(sed -u "s/^/[rank $r] /") 2> >(sed -u "s/^/[rank $r] /" >&2) &
  fi
  pids+=($!)
done
trap 'kill "${pids[@]}" 2>/dev/null; exit 130' INT TERM

status=0
running=("${pids[@]}")
while ((${#running[@]} > 0)); do
  wait -n -p done_pid "${running[@]}"
  code=$?
  left=()
  for p in "${running[@]}"; do [[ $p == "$done_pid" ]] || left+=("$p"); done
  running=("${left[@]}")
  if ((code != 0 && status == 0)); then
    status=$code
    for p in "${running[@]}"; do kill "$p" 2>/dev/null; done
  fi
done
exit $status
