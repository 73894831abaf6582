#!/usr/bin/env bash
# The Slurm job scripts on a real Slurm (scripts/slurm/local_cluster.sh: a
# one-node cluster on localhost, installed from Debian when missing, started
# as root without systemd, loopback only, stopped by PID at the end).
#
#   bash tests/slurm_test.sh GELNET_BINARY SOURCE_DIR
#
# 1. A 12-task sweep submitted by scripts/slurm/submit.sh as an array plus a
#    dependent collect job equals a local run of the same config bit for bit
#    (1 thread): tables, ensembles, per-task curves, runs.csv but for times.
# 2. An element cancelled (scancel) in the middle of its relaxation and
#    requeued (scontrol requeue) finishes from its checkpoint, and its result
#    equals an uninterrupted local run bit for bit (paper_lbfgs).
# Every wait is bounded.
set -uo pipefail
gelnet=$1
source_dir=$2
work=$(mktemp -d)
cluster=$work/cluster
failures=0
passes=0
pass() { passes=$((passes + 1)); echo "ok   $1"; }
fail() { failures=$((failures + 1)); echo "FAIL $1"; }
cleanup() {
  bash "$source_dir/scripts/slurm/local_cluster.sh" stop "$cluster"
  [ "${KEEP_WORK:-0}" = 1 ] && echo "kept $work" || rm -rf "$work"
}
trap cleanup EXIT

if [ "$(id -u)" -ne 0 ]; then
  echo "slurm_test.sh: needs root (it starts munged, slurmctld and slurmd)"
  exit 1
fi
start=$SECONDS
exports=$(bash "$source_dir/scripts/slurm/local_cluster.sh" start "$cluster") || {
  echo "FAIL the local Slurm cluster did not start"
  tail -20 "$cluster"/*.log 2> /dev/null
  exit 1
}
eval "$exports"
export PATH=/usr/sbin:$PATH
echo "slurm_test.sh: cluster up in $((SECONDS - start)) s"

# wait_for_queue SECONDS: until squeue lists no job; 1 on timeout.
wait_for_queue() {
  local limit=$((SECONDS + $1)) listing
  while [ $SECONDS -lt $limit ]; do
    # Empty only if squeue answered (a busy slurmctld can time out).
    if listing=$(squeue -h 2> /dev/null) && [ -z "$listing" ]; then return 0; fi
    sleep 0.5
  done
  squeue
  return 1
}

# --- 1. array + collect = local run --------------------------------------------
cat > "$work/sweep.yaml" <<'YAML'
name: sweep
seed: 31
network: {lx: 32, ly: 24, vacancy_concentrations: [0.0, 0.3, 0.45], realizations: 4}
relax: {threads: 1}
YAML
"$gelnet" run "$work/sweep.yaml" --out "$work/local" -q > /dev/null 2>&1
submitted=$SECONDS
GELNET=$gelnet bash "$source_dir/scripts/slurm/submit.sh" "$work/sweep.yaml" --out "$work/slurm" \
  --max-running 2 > "$work/submit.log" 2>&1
status=$?
[ $status -eq 0 ] && grep -q "^ARRAY_JOB=[0-9]* COLLECT_JOB=[0-9]*$" "$work/submit.log" \
  && grep -q "12 tasks (--array=0-11%2, 1 CPUs each)" "$work/submit.log" \
  && pass "submit.sh submits a 12-element array (at most 2 at once) and a collect job" \
  || { fail "submit.sh submits the array and the collect job ($status)"; cat "$work/submit.log"; }
wait_for_queue 240 || fail "the sweep left the queue within 240 s"
echo "slurm_test.sh: sbatch to collected results in $((SECONDS - submitted)) s (12 tasks of 32 x 24)"
grep -q "collected 12 of 12 tasks" "$work"/slurm/slurm-collect-*.log 2> /dev/null \
  && pass "the collect job ran after the array and found every task" \
  || { fail "the collect job ran after the array and found every task"; cat "$work"/slurm/slurm-collect-*.log; tail -5 "$work"/slurm/slurm-*_0.log; }
same=1
for f in hurst_table.csv saturation.csv crossover.csv c0.300/ensemble/correlation.csv c0.450/ensemble/hurst.csv \
         c0.450/r003/surface.csv c0.000/r002/correlation.csv; do
  cmp -s "$work/local/$f" "$work/slurm/$f" || { same=0; echo "differs: $f"; }
done
[ "$(cut -d, -f1-18 "$work/local/runs.csv")" = "$(cut -d, -f1-18 "$work/slurm/runs.csv")" ] || { same=0; echo "differs: runs.csv"; }
[ $same -eq 1 ] && pass "results through Slurm equal the local run bit for bit" || fail "results through Slurm equal the local run bit for bit"

# --- 2. scancel mid-relaxation, requeue, finish from the checkpoint --------------
cat > "$work/long.yaml" <<'YAML'
name: long
network: {lx: 128, ly: 96, vacancy_concentrations: [0.0], realizations: 1}
relax: {minimizer: paper_lbfgs, paper_max_evaluations: 8000, threads: 1, checkpoint_seconds: 0.3}
YAML
"$gelnet" run "$work/long.yaml" --out "$work/long_local" -q > /dev/null 2>&1
GELNET=$gelnet bash "$source_dir/scripts/slurm/submit.sh" "$work/long.yaml" --out "$work/long" > "$work/submit2.log" 2>&1
eval "$(tail -1 "$work/submit2.log")"
checkpoint=$work/long/c0.000/r000/checkpoint.bin
limit=$((SECONDS + 60))
while [ $SECONDS -lt $limit ] && [ ! -f "$checkpoint" ]; do sleep 0.05; done
scancel "${ARRAY_JOB}_0"
limit=$((SECONDS + 30))
while [ $SECONDS -lt $limit ] && ! scontrol show job "${ARRAY_JOB}_0" 2> /dev/null | grep -q "JobState=CANCELLED"; do sleep 0.1; done
[ -f "$checkpoint" ] && [ ! -f "$work/long/c0.000/r000/summary.yaml" ] \
  && pass "scancel stopped the element mid-relaxation, leaving its checkpoint" \
  || fail "scancel stopped the element mid-relaxation, leaving its checkpoint"
# A job still completing cannot be requeued yet: retry (bounded).
limit=$((SECONDS + 30))
until scontrol requeue "${ARRAY_JOB}_0" 2> "$work/requeue.err"; do
  [ $SECONDS -lt $limit ] || { fail "scontrol requeue within 30 s"; cat "$work/requeue.err"; break; }
  sleep 0.5
done
# Slurm delays a requeued job's start by about two minutes (BeginTime). Start
# it in 3 s instead: slurmd refuses a credential created within the second
# of the revoked one ("Job credential revoked").
scontrol update jobid="${ARRAY_JOB}_0" starttime=now+3 > /dev/null 2>&1 || true
limit=$((SECONDS + 120))
while [ $SECONDS -lt $limit ] && [ ! -f "$work/long/c0.000/r000/summary.yaml" ]; do
  scontrol show job "${ARRAY_JOB}_0" 2>&1 | grep -o "JobState=[A-Z_]*\|Invalid job id.*" | head -1 >> "$work/states.log"
  sleep 0.2
done
wait_for_queue 60 || fail "the requeued element left the queue within 180 s"
grep -q "r=000: resuming from .*checkpoint.bin (iteration [1-9]" "$work"/long/slurm-"${ARRAY_JOB}"_0.log \
  && grep -q "^  resumed: true" "$work/long/c0.000/r000/summary.yaml" \
  && pass "the requeued element continued from its checkpoint" \
  || { fail "the requeued element continued from its checkpoint"; grep -v "^  iter" "$work"/long/slurm-*.log; uniq -c "$work/states.log"; cat "$work/requeue.err"; grep -i "requeue\|JobId=${ARRAY_JOB}" "$cluster/slurmctld.log" | tail -20; }
cmp -s "$work/long_local/c0.000/r000/surface.csv" "$work/long/c0.000/r000/surface.csv" \
  && [ "$(grep -E '^(iterations|evaluations|energy):' "$work/long_local/c0.000/r000/summary.yaml")" = \
       "$(grep -E '^(iterations|evaluations|energy):' "$work/long/c0.000/r000/summary.yaml")" ] \
  && pass "the cancelled and requeued element ends bit for bit as the uninterrupted run" \
  || fail "the cancelled and requeued element ends bit for bit as the uninterrupted run"
# The collect job died with its dependency (afterok on a cancelled element):
# collecting by hand completes the set.
"$gelnet" collect "$work/long" > "$work/collect2.log" 2>&1 && pass "collect after the requeue finds the set complete" \
  || { fail "collect after the requeue finds the set complete"; cat "$work/collect2.log"; }

echo "$passes passed, $failures failed"
[ $failures -eq 0 ]
