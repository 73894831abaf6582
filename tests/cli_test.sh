#!/usr/bin/env bash
# End-to-end tests of `gelnet run`: a real experiment, its outputs loaded in
# Python, resume, a killed run, and every bad-input case (exit status 2, a
# message naming the file, line and key, and nothing written).
#
#   bash tests/cli_test.sh GELNET_BINARY SOURCE_DIR
set -uo pipefail
gelnet=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0
py=/usr/bin/python3

pass() { passes=$((passes + 1)); echo "ok   $1"; }
fail() { failures=$((failures + 1)); echo "FAIL $1"; }

cat > "$work/small.yaml" <<'YAML'
name: small
seed: 7
network:
  lx: 10
  ly: 8
  vacancy_concentrations: [0.0, 0.3]
  realizations: 2
relax:
  force_tolerance: 1.0e-6
  threads: 2
YAML

# --- a good run --------------------------------------------------------------
"$gelnet" run "$work/small.yaml" --out "$work/out" > "$work/run.log" 2>&1
status=$?
[ $status -eq 0 ] && pass "good run exits 0" || { fail "good run exits 0 (got $status)"; cat "$work/run.log"; }
for f in config.yaml runs.csv c0.000/r000/summary.yaml c0.000/r000/network.h5 \
         c0.300/r001/summary.yaml c0.300/r001/network.h5; do
  [ -f "$work/out/$f" ] && pass "writes $f" || fail "writes $f"
done
[ -z "$(find "$work/out" -name '*.tmp')" ] && pass "no temporary files left" || fail "no temporary files left"
grep -q "iter" "$work/run.log" && pass "prints progress lines" || fail "prints progress lines"
# Every result names the commit it was made by, as `gelnet --version` does.
source_dir=${2:-}
if [ -n "$source_dir" ] && git -C "$source_dir" rev-parse HEAD > /dev/null 2>&1; then
  head=$(git -C "$source_dir" rev-parse HEAD)
  version=$("$gelnet" --version)
  [[ "$version" == *"commit $head"* ]] \
    && pass "--version names the checkout's commit" || fail "--version names the checkout's commit ($head): $version"
  grep -q "^gelnet_commit: $head" "$work/out/c0.000/r000/summary.yaml" \
    && pass "summary.yaml records the commit" || fail "summary.yaml records the commit"
fi

# The outputs load in Python with one line each and agree with each other.
if $py - "$work/out" <<'PY'
import sys, numpy as np, h5py, yaml
out = sys.argv[1]
runs = np.genfromtxt(out + "/runs.csv", delimiter=",", names=True, dtype=None, encoding=None)
assert runs.shape == (4,), runs.shape
assert set(runs["vacancy_concentration"]) == {0.0, 0.3}
assert all(runs["converged"] == 1), runs["termination"]
assert all(runs["max_force"] < 1e-6)
assert all(runs["energy"] < runs["initial_energy"])
seeds = set(runs["seed"]); assert len(seeds) == 4, seeds
for row in runs:
    d = "%s/c%.3f/r%03d/" % (out, row["vacancy_concentration"], row["realization"])
    with open(d + "summary.yaml") as f:
        summary = yaml.safe_load(f)
    with h5py.File(d + "network.h5", "r") as f:
        pos = f["/nodes/position"][...]; ref = f["/nodes/reference_position"][...]
        disp = f["/nodes/displacement"][...]; ij = f["/nodes/lattice_index"][...]
        fixed = f["/nodes/fixed"][...]; ends = f["/springs/nodes"][...]
        shift = f["/springs/image_shift"][...]; l0 = f["/springs/rest_length"][...]
        k = f["/springs/stiffness"][...]
        assert f.attrs["lx"] == 10 and f.attrs["ly"] == 8
        assert int(f.attrs["seed"]) == int(summary["seed"]) == row["seed"]
        assert abs(f.attrs["vacancy_concentration"] - row["vacancy_concentration"]) < 1e-12
        assert abs(f.attrs["gamma"] - 1 / np.pi) < 1e-15
    n, s = len(pos), len(ends)
    assert n == row["nodes"] and s == row["springs"], (n, s)
    assert pos.shape == (n, 2) and ends.shape == (s, 2)
    assert np.allclose(pos, ref + disp, atol=1e-12)
    assert np.allclose(ref[:, 0], ij[:, 0] + 0.5 * (ij[:, 1] % 2))
    assert np.allclose(ref[:, 1], ij[:, 1] * np.sqrt(3) / 2)
    assert (fixed == (ij[:, 1] == 0)).all() and (disp[fixed == 1] == 0).all()
    assert np.allclose(k, 1 / l0)
    # Independent energy and force of the stored relaxed network (docs/model.md, "Springs").
    d_vec = pos[ends[:, 1]] - pos[ends[:, 0]]; d_vec[:, 0] += shift * 10
    length = np.hypot(d_vec[:, 0], d_vec[:, 1])
    energy = 0.5 * np.sum(k * (length - l0) ** 2)
    assert abs(energy - row["energy"]) < 1e-9 * energy, (energy, row["energy"])
    g = (k * (length - l0) / length)[:, None] * d_vec
    grad = np.zeros_like(pos); np.add.at(grad, ends[:, 1], g); np.add.at(grad, ends[:, 0], -g)
    assert np.abs(grad[fixed == 0]).max() < 1.01e-6, np.abs(grad[fixed == 0]).max()
    # Unrelaxed reference bonds have length 1 (image shifts are right).
    r_vec = ref[ends[:, 1]] - ref[ends[:, 0]]; r_vec[:, 0] += shift * 10
    assert np.allclose(np.hypot(r_vec[:, 0], r_vec[:, 1]), 1.0)
PY
then pass "outputs load in NumPy/h5py and reproduce energy and force"; else fail "outputs load in NumPy/h5py and reproduce energy and force"; fi

# --- the analysis written by the run -------------------------------------------
if $py - "$work/out" <<'PY'
import sys, numpy as np, h5py
out = sys.argv[1]
load = lambda p: np.genfromtxt(p, delimiter=",", names=True, deletechars="")
for task in ("c0.000/r000", "c0.300/r001", "c0.000/ensemble", "c0.300/ensemble"):
    for name in ("width", "correlation", "hurst", "bulk", "profile"):
        load("%s/%s/%s.csv" % (out, task, name))
d = out + "/c0.300/r001/"
surface = load(d + "surface.csv")
assert len(surface) == 10 * 64, len(surface)
# Brute-force surface from the stored network (docs/model.md, "Surface"): every sample, every spring.
with h5py.File(d + "network.h5", "r") as f:
    pos = f["/nodes/position"][...]; ends = f["/springs/nodes"][...]
    shift = f["/springs/image_shift"][...]
a = pos[ends[:, 0]]; b = pos[ends[:, 1]].copy(); b[:, 0] += 10 * shift
h = np.full(640, -np.inf)
x_lo = np.minimum(a[:, 0], b[:, 0]); x_hi = np.maximum(a[:, 0], b[:, 0])
for m in range(640):
    x = m / 64.0
    for image in (-10.0, 0.0, 10.0):
        xs = x + image
        hit = (x_lo <= xs) & (xs <= x_hi) & (x_hi > x_lo)
        t = (xs - a[hit, 0]) / (b[hit, 0] - a[hit, 0])
        y = a[hit, 1] + t * (b[hit, 1] - a[hit, 1])
        if y.size: h[m] = max(h[m], y.max())
h[np.isinf(h)] = 0.0
assert np.allclose(surface["h"], h, atol=1e-9), np.abs(surface["h"] - h).max()
# C_2 from the stored surface, brute force.
corr = load(d + "correlation.csv")
for L, c2 in zip(corr["L"], corr["C_2"]):
    lag = int(round(L * 64))
    assert abs(np.mean((np.roll(h, -lag) - h) ** 2) - c2) <= 1e-9 * max(c2, 1e-300)
table = load(out + "/hurst_table.csv")
assert table.shape == (2,) and "H_2" in table.dtype.names and "err_H_2" in table.dtype.names
for name in ("saturation", "crossover"):
    assert load("%s/%s.csv" % (out, name)).shape == (2,)
PY
then pass "analysis files agree with brute-force surface and C_2"; else fail "analysis files agree with brute-force surface and C_2"; fi

"$gelnet" analyze "$work/out" --out "$work/reanalysed" > "$work/reanalyse.log" 2>&1
status=$?
[ $status -eq 0 ] && cmp -s "$work/out/c0.300/r001/correlation.csv" "$work/reanalysed/c0.300/r001/correlation.csv" \
  && cmp -s "$work/out/hurst_table.csv" "$work/reanalysed/hurst_table.csv" \
  && pass "analyze RUN_DIR reproduces the run's analysis" || { fail "analyze RUN_DIR reproduces the run's analysis ($status)"; cat "$work/reanalyse.log"; }
cmp -s "$work/out/runs.csv" "$work/reanalysed/runs.csv" && cmp -s "$work/out/config.yaml" "$work/reanalysed/config.yaml" \
  && grep -q '^networks_analysed: 4$' "$work/reanalysed/analyze.yaml" && grep -q '^networks_missing: 0$' "$work/reanalysed/analyze.yaml" \
  && pass "analyze RUN_DIR --out records the run's config, runs.csv and the networks analysed" \
  || { fail "analyze RUN_DIR --out records the run's config, runs.csv and the networks analysed"; cat "$work/reanalysed/analyze.yaml"; }
"$gelnet" analyze "$work/out" --out "$work/nojumps" --set analysis.remove_jumps_threshold=0.05 > "$work/nojumps.log" 2>&1
status=$?
[ $status -eq 0 ] && grep -q '^  remove_jumps_threshold: 0.05$' "$work/nojumps/config.yaml" \
  && grep -q '^overrides: \["analysis.remove_jumps_threshold=0.05"\]$' "$work/nojumps/analyze.yaml" \
  && ! grep -q 'remove_jumps_threshold: 0.05' "$work/out/config.yaml" \
  && pass "analyze --set writes the applied threshold into the new directory's config.yaml only" \
  || { fail "analyze --set writes the applied threshold into the new directory's config.yaml only ($status)"; cat "$work/nojumps.log"; }

# --- analyze PROFILE.csv -------------------------------------------------------
$py - "$work" <<'PY'
import sys, numpy as np
work = sys.argv[1]
rng = np.random.default_rng(3)
x = np.arange(4096) / 16.0
np.savetxt(work + "/walk.csv", np.c_[x, np.cumsum(rng.standard_normal(4096))], delimiter=",", header="x,h", comments="")
np.savetxt(work + "/uneven.csv", np.c_[np.r_[x[:100], x[100:] + 0.01], x], delimiter=",", header="x,h", comments="")
bad = np.c_[x[:64], x[:64]].astype(object); bad[10, 1] = "nan"
np.savetxt(work + "/nan.csv", bad, fmt="%s", delimiter=",", header="x,h", comments="")
np.savetxt(work + "/nocol.csv", np.c_[x[:64], x[:64]], delimiter=",", header="x,height", comments="")
np.savetxt(work + "/short.csv", np.c_[x[:5], x[:5]], delimiter=",", header="x,h", comments="")
PY
"$gelnet" analyze "$work/walk.csv" --out "$work/walk" --q 1,2 > "$work/walk.log" 2>&1
status=$?
if [ $status -eq 0 ] && $py - "$work/walk" <<'PY'
import sys, numpy as np
d = sys.argv[1]
hurst = np.genfromtxt(d + "/hurst.csv", delimiter=",", names=True, deletechars="")
assert hurst.dtype.names == ("L", "H_1", "H_2"), hurst.dtype.names
mid = (hurst["L"] > 0.5) & (hurst["L"] < 16)   # lags of 8..256 steps of the walk
assert abs(np.mean(hurst["H_2"][mid]) - 0.5) < 0.1, hurst["H_2"][mid]
for name in ("surface", "width", "correlation", "hurst_table", "saturation", "crossover"):
    np.genfromtxt("%s/%s.csv" % (d, name), delimiter=",", names=True)
PY
then pass "analyze PROFILE.csv of a random walk gives H_2 near 1/2"; else fail "analyze PROFILE.csv of a random walk ($status)"; cat "$work/walk.log"; fi

bad_profile() {  # name regex file
  rm -rf "$work/bad_out"
  "$gelnet" analyze "$work/$3" --out "$work/bad_out" > "$work/bad.log" 2>&1
  local status=$?
  if [ $status -eq 2 ] && grep -Eq -- "$2" "$work/bad.log" && [ ! -e "$work/bad_out" ]; then
    pass "bad profile '$1' -> exit 2: $(head -1 "$work/bad.log")"
  else
    fail "bad profile '$1' (status $status)"; cat "$work/bad.log"
  fi
}
bad_profile uneven  "uneven.csv:102: .*equal spacing" uneven.csv
bad_profile nan     "nan.csv:12: .*finite"            nan.csv
bad_profile column  "nocol.csv:1: .*'x' and 'h'"       nocol.csv
bad_profile short   "short.csv: 5 points"             short.csv
bad_profile missing "cannot read .*nothere.csv"        nothere.csv

# --- resume: a second run skips finished tasks --------------------------------
before=$(md5sum "$work/out/c0.300/r001/summary.yaml")
"$gelnet" run "$work/small.yaml" --out "$work/out" > "$work/resume.log" 2>&1
status=$?
after=$(md5sum "$work/out/c0.300/r001/summary.yaml")
[ $status -eq 0 ] && grep -q "skipped" "$work/resume.log" && [ "$before" = "$after" ] \
  && pass "rerun resumes and skips finished tasks" || fail "rerun resumes and skips finished tasks"

# --- a different configuration into the same directory is refused -------------
"$gelnet" run "$work/small.yaml" --out "$work/out" --set seed=8 > "$work/diff.log" 2>&1
status=$?
[ $status -eq 2 ] && grep -q "different configuration" "$work/diff.log" \
  && pass "refuses to mix configurations in one --out" || { fail "refuses to mix configurations in one --out ($status)"; cat "$work/diff.log"; }

# --- a killed run leaves no file that looks complete ---------------------------
cat > "$work/long.yaml" <<'YAML'
network: {lx: 64, ly: 48, vacancy_concentrations: [0.0], realizations: 3}
relax: {force_tolerance: 1.0e-6, threads: 1}
YAML
"$gelnet" run "$work/long.yaml" --out "$work/killed" -q > /dev/null 2>&1 &
pid=$!
sleep 3
kill -9 $pid 2> /dev/null; wait $pid 2> /dev/null
ok=1
for summary in $(find "$work/killed" -name summary.yaml); do
  $py -c "import sys, yaml; d=yaml.safe_load(open(sys.argv[1])); assert 'wall_seconds' in d" "$summary" || ok=0
done
for h5 in $(find "$work/killed" -name network.h5); do
  $py -c "import h5py,sys; h5py.File(sys.argv[1],'r')['/springs/stiffness'][...]" "$h5" || ok=0
done
[ $ok -eq 1 ] && pass "killed run leaves only complete files (and *.tmp)" || fail "killed run leaves only complete files (and *.tmp)"
"$gelnet" run "$work/long.yaml" --out "$work/killed" -q --set network.realizations=3 > "$work/killed.log" 2>&1
[ $? -eq 0 ] && [ "$(find "$work/killed" -name summary.yaml | wc -l)" -eq 3 ] \
  && pass "killed run resumes to completion" || { fail "killed run resumes to completion"; cat "$work/killed.log"; }

# --- tasks, --tasks, collect -------------------------------------------------------
"$gelnet" tasks "$work/small.yaml" --out "$work/out" --csv > "$work/tasks.csv" 2> "$work/tasks.log"
[ $? -eq 0 ] && [ "$(head -1 "$work/tasks.csv")" = "index,vacancy_concentration,realization,seed,directory,state" ] \
  && [ "$(grep -c ',done$' "$work/tasks.csv")" -eq 4 ] && grep -q "^3,0.3,1,[0-9]*,$work/out/c0.300/r001,done$" "$work/tasks.csv" \
  && pass "tasks --csv lists the 4 tasks of a finished run as done" || { fail "tasks --csv lists the 4 tasks of a finished run as done"; cat "$work/tasks.csv" "$work/tasks.log"; }
"$gelnet" run "$work/small.yaml" --out "$work/split" --tasks 3,2 -q > "$work/split.log" 2>&1 \
  && [ ! -e "$work/split/hurst_table.csv" ] && [ -f "$work/split/c0.300/r001/summary.yaml" ] && [ ! -e "$work/split/c0.000" ] \
  && pass "run --tasks runs only those and leaves the tables to collect" || { fail "run --tasks runs only those and leaves the tables to collect"; cat "$work/split.log"; }
"$gelnet" collect "$work/split" > "$work/collect.log" 2>&1
status=$?
[ $status -eq 3 ] && grep -q "collected 2 of 4 tasks" "$work/collect.log" && grep -q "2 missing: 0,1" "$work/collect.log" \
  && pass "collect of an incomplete set exits 3 and lists the missing tasks" || { fail "collect of an incomplete set exits 3 and lists the missing tasks ($status)"; cat "$work/collect.log"; }
"$gelnet" run "$work/small.yaml" --out "$work/split" --task 0-1 -q > "$work/split.log" 2>&1
"$gelnet" collect "$work/split" > "$work/collect.log" 2>&1
status=$?
[ $status -eq 0 ] && cmp -s "$work/out/hurst_table.csv" "$work/split/hurst_table.csv" \
  && cmp -s "$work/out/c0.300/ensemble/correlation.csv" "$work/split/c0.300/ensemble/correlation.csv" \
  && [ "$(cut -d, -f1-18 "$work/out/runs.csv")" = "$(cut -d, -f1-18 "$work/split/runs.csv")" ] \
  && pass "tasks run in two parts and collected equal the full run" || { fail "tasks run in two parts and collected equal the full run ($status)"; cat "$work/collect.log"; }
rm -rf "$work/bad_out"
"$gelnet" run "$work/small.yaml" --out "$work/bad_out" --tasks 2,9 > "$work/bad.log" 2>&1
status=$?
[ $status -eq 2 ] && grep -q "'9' is out of range; allowed task indices: 0..3" "$work/bad.log" && [ ! -e "$work/bad_out" ] \
  && pass "run --tasks 2,9 of 4 tasks -> exit 2 naming the range, nothing written" || { fail "run --tasks 2,9 of 4 tasks -> exit 2 ($status)"; cat "$work/bad.log"; }
"$gelnet" collect "$work/nowhere" > "$work/bad.log" 2>&1
[ $? -eq 2 ] && grep -q "not a gelnet run directory" "$work/bad.log" \
  && pass "collect of a directory without config.yaml -> exit 2" || { fail "collect of a directory without config.yaml -> exit 2"; cat "$work/bad.log"; }
# Two processes given the same task: the second says who runs it and skips it
# (plain L-BFGS on 64 x 48: several seconds, so the first still holds it).
cat > "$work/slow.yaml" <<'YAML'
network: {lx: 64, ly: 48, vacancy_concentrations: [0.0], realizations: 2}
relax: {minimizer: lbfgs, force_tolerance: 1.0e-6, threads: 1}
YAML
"$gelnet" run "$work/slow.yaml" --out "$work/shared" --tasks 0 -q > "$work/first.log" 2>&1 &
pid=$!
for i in $(seq 1 100); do
  grep -q ',running$' <("$gelnet" tasks "$work/slow.yaml" --out "$work/shared" --csv 2> /dev/null) && break
  sleep 0.1
done
"$gelnet" run "$work/slow.yaml" --out "$work/shared" --tasks 0 -q > "$work/second.log" 2>&1
status=$?
wait $pid
[ $status -eq 0 ] && grep -q "r=000: being run by pid $pid on " "$work/second.log" && grep -q "1 being run by another process" "$work/second.log" \
  && [ -f "$work/shared/c0.000/r000/summary.yaml" ] \
  && pass "a task locked by another process is skipped with the holder named" || { fail "a task locked by another process is skipped with the holder named ($status)"; cat "$work/second.log"; }

# --- run --jobs: tasks in parallel processes, one display, collected -----------------
"$gelnet" run "$work/small.yaml" --out "$work/jobs" --jobs 2 > "$work/jobs.log" 2>&1
status=$?
[ $status -eq 0 ] && cmp -s "$work/out/hurst_table.csv" "$work/jobs/hurst_table.csv" \
  && cmp -s "$work/out/c0.300/ensemble/correlation.csv" "$work/jobs/c0.300/ensemble/correlation.csv" \
  && grep -q "4 tasks run in .*0 failed; 4 of 4 tasks of the experiment done" "$work/jobs.log" \
  && grep -q "converged after" "$work/jobs/c0.300/r001/run.log" \
  && pass "run --jobs 2 gives the full run's tables, each task's output in its run.log" \
  || { fail "run --jobs 2 gives the full run's tables, each task's output in its run.log ($status)"; cat "$work/jobs.log"; }
"$gelnet" run "$work/small.yaml" --out "$work/jobs" --jobs 2 > "$work/jobs.log" 2>&1
[ $? -eq 0 ] && grep -q "0 of 4 tasks to run (4 done earlier)" "$work/jobs.log" \
  && pass "run --jobs resumes: finished tasks are not started again" || { fail "run --jobs resumes"; cat "$work/jobs.log"; }

# Ctrl-C of run --jobs stops the task processes; the same command continues.
cat > "$work/jobs_ck.yaml" <<'YAML'
network: {lx: 128, ly: 96, vacancy_concentrations: [0.0], realizations: 2}
relax: {minimizer: paper_lbfgs, paper_max_evaluations: 8000, threads: 1, checkpoint_seconds: 0.3}
YAML
"$gelnet" run "$work/jobs_ck.yaml" --out "$work/jobs_ck" --jobs 1 > "$work/jobs_ck.log" 2>&1 &
pid=$!
for i in $(seq 1 400); do [ -f "$work/jobs_ck/c0.000/r000/checkpoint.bin" ] && break; sleep 0.05; done
kill -INT $pid
wait $pid
status=$?
sleep 0.2
[ $status -eq 130 ] && grep -q "task 0 (c=0.000 r=000): stopped after" "$work/jobs_ck.log" \
  && [ -z "$(pgrep -f "tasks 0.*$work/jobs_ck|$work/jobs_ck.*--tasks 0")" ] && [ -f "$work/jobs_ck/c0.000/r000/checkpoint.bin" ] \
  && pass "Ctrl-C of run --jobs stops its task processes (exit 130), leaving the checkpoint" \
  || { fail "Ctrl-C of run --jobs stops its task processes (exit 130) ($status)"; cat "$work/jobs_ck.log"; }
"$gelnet" run "$work/jobs_ck.yaml" --out "$work/jobs_ck" --jobs 1 > "$work/jobs_ck.log" 2>&1
[ $? -eq 0 ] && grep -q "resuming from" "$work/jobs_ck/c0.000/r000/run.log" && grep -q "2 of 2 tasks of the experiment done" "$work/jobs_ck.log" \
  && pass "the same command continues the stopped task from its checkpoint" || { fail "the same command continues the stopped task"; cat "$work/jobs_ck.log"; }

# --- checkpoints: kill -9 mid-relaxation, then the same command ---------------------
# The paper's protocol (capped, path-dependent) must continue bit for bit.
cat > "$work/ck.yaml" <<'YAML'
network: {lx: 128, ly: 96, vacancy_concentrations: [0.0], realizations: 2}
relax: {minimizer: paper_lbfgs, paper_max_evaluations: 8000, threads: 1, checkpoint_seconds: 0.3}
YAML
"$gelnet" run "$work/ck.yaml" --out "$work/ck_ref" -q > /dev/null 2>&1
"$gelnet" run "$work/ck.yaml" --out "$work/ck" -q --tasks 0 > /dev/null 2>&1   # task 0 finished
"$gelnet" run "$work/ck.yaml" --out "$work/ck" -q > /dev/null 2>&1 &
pid=$!
for i in $(seq 1 400); do [ -f "$work/ck/c0.000/r001/checkpoint.bin" ] && break; sleep 0.05; done
kill -9 $pid 2> /dev/null; wait $pid 2> /dev/null
[ -f "$work/ck/c0.000/r001/checkpoint.bin" ] && [ ! -f "$work/ck/c0.000/r001/summary.yaml" ] \
  && pass "a killed relaxation leaves its checkpoint and no summary" || fail "a killed relaxation leaves its checkpoint and no summary"
summary0=$(stat -c %Y.%s "$work/ck/c0.000/r000/summary.yaml")
"$gelnet" run "$work/ck.yaml" --out "$work/ck" -q > "$work/ck.log" 2>&1
status=$?
[ $status -eq 0 ] && grep -q "r=001: resuming from .*checkpoint.bin (iteration [1-9]" "$work/ck.log" \
  && grep -q "r=000: done earlier" "$work/ck.log" && [ "$(stat -c %Y.%s "$work/ck/c0.000/r000/summary.yaml")" = "$summary0" ] \
  && grep -q "^  resumed: true" "$work/ck/c0.000/r001/summary.yaml" && [ ! -e "$work/ck/c0.000/r001/checkpoint.bin" ] \
  && pass "the rerun reuses the finished task and resumes the killed one from its checkpoint" \
  || { fail "the rerun reuses the finished task and resumes the killed one from its checkpoint ($status)"; cat "$work/ck.log"; }
same=1
for f in hurst_table.csv saturation.csv c0.000/r001/surface.csv c0.000/r001/correlation.csv c0.000/ensemble/correlation.csv; do
  cmp -s "$work/ck_ref/$f" "$work/ck/$f" || { same=0; echo "differs: $f"; }
done
[ "$(grep -E '^(iterations|evaluations|energy):' "$work/ck_ref/c0.000/r001/summary.yaml")" = "$(grep -E '^(iterations|evaluations|energy):' "$work/ck/c0.000/r001/summary.yaml")" ] || { same=0; echo "summary counts differ"; }
[ $same -eq 1 ] && pass "paper_lbfgs resumed after kill -9 equals the uninterrupted run bit for bit" || fail "paper_lbfgs resumed after kill -9 equals the uninterrupted run bit for bit"
# A damaged checkpoint is reported and the relaxation starts again.
mkdir -p "$work/ck_bad/c0.000/r000"
"$gelnet" run "$work/ck.yaml" --out "$work/ck_bad" -q --tasks 1 > /dev/null 2>&1
head -c 1000 /dev/urandom > "$work/ck_bad/c0.000/r000/checkpoint.bin"
"$gelnet" run "$work/ck.yaml" --out "$work/ck_bad" -q --tasks 0 > "$work/ck_bad.log" 2>&1
[ $? -eq 0 ] && grep -q "r=000: checkpoint not used (.*not a gelnet checkpoint" "$work/ck_bad.log" \
  && cmp -s "$work/ck_ref/c0.000/r000/surface.csv" "$work/ck_bad/c0.000/r000/surface.csv" \
  && pass "a damaged checkpoint is reported and the task relaxed from the start" || { fail "a damaged checkpoint is reported and the task relaxed from the start"; cat "$work/ck_bad.log"; }
# A damaged summary.yaml (checksum) is set aside and its task redone.
sed -i 's/^iterations: \([0-9]\)/iterations: 9\1/' "$work/ck_bad/c0.000/r001/summary.yaml"
"$gelnet" collect "$work/ck_bad" > "$work/ck_collect.log" 2>&1
status=$?
"$gelnet" run "$work/ck.yaml" --out "$work/ck_bad" -q > "$work/ck_bad.log" 2>&1
[ $status -eq 3 ] && grep -q "damaged: .*r001/summary.yaml: checksum mismatch" "$work/ck_collect.log" \
  && grep -q "r=001: .*checksum mismatch.*set aside as summary.yaml.corrupt, the task is redone" "$work/ck_bad.log" \
  && [ -f "$work/ck_bad/c0.000/r001/summary.yaml.corrupt" ] && cmp -s "$work/ck_ref/hurst_table.csv" "$work/ck_bad/hurst_table.csv" \
  && pass "a summary.yaml with a wrong checksum counts as missing and its task is redone" \
  || { fail "a summary.yaml with a wrong checksum counts as missing and its task is redone ($status)"; cat "$work/ck_collect.log" "$work/ck_bad.log"; }

# --- a full disk and a read-only output directory (root: small tmpfs mounts) -----
mnt=$work/small_fs
mkdir -p "$mnt"
cat > "$work/fs.yaml" <<'YAML'
network: {lx: 64, ly: 48, vacancy_concentrations: [0.0], realizations: 2}
YAML
if [ "$(id -u)" -eq 0 ] && mount -t tmpfs -o size=200k tmpfs "$mnt" 2> /dev/null; then
  "$gelnet" run "$work/fs.yaml" --out "$work/fs_ref" -q > /dev/null 2>&1
  "$gelnet" run "$work/fs.yaml" --out "$mnt/out" -q > "$work/full.log" 2>&1
  status=$?
  [ $status -eq 1 ] && grep -q "cannot write $mnt/out/c0.000/r000/network.h5" "$work/full.log" \
    && [ -z "$(find "$mnt/out" -name summary.yaml -o -name network.h5 -o -name '*.tmp')" ] \
    && pass "a full disk: exit 1 naming the file, no result and no temporary file left" \
    || { fail "a full disk: exit 1 naming the file, no result and no temporary file left ($status)"; cat "$work/full.log"; find "$mnt/out"; }
  mount -o remount,size=64m "$mnt"
  "$gelnet" run "$work/fs.yaml" --out "$mnt/out" -q > "$work/full.log" 2>&1
  status=$?
  [ $status -eq 0 ] && cmp -s "$work/fs_ref/hurst_table.csv" "$mnt/out/hurst_table.csv" \
    && pass "after space is freed the same command completes with the full run's results" \
    || { fail "after space is freed the same command completes ($status)"; cat "$work/full.log"; }
  mount -o remount,ro "$mnt"
  "$gelnet" run "$work/fs.yaml" --out "$mnt/readonly" -q > "$work/ro.log" 2>&1
  status=$?
  [ $status -eq 1 ] && grep -q "cannot create directory $mnt/readonly: Read-only file system" "$work/ro.log" \
    && pass "an unwritable output directory: exit 1 naming it" || { fail "an unwritable output directory: exit 1 naming it ($status)"; cat "$work/ro.log"; }
  umount "$mnt"
else
  echo "skip a full disk and a read-only output directory (needs root and tmpfs mounts)"
fi

# --- bad input: exit 2, a message naming file, line and key, nothing written ---
bad_case() {  # name expected-regex yaml-text [extra args...]
  local name=$1 expect=$2 text=$3; shift 3
  local file="$work/bad_$name.yaml"
  printf '%s\n' "$text" > "$file"
  rm -rf "$work/bad_out"
  "$gelnet" run "$file" --out "$work/bad_out" "$@" > "$work/bad.log" 2>&1
  local status=$?
  if [ $status -eq 2 ] && grep -Eq -- "$expect" "$work/bad.log" && [ ! -e "$work/bad_out" ]; then
    pass "bad input '$name' -> exit 2: $(head -1 "$work/bad.log")"
  else
    fail "bad input '$name' (status $status, out dir $( [ -e "$work/bad_out" ] && echo exists || echo absent))"
    cat "$work/bad.log"
  fi
}
f="$work/bad_"
bad_case unknown_key   "bad_unknown_key.yaml:3: key 'relax.lbfgs_rnk'.*did you mean 'lbfgs_rank'" $'name: x\nrelax:\n  lbfgs_rnk: 5'
bad_case wrong_type    "bad_wrong_type.yaml:2: key 'network.lx'.*integer"  $'network:\n  lx: abc'
bad_case lx_small      "bad_lx_small.yaml:2: key 'network.lx'.*>= 3"        $'network:\n  lx: 2'
bad_case ly_small      "bad_ly_small.yaml:3: key 'network.ly'.*>= 2"        $'network:\n  lx: 8\n  ly: 1'
bad_case c_one         "bad_c_one.yaml:2: key 'network.vacancy_concentrations'.*\[0, 1\)" $'network:\n  vacancy_concentrations: [0.1, 1.0]'
bad_case c_negative    "bad_c_negative.yaml:2: key 'network.vacancy_concentrations'.*\[0, 1\)" $'network:\n  vacancy_concentrations: [-0.1]'
bad_case realizations  "bad_realizations.yaml:2: key 'network.realizations'.*>= 1" $'network:\n  realizations: 0'
bad_case tolerance     "bad_tolerance.yaml:2: key 'relax.force_tolerance'.*> 0"     $'relax:\n  force_tolerance: 0'
bad_case tolerance_neg "bad_tolerance_neg.yaml:2: key 'relax.force_tolerance'.*> 0" $'relax:\n  force_tolerance: -1e-6'
bad_case minimizer     "bad_minimizer.yaml:2: key 'relax.minimizer'.*lbfgs"         $'relax:\n  minimizer: bfgs'
bad_case malformed     "bad_malformed.yaml:[23]: malformed YAML"                                       $'network:\n  vacancy_concentrations: [0.1, 0.2'
bad_case set_override  "--set: key 'relax.threads'.*>= 1"                            $'name: x' --set relax.threads=0
bad_case set_unknown   "--set: key 'relax.tolerance': unknown key.*force_tolerance"                  $'name: x' --set relax.tolerance=1
rm -rf "$work/bad_out"
"$gelnet" run "$work/does_not_exist.yaml" --out "$work/bad_out" > "$work/bad.log" 2>&1
status=$?
[ $status -eq 2 ] && grep -q "does_not_exist.yaml.*cannot read" "$work/bad.log" && [ ! -e "$work/bad_out" ] \
  && pass "missing file -> exit 2" || { fail "missing file -> exit 2 ($status)"; cat "$work/bad.log"; }
"$gelnet" run "$work/small.yaml" --no-such-flag > "$work/bad.log" 2>&1
[ $? -eq 2 ] && pass "unknown command-line flag -> exit 2" || fail "unknown command-line flag -> exit 2"
"$gelnet" > "$work/bad.log" 2>&1
[ $? -eq 2 ] && pass "no subcommand -> exit 2" || fail "no subcommand -> exit 2"
"$gelnet" run --help > "$work/help.log" 2>&1
[ $? -eq 0 ] && grep -q -- "--set" "$work/help.log" && pass "--help exits 0 and documents --set" || fail "--help exits 0 and documents --set"
"$gelnet" options > "$work/options.log" 2>&1
[ $? -eq 0 ] && grep -q "^relax.fire_dt_start: 0.002  # > 0; " "$work/options.log" \
  && grep -q "^analysis.samples_per_unit: 64  # a multiple of 16, >= 16; " "$work/options.log" \
  && pass "options lists every key with default and bounds" || fail "options lists every key with default and bounds"
"$gelnet" options --markdown > "$work/options.md" 2>&1
[ $? -eq 0 ] && [ "$(grep -c '^| `' "$work/options.md")" -eq "$(wc -l < "$work/options.log")" ] \
  && pass "options --markdown has one row per key" || fail "options --markdown has one row per key"

# --- gelnet compare, and relax.minimizer as a list ---------------------------------
cat > "$work/compare.yaml" <<'YAML'
name: cmp
seed: 11
network:
  lx: 12
  ly: 10
  vacancy_concentrations: [0.0, 0.2]
  realizations: 2
relax:
  force_tolerance: 1.0e-6
  threads: 1
output:
  network: false
YAML
"$gelnet" compare "$work/compare.yaml" --out "$work/cmp" --minimizers lbfgs,fused_lbfgs > "$work/cmp.log" 2>&1
[ $? -eq 0 ] && [ -f "$work/cmp/comparison.csv" ] && [ -f "$work/cmp/lbfgs/runs.csv" ] && [ -f "$work/cmp/fused_lbfgs/runs.csv" ] \
  && pass "compare writes comparison.csv and one directory per minimiser" || { fail "compare writes comparison.csv"; cat "$work/cmp.log"; }
grep -q "fused_lbfgs" "$work/cmp.log" && pass "compare prints its table" || fail "compare prints its table"
# Same networks: the same seeds in both runs.csv; both converge to the same
# energy per spring (the minimum of each network is reached by both).
if $py - "$work/cmp" <<'PY'
import sys, numpy as np
d = sys.argv[1]
t = np.genfromtxt(d + "/comparison.csv", delimiter=",", names=True, dtype=None, encoding=None, deletechars="")
assert t.shape == (4,), t.shape
assert set(t["minimizer"]) == {"lbfgs", "fused_lbfgs"}
assert all(t["converged"] == t["realizations"]), t["converged"]
a = np.genfromtxt(d + "/lbfgs/runs.csv", delimiter=",", names=True, dtype=None, encoding=None)
b = np.genfromtxt(d + "/fused_lbfgs/runs.csv", delimiter=",", names=True, dtype=None, encoding=None)
assert list(a["seed"]) == list(b["seed"])
for c in (0.0, 0.2):
    ea = t["energy_per_spring"][(t["minimizer"] == "lbfgs") & (t["vacancy_concentration"] == c)][0]
    eb = t["energy_per_spring"][(t["minimizer"] == "fused_lbfgs") & (t["vacancy_concentration"] == c)][0]
    assert abs(ea - eb) <= 1e-3 * ea, (c, ea, eb)
PY
then pass "compare: same seeds, same energies, loads in NumPy"; else fail "compare: same seeds, same energies, loads in NumPy"; fi
$py "$(dirname "$0")/../benchmarks/studies/plot_comparison.py" "$work/cmp" -o "$work/cmp.png" > /dev/null 2>&1
[ -s "$work/cmp.png" ] && pass "plot_comparison.py writes a PNG" || fail "plot_comparison.py writes a PNG"
$py "$(dirname "$0")/../benchmarks/studies/time_to_energy.py" "$work/cmp" --gaps 1e-2 -o "$work/tte.csv" > "$work/tte.log" 2>&1
# The reference reaches its own final energy (gap 1e-2) in every realisation,
# at ratio 1 to itself.
grep -Eq "^fused_lbfgs +0.000 +1e-02 +2/2 .* 1.0$" "$work/tte.log" && [ -s "$work/tte.csv" ] \
  && pass "time_to_energy.py: the reference reaches its own energy at ratio 1" \
  || { fail "time_to_energy.py: the reference reaches its own energy at ratio 1"; cat "$work/tte.log"; }
# paired_energies.py: a run against itself differs by exactly 0 in every
# network; fused_lbfgs against lbfgs by less than 0.1% (same minima).
$py "$(dirname "$0")/../benchmarks/studies/paired_energies.py" "$work/cmp/lbfgs" "$work/cmp/lbfgs" "$work/cmp/fused_lbfgs" \
  --csv "$work/paired.csv" > "$work/paired.log" 2>&1
if grep -Eq "lbfgs +c=0.200: \+0.00% \+- 0.00%, higher in 0/2, converged 2/2" "$work/paired.log" && $py - "$work/paired.csv" <<'PY'
import sys, numpy as np
t = np.genfromtxt(sys.argv[1], delimiter=",", names=True, dtype=None, encoding=None)
assert t.shape == (4,), t.shape
assert all(t["networks"] == 2)
assert np.all(t["energy_difference_percent"][:2] == 0.0)
assert np.all(np.abs(t["energy_difference_percent"][2:]) < 0.1), t["energy_difference_percent"]
PY
then pass "paired_energies.py: zero against itself, < 0.1% fused vs reference"; else fail "paired_energies.py: zero against itself, < 0.1% fused vs reference"; cat "$work/paired.log"; fi
# iteration_growth.py: iterations 100 * 1.5^k at lx = 64 * 2^k (two networks
# each, the second 1.2x the first) fit to 1.5 per doubling; the 1.2x scatter
# (residuals +-log2(1.2)/2 over 6 degrees of freedom, sum of squares of
# log2(lx) about its mean 10) gives a standard error of 1.5 ln2 0.048 = 0.050;
# the unconverged row and the other variant are left out; with --variant
# pcl,pcl_nostall the pcl_nostall row replaces the pcl run of its network.
{ echo "variant,lx,ly,converged,iterations,seed"
  for k in 0 1 2 3; do
    lx=$((64 << k)); n=$($py -c "print(round(100 * 1.5 ** $k))")
    echo "pcl,$lx,48,true,$n,1"; echo "pcl,$lx,48,true,$($py -c "print(round(120 * 1.5 ** $k))"),2"
  done
  echo "pcl,1024,768,false,10,1"; echo "jacobi,128,96,true,100000,1"
  echo "pcl_nostall,64,48,true,120,1"; } > "$work/growth.csv"
$py "$(dirname "$0")/../benchmarks/studies/iteration_growth.py" "$work/growth.csv" > "$work/growth.log" 2>&1
grep -Eq "^growth per doubling: 1\.500 \+- 0\.05[01] \(8 runs, 4 sizes\)" "$work/growth.log" \
  && grep -Eq "^ +64 +2 +110 " "$work/growth.log" \
  && $py "$(dirname "$0")/../benchmarks/studies/iteration_growth.py" "$work/growth.csv" --variant pcl,pcl_nostall \
     > "$work/growth_override.log" 2>&1 \
  && grep -Eq "^ +64 +2 +120 " "$work/growth_override.log" \
  && pass "iteration_growth.py: 100 * 1.5^k fits to 1.5 per doubling; a later variant replaces a run" \
  || { fail "iteration_growth.py: 100 * 1.5^k fits to 1.5 per doubling; a later variant replaces a run"; cat "$work/growth.log"; }
"$gelnet" run "$work/compare.yaml" --out "$work/cmp_list" --set "relax.minimizer=[fused_lbfgs, lbfgs]" > "$work/cmp_list.log" 2>&1
[ $? -eq 0 ] && [ -f "$work/cmp_list/comparison.csv" ] && [ -d "$work/cmp_list/fused_lbfgs" ] && [ -d "$work/cmp_list/lbfgs" ] \
  && [ ! -d "$work/cmp_list/fire" ] && pass "run with relax.minimizer as a list compares those minimisers" \
  || { fail "run with relax.minimizer as a list compares those minimisers"; cat "$work/cmp_list.log"; }

# --- gelnet synthetic (paper Fig. 8a) --------------------------------------------
"$gelnet" synthetic --out "$work/synthetic" --levels 8 --realizations 2 --q 1,2 > "$work/synthetic.log" 2>&1
[ $? -eq 0 ] && [ -f "$work/synthetic/self_affine/hurst.csv" ] && [ -f "$work/synthetic/with_jumps/r000/surface.csv" ] \
  && pass "synthetic writes both ensembles" || { fail "synthetic writes both ensembles"; cat "$work/synthetic.log"; }
grep -q '^realizations: 2$' "$work/synthetic/synthetic.yaml" && grep -q '^levels: 8$' "$work/synthetic/synthetic.yaml" \
  && grep -q '^q: 1,2$' "$work/synthetic/synthetic.yaml" \
  && pass "synthetic records its options in synthetic.yaml" || { fail "synthetic records its options in synthetic.yaml"; cat "$work/synthetic/synthetic.yaml"; }
rm -rf "$work/bad_out"
"$gelnet" synthetic --out "$work/bad_out" --hurst 1.5 > "$work/bad.log" 2>&1
[ $? -eq 2 ] && grep -q "hurst must be in (0, 1)" "$work/bad.log" && [ ! -e "$work/bad_out" ] \
  && pass "synthetic --hurst 1.5 -> exit 2" || { fail "synthetic --hurst 1.5 -> exit 2"; cat "$work/bad.log"; }

# --- analyze IMAGE.npy: a height image, its rows an ensemble ------------------
# Random-walk rows (H = 1/2), written by Debian's NumPy.
$py - "$work" <<'PY'
import sys, numpy as np
rng = np.random.default_rng(5)
np.save(sys.argv[1] + "/scan.npy", np.cumsum(rng.standard_normal((32, 256)), axis=1))
PY
"$gelnet" analyze "$work/scan.npy" --pixel-size 0.5 --out "$work/scan" > "$work/scan.log" 2>&1
status=$?
if [ $status -eq 0 ] && $py - "$work/scan" <<'PY'
import sys, numpy as np
d = sys.argv[1]
hurst = np.genfromtxt(d + "/hurst.csv", delimiter=",", names=True, deletechars="")
assert hurst.dtype.names[:2] == ("L", "H_0.5") and "err_H_2" in hurst.dtype.names, hurst.dtype.names
mid = (hurst["L"] > 2) & (hurst["L"] < 32)    # lags of 4..64 pixels
assert abs(np.mean(hurst["H_2"][mid]) - 0.5) < 0.1, hurst["H_2"][mid]
assert np.all(hurst["err_H_2"][mid] > 0), hurst["err_H_2"]
g = np.genfromtxt(d + "/correlation_2d.csv", delimiter=",", names=True)
assert g.dtype.names == ("lag", "L_x", "G_x", "L_y", "G_y"), g.dtype.names
assert np.all(np.isfinite(g["G_x"])) and np.isnan(g["G_y"][-1]) and g["lag"][-1] == 128
z = np.load(d + "/levelled.npy")
assert z.shape == (32, 256)
for lag, gx, gy in zip(g["lag"].astype(int), g["G_x"], g["G_y"]):
    assert abs(gx - np.mean((z[:, lag:] - z[:, :-lag]) ** 2)) <= 1e-12 * gx, lag
    if lag <= 16:
        assert abs(gy - np.mean((z[lag:, :] - z[:-lag, :]) ** 2)) <= 1e-12 * gy, lag
table = np.genfromtxt(d + "/hurst_table.csv", delimiter=",", names=True, deletechars="")
assert table["realizations"] == 32
for name in ("width", "correlation", "saturation", "crossover", "surface"):
    np.genfromtxt("%s/%s.csv" % (d, name), delimiter=",", names=True)
PY
then pass "analyze IMAGE.npy --pixel-size: H_2 near 1/2, hurst.csv and correlation_2d.csv load in NumPy"
else fail "analyze IMAGE.npy --pixel-size ($status)"; cat "$work/scan.log"; fi
grep -q '^nx: 256$' "$work/scan/image.yaml" && grep -q '^pixel_size_from: "--pixel-size"$' "$work/scan/image.yaml" \
  && pass "analyze IMAGE.npy records the image in image.yaml" || { fail "analyze IMAGE.npy records the image in image.yaml"; cat "$work/scan/image.yaml"; }
rm -rf "$work/scan_bad"
"$gelnet" analyze "$work/scan.npy" --out "$work/scan_bad" > "$work/scan_bad.log" 2>&1
status=$?
[ $status -eq 2 ] && grep -q "scan.npy: .*--pixel-size" "$work/scan_bad.log" && [ ! -e "$work/scan_bad" ] \
  && pass "analyze IMAGE.npy without --pixel-size -> exit 2, nothing written: $(head -1 "$work/scan_bad.log")" \
  || { fail "analyze IMAGE.npy without --pixel-size ($status)"; cat "$work/scan_bad.log"; }

# --- tips: a sweep over the same relaxed surfaces, and a tip on a profile ----
"$gelnet" run "$source_dir/config/default.yaml" --out "$work/tips" -q --set network.lx=16 --set network.ly=12 \
  --set "network.vacancy_concentrations=[0,0.3]" --set network.realizations=2 \
  --set "analysis.tips=[{shape: none}, {shape: paraboloid, radius: 1}, {shape: cone, radius: 0.5, half_angle: 30}]" \
  > "$work/tips.log" 2>&1
status=$?
if [ $status -eq 0 ] && $py - "$work/tips" <<'PY'
import sys, numpy as np
d = sys.argv[1]
sweep = np.genfromtxt(d + "/tip_sweep.csv", delimiter=",", names=True, dtype=None, encoding=None, deletechars="")
assert len(sweep) == 6, sweep
assert list(sweep["shape"]) == ["none"] * 2 + ["paraboloid"] * 2 + ["cone"] * 2, sweep["shape"]
assert np.all(sweep["realizations"] == 2)
# The sweep's "none" equals the main table (whose tip is none).
main = np.genfromtxt(d + "/hurst_table.csv", delimiter=",", names=True, deletechars="")
assert np.array_equal(sweep["H_2"][:2], main["H_2"]), (sweep["H_2"], main["H_2"])
# A dilated surface lies above the raw one everywhere.
raw = np.genfromtxt(d + "/c0.300/r001/tips/01_paraboloid_r1/surface_raw.csv", delimiter=",", names=True)
seen = np.genfromtxt(d + "/c0.300/r001/tips/01_paraboloid_r1/surface.csv", delimiter=",", names=True)
assert np.all(seen["h"] >= raw["h"]) and np.any(seen["h"] > raw["h"])
PY
then pass "run with analysis.tips writes tip_sweep.csv (loads in NumPy; its none rows are the main table)"
else fail "run with analysis.tips ($status)"; cat "$work/tips.log"; fi
"$gelnet" analyze "$work/tips/c0.300/r000/surface.csv" --out "$work/tip_profile" \
  --set analysis.tip.shape=running_average --set analysis.tip.width=2 > "$work/tip_profile.log" 2>&1
[ $? -eq 0 ] && [ -f "$work/tip_profile/surface_raw.csv" ] && cmp -s "$work/tip_profile/surface_raw.csv" "$work/tips/c0.300/r000/surface.csv" \
  && pass "analyze PROFILE.csv with a tip keeps the profile as surface_raw.csv" \
  || { fail "analyze PROFILE.csv with a tip"; cat "$work/tip_profile.log"; }
rm -rf "$work/tips_bad"
"$gelnet" run "$source_dir/config/default.yaml" --out "$work/tips_bad" -q --set "analysis.tips=[{shape: paraboloid, radus: 1}]" > "$work/tips_bad.log" 2>&1
status=$?
[ $status -eq 2 ] && grep -q "key 'analysis.tips\[0\].radus': unknown tip key" "$work/tips_bad.log" && [ ! -e "$work/tips_bad" ] \
  && pass "a misspelt tip key -> exit 2 naming it: $(head -1 "$work/tips_bad.log")" \
  || { fail "a misspelt tip key ($status)"; cat "$work/tips_bad.log"; }
printf 'r,p\n0,0\n1,0.5\n2,0.4\n' > "$work/narrowing_tip.csv"
printf 'analysis:\n  tip:\n    shape: file\n    file: narrowing_tip.csv\n' > "$work/narrowing.yaml"
"$gelnet" run "$work/narrowing.yaml" --out "$work/tips_bad" -q > "$work/tips_bad.log" 2>&1
status=$?
[ $status -eq 2 ] && grep -q "narrowing.yaml:4: key 'analysis.tip.file': tip file .*narrowing_tip.csv: .*row 3: p must not decrease" "$work/tips_bad.log" \
  && [ ! -e "$work/tips_bad" ] \
  && pass "a tip file that narrows upwards -> exit 2 naming the config line and the tip file's row" \
  || { fail "a tip file that narrows upwards ($status)"; cat "$work/tips_bad.log"; }
"$gelnet" synthetic-image --hurst 0.7 --nx 64 --ny 8 --out "$work/syn.gwy" --out "$work/syn.npy" --out "$work/syn.txt" \
  --expected "$work/syn_expected.csv" > "$work/syn.log" 2>&1 \
  && "$gelnet" analyze "$work/syn.gwy" --out "$work/syn_gwy" > /dev/null 2>&1 \
  && "$gelnet" analyze "$work/syn.npy" --pixel-size 1 --out "$work/syn_npy" > /dev/null 2>&1 \
  && "$gelnet" analyze "$work/syn.txt" --out "$work/syn_txt" > /dev/null 2>&1 \
  && cmp -s "$work/syn_gwy/hurst.csv" "$work/syn_npy/hurst.csv" && cmp -s "$work/syn_gwy/hurst.csv" "$work/syn_txt/hurst.csv" \
  && [ "$(head -1 "$work/syn_expected.csv")" = "lag,L,H" ] \
  && pass "synthetic-image in .gwy, .npy and text analyses identically" \
  || { fail "synthetic-image in three formats"; cat "$work/syn.log"; }

echo "$passes passed, $failures failed"
[ $failures -eq 0 ]
