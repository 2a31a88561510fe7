#!/usr/bin/env bash
# Remake the shipped models and every figure that rests on them, in order (issues 18 and 20):
#
#   train      default / 2type / 1type members, seeds $SEEDS (0 1 2), object split, warm-started from BASE
#   ensemble   models/{default,2type,1type}.pt, then table1
#   clear      bench/clear_table.py: 20 trials per system (seeds 0,1 × 10) at k = 400, then 5type at k = 1000
#   loop       bench/outcomes_loop.py: collect on training objects, fine-tune, compare on test objects
#   latency    bench/latency.py with the new default model
#   compare    the Table I comparison runs: scratch-s0, separate-s0, random-split default and separate
#   table1     Table I on both splits from the runs there are (models/table1-*), models/README.md
#
# Why a script: the whole chain is ~5 h on two cores and spans sessions. Each training and each
# benchmark run (clear, loop) is skipped once its file exists, and `multigrasp train` resumes a
# killed run from its checkpoint (OUT.ckpt); the cheap steps (ensemble, table1, latency) simply
# run again. So `bash scripts/retrain.sh STEP…` after an interruption goes on where it stopped. Two trainings run at a time, one torch thread each (the CPU has two cores).
#
#   bash scripts/retrain.sh                 # every step
#   bash scripts/retrain.sh train ensemble  # only these
#   BASE=runs/base bash scripts/retrain.sh  # warm-start files (default: a copy of models/ made once)
set -euo pipefail
cd "$(dirname "$0")/.."

D=${D:-data/shards}
RUNS=${RUNS:-runs/retrain}
BASE=${BASE:-$RUNS/base}
MG=${MG:-.venv/bin/multigrasp}
PY=${PY:-.venv/bin/python}
PATIENCE=${PATIENCE:-6}
SEEDS=${SEEDS:-0 1 2} # ensemble members (seeds); fewer is faster, e.g. SEEDS="0 1"
TWO=basic_power,basic_precision
ONE=pincher
mkdir -p "$RUNS"

say() { printf '\n== %s  %s\n' "$(date -u +%H:%M:%S)" "$*"; }

# train OUT ARGS…: one training run unless OUT is already there (a checkpoint resumes it).
train() {
  local out=$1
  shift
  if [[ -f $out ]]; then
    echo "have $out"
    return
  fi
  "$MG" train --config compact --data "$D" --threads 1 --patience "$PATIENCE" --out "$out" "$@" \
    >"$out.log" 2>&1 || {
    echo "FAILED: $out (log: $out.log)" >&2
    tail -5 "$out.log" >&2
    return 1
  }
  echo "made $out"
}

# pairs "OUT ARGS" "OUT ARGS" …: the runs, two at a time (a new one starts as soon as one ends).
pairs() {
  local failed=0
  for job in "$@"; do
    while (($(jobs -rp | wc -l) >= 2)); do
      wait -n || failed=1
    done
    # shellcheck disable=SC2086
    train $job &
  done
  while (($(jobs -rp | wc -l) > 0)); do
    wait -n || failed=1
  done
  return $failed
}

step_train() {
  if [[ ! -d $BASE ]]; then
    # warm-start from the models shipped before this run (member S of each ensemble starts seed S)
    mkdir -p "$BASE"
    cp models/default.pt models/2type.pt models/1type.pt "$BASE/"
  fi
  # crop the shards once (cached by data hash) rather than in both of the first two runs
  say "train: crop cache for $D"
  "$PY" -c "import sys
from multigrasp.network.model import CONFIGS
from multigrasp.train.dataset import load_dataset
load_dataset(sys.argv[1], CONFIGS['compact'].n_points)" "$D"
  local jobs=()
  for s in $SEEDS; do
    jobs+=("$RUNS/default-s$s.pt --split object --seed $s --warm-start $BASE/default.pt")
    jobs+=("$RUNS/2type-s$s.pt --split object --seed $s --types $TWO --warm-start $BASE/2type.pt")
    jobs+=("$RUNS/1type-s$s.pt --split object --seed $s --types $ONE --warm-start $BASE/1type.pt")
  done
  say "train: ${#jobs[@]} object-split members"
  pairs "${jobs[@]}"
}

step_compare() {
  say "compare: scratch, SEPARATE and the random split"
  pairs \
    "$RUNS/scratch-s0.pt --split object --seed 0" \
    "$RUNS/separate-s0.pt --split object --seed 0 --arch separate" \
    "$RUNS/random-s0.pt --split random --seed 0 --warm-start $BASE/default.pt" \
    "$RUNS/separate-random-s0.pt --split random --seed 0 --arch separate"
}

step_ensemble() {
  say "ensemble: models/{default,2type,1type}.pt"
  local m s members
  for m in default 2type 1type; do
    members=()
    for s in $SEEDS; do members+=("$RUNS/$m-s$s.pt"); done
    "$MG" ensemble "${members[@]}" --out "models/$m.pt" --data "$D"
  done
  step_table1
}

# Table I from whatever runs exist (the comparison rows join once `compare` has made them)
step_table1() {
  say "Table I"
  local obj=() rnd=() s
  for s in $SEEDS; do obj+=("$RUNS/default-s$s.pt"); done
  for f in scratch-s0 separate-s0; do [[ -f $RUNS/$f.pt ]] && obj+=("$RUNS/$f.pt"); done
  for f in random-s0 separate-random-s0; do [[ -f $RUNS/$f.pt ]] && rnd+=("$RUNS/$f.pt"); done
  "$MG" evaluate --split object --data "$D" --out models/table1-object models/default.pt "${obj[@]}"
  if ((${#rnd[@]})); then
    "$MG" evaluate --split random --data "$D" --out models/table1-random "${rnd[@]}"
  fi
  "$PY" -m multigrasp.train.modelcard models/default.pt models/2type.pt models/1type.pt \
    --notes models/card-notes.md
}

step_clear() {
  local out=bench/results/clear_table.json k1000=bench/results/clear_table_k1000.json
  if [[ ! -f $RUNS/clear.done ]]; then
    say "clear: 20 trials per system, k = 400"
    "$PY" bench/clear_table.py --seeds 0,1 --trials 10 --workers 2 --k 400 --results "$out" \
      --publish bench/results/clear_table
    touch "$RUNS/clear.done"
  fi
  if [[ ! -f $RUNS/clear-k1000.done ]]; then
    say "clear: 5type at k = 1000, same trials"
    "$PY" bench/clear_table.py --seeds 0,1 --trials 10 --workers 2 --k 1000 --systems 5type \
      --out runs/clear/bench-k1000 --results "$k1000" \
      --publish bench/results/clear_table_k1000
    touch "$RUNS/clear-k1000.done"
  fi
}

step_loop() {
  [[ -f $RUNS/loop.done ]] && return
  say "loop: outcomes → fine-tune → clearing"
  "$PY" bench/outcomes_loop.py --train-trials 20 --seeds 0,1 --test-trials 10 --workers 2 \
    --work "$RUNS/outcomes-loop"
  touch "$RUNS/loop.done"
}

step_latency() {
  say "latency"
  "$PY" bench/latency.py
}

# the shipped models and the clearing figures first; the Table I comparison runs (~1 h) last
steps=("$@")
((${#steps[@]})) || steps=(train ensemble clear loop latency compare table1)
for s in "${steps[@]}"; do
  declare -F "step_$s" >/dev/null || {
    echo "unknown step '$s' (train ensemble table1 clear loop latency compare)" >&2
    exit 2
  }
  "step_$s"
done
say "done: ${steps[*]}"
