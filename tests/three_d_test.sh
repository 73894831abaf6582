#!/usr/bin/env bash
# `gelnet run` of a 3D experiment end to end (config/three_d.yaml): the
# surface h(x, y) in surface.npy and surface.gwy, network.h5 with z, the
# image analysis along x and y, the ensembles with jackknife errors, collect
# and analyze reproducing them, and the 2D keys and minimisers refused (exit
# status 2, file:line, key, allowed values, nothing written).
#
#   bash tests/three_d_test.sh GELNET_BINARY SOURCE_DIR
set -uo pipefail
gelnet=$1
source_dir=$2
config="$source_dir/config/three_d.yaml"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0
py=/usr/bin/python3

pass() { passes=$((passes + 1)); echo "ok   $1"; }
fail() { failures=$((failures + 1)); echo "FAIL $1"; }

"$gelnet" run "$config" --out "$work/out" > "$work/run.log" 2>&1
status=$?
[ $status -eq 0 ] && pass "3D run exits 0" || { fail "3D run exits 0 (got $status)"; cat "$work/run.log"; }
grep -q "(16 x 16 x 12, 2 concentrations, 4 networks, minimizer lbfgs)" "$work/run.log" \
  && pass "the run names its 3D size and lbfgs" || fail "the run names its 3D size and lbfgs"

# The files load with one call each and agree with the configuration and
# with each other.
if $py - "$work/out" "$config" <<'PY'
import math, sys
import h5py, numpy as np, yaml
out, config_path = sys.argv[1], sys.argv[2]
config = yaml.safe_load(open(config_path))
net = config["network"]
spu = config["analysis"]["samples_per_unit_3d"]
nx = net["lx"] * spu
ny = math.floor(net["ly"] * math.sqrt(3) / 2 * spu)
def table(path):
    return np.genfromtxt(path, delimiter=",", names=True)
for c in ("c0.000", "c0.200"):
    h2 = {}
    for r in ("r000", "r001"):
        task = f"{out}/{c}/{r}"
        summary = yaml.safe_load(open(task + "/summary.yaml"))
        assert summary["dimension"] == 3 and summary["lz"] == net["lz"], summary
        assert summary["converged"] is True, summary["termination"]
        assert summary["minimizer"] == "lbfgs"
        h = np.load(task + "/surface.npy")
        assert h.shape == (ny, nx), (h.shape, ny, nx)
        assert np.all(np.isfinite(h))
        with h5py.File(task + "/network.h5", "r") as f:
            assert f.attrs["dimension"] == 3 and f.attrs["lz"] == net["lz"]
            position = f["nodes/position"][...]
            reference = f["nodes/reference_position"][...]
            u = f["nodes/displacement"][...]
        assert position.shape == (summary["nodes"], 3), position.shape
        assert np.array_equal(position, reference + u)
        # Every height is the z of a triangle of nodes: none above the
        # highest node; with no vacancies no bare substrate either.
        assert h.max() <= position[:, 2].max() + 1e-12
        assert h.max() > h.min()
        if c == "c0.000":
            assert h.min() > 0.0
        # The analysis along x and along y: rows of H_q(L) for each axis.
        hx, hy = table(task + "/hurst.csv"), table(task + "/y/hurst.csv")
        assert hx.size > 3 and hy.size > 3, (hx.size, hy.size)
        assert hx.dtype.names == hy.dtype.names
        assert np.all(np.isfinite(hx["H_2"])) and np.all(np.isfinite(hy["H_2"]))
        rows = table(task + "/hurst_table.csv")
        assert rows["realizations"] == ny, rows  # the rows of the image
        assert table(task + "/y/hurst_table.csv")["realizations"] == nx
        h2[r] = (float(rows["H_2"]), float(table(task + "/y/hurst_table.csv")["H_2"]))
        g = table(task + "/correlation_2d.csv")
        assert np.nanmax(g["lag"]) > 0 and np.any(np.isfinite(g["G_y"]))
    # The ensemble over the two realisations: jackknife error = half the
    # difference of the two (each leaves out the other).
    for axis, prefix in ((0, ""), (1, "y/")):
        ensemble = table(f"{out}/{prefix}hurst_table.csv")
        row = ensemble[ensemble["vacancy_concentration"] == float(c[1:])]
        assert row["realizations"] == 2, row
        a, b = h2["r000"][axis], h2["r001"][axis]
        assert row["err_H_2"][0] > 0, row
        assert abs(row["err_H_2"][0] - abs(a - b) / 2) < 1e-12, (row, a, b)
        assert min(a, b) - 1e-12 <= row["H_2"][0] <= max(a, b) + 1e-12
        assert np.all(np.isfinite(table(f"{out}/{prefix}{c}/ensemble/hurst.csv")["err_H_2"]))
sat = table(out + "/saturation.csv")
assert sat["w_sat"][1] > sat["w_sat"][0], sat  # vacancies roughen it
runs = np.genfromtxt(out + "/runs.csv", delimiter=",", names=True, dtype=None, encoding=None)
assert runs.shape == (4,)
PY
then pass "surface.npy, network.h5, x and y analyses and jackknife ensembles agree"
else fail "surface.npy, network.h5, x and y analyses and jackknife ensembles agree"
fi

# Gwyddion's file and the .npy analyse as a scan to the run's own files.
task="$work/out/c0.200/r001"
"$gelnet" analyze "$task/surface.gwy" --out "$work/gwy" > "$work/gwy.log" 2>&1 \
  && "$gelnet" analyze "$task/surface.npy" --pixel-size 0.0625 --out "$work/npy" > "$work/npy.log" 2>&1 \
  && cmp -s "$work/gwy/hurst.csv" "$task/hurst.csv" && cmp -s "$work/npy/hurst.csv" "$task/hurst.csv" \
  && cmp -s "$work/gwy/correlation_2d.csv" "$task/correlation_2d.csv" \
  && cmp -s "$work/gwy/levelled.npy" "$task/levelled.npy" \
  && pass "gelnet analyze surface.gwy and surface.npy give the task's hurst.csv" \
  || { fail "gelnet analyze surface.gwy and surface.npy"; cat "$work/gwy.log" "$work/npy.log"; }

# collect rebuilds the ensembles and tables; analyze RUN recomputes them from
# network.h5.
cp -r "$work/out" "$work/collected"
rm -r "$work/collected/y" "$work/collected"/c0.*/ensemble "$work/collected"/hurst_table.csv
"$gelnet" collect "$work/collected" > "$work/collect.log" 2>&1 \
  && cmp -s "$work/collected/hurst_table.csv" "$work/out/hurst_table.csv" \
  && cmp -s "$work/collected/y/hurst_table.csv" "$work/out/y/hurst_table.csv" \
  && cmp -s "$work/collected/c0.200/ensemble/hurst.csv" "$work/out/c0.200/ensemble/hurst.csv" \
  && cmp -s "$work/collected/y/c0.000/ensemble/correlation.csv" "$work/out/y/c0.000/ensemble/correlation.csv" \
  && pass "collect of a 3D run rewrites its ensembles identically" \
  || { fail "collect of a 3D run"; cat "$work/collect.log"; }
"$gelnet" analyze "$work/out" --out "$work/reanalysed" > "$work/reanalyse.log" 2>&1 \
  && cmp -s "$work/reanalysed/y/hurst_table.csv" "$work/out/y/hurst_table.csv" \
  && cmp -s "$work/reanalysed/c0.000/r001/y/hurst.csv" "$work/out/c0.000/r001/y/hurst.csv" \
  && cmp -s "$work/reanalysed/saturation.csv" "$work/out/saturation.csv" \
  && pass "analyze of a 3D run recomputes its analysis identically from network.h5" \
  || { fail "analyze of a 3D run"; cat "$work/reanalyse.log"; }

# scripts/three_d_figures.py draws the surface and H_q(L) of the run (PNG
# files, one path per line) and refuses a run that is not 3D.
$py "$source_dir/scripts/three_d_figures.py" "$work/out" --out "$work/figures" > "$work/figures.log" 2>&1 \
  && [ "$(cat "$work/figures.log")" = "$work/figures/three_d_surfaces.png
$work/figures/three_d_hurst.png" ] \
  && [ "$(head -c 8 "$work/figures/three_d_surfaces.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] \
  && [ "$(head -c 8 "$work/figures/three_d_hurst.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] \
  && pass "three_d_figures.py draws the surfaces and H_q(L) as PNG" \
  || { fail "three_d_figures.py"; cat "$work/figures.log"; }
sed 's/dimension: 3/dimension: 2/' "$work/out/config.yaml" > "$work/out2d_config.yaml"
mkdir -p "$work/not3d" && cp "$work/out2d_config.yaml" "$work/not3d/config.yaml"
$py "$source_dir/scripts/three_d_figures.py" "$work/not3d" > "$work/figures.log" 2>&1
status=$?
[ $status -eq 1 ] && grep -q "not3d/config.yaml: not a 3D run" "$work/figures.log" && [ ! -e "$work/not3d/figures" ] \
  && pass "three_d_figures.py refuses a 2D run naming its config.yaml" \
  || { fail "three_d_figures.py on a 2D run ($status)"; cat "$work/figures.log"; }

# Bad 3D configurations: exit 2, file:line, key, what is allowed, nothing
# written.
sed 's/^  lz: 12$/  lz: 12\n  periodic_y: true/' "$config" > "$work/bad.yaml"
line=$(grep -n "periodic_y" "$work/bad.yaml" | cut -d: -f1)
rm -rf "$work/bad_out"
"$gelnet" run "$work/bad.yaml" --out "$work/bad_out" > "$work/bad.log" 2>&1
status=$?
[ $status -eq 2 ] && grep -q "bad.yaml:$line: key 'network.periodic_y': is a key of the 2D model only, not allowed with network.dimension 3 (.*bad.yaml:9); the keys of the other dimension are network.lz, analysis.samples_per_unit_3d" "$work/bad.log" \
  && [ ! -e "$work/bad_out" ] \
  && pass "network.periodic_y in a 3D network block -> exit 2 at its line, nothing written" \
  || { fail "network.periodic_y in a 3D network block ($status)"; cat "$work/bad.log"; }
sed 's/^  samples_per_unit_3d: 16$/  samples_per_unit: 64/' "$config" > "$work/bad.yaml"
line=$(grep -n "samples_per_unit: 64" "$work/bad.yaml" | cut -d: -f1)
rm -rf "$work/bad_out"
"$gelnet" run "$work/bad.yaml" --out "$work/bad_out" > "$work/bad.log" 2>&1
status=$?
[ $status -eq 2 ] && grep -q "bad.yaml:$line: key 'analysis.samples_per_unit': is a key of the 2D model only.*network.lz, analysis.samples_per_unit_3d" "$work/bad.log" \
  && [ ! -e "$work/bad_out" ] \
  && pass "analysis.samples_per_unit (the 2D sampling) with dimension 3 -> exit 2, nothing written" \
  || { fail "analysis.samples_per_unit with dimension 3 ($status)"; cat "$work/bad.log"; }
sed 's/^  samples_per_unit_3d: 16$/  samples_per_unit_3d: 24/' "$config" > "$work/bad.yaml"
rm -rf "$work/bad_out"
"$gelnet" run "$work/bad.yaml" --out "$work/bad_out" > "$work/bad.log" 2>&1
status=$?
[ $status -eq 2 ] && grep -q "key 'analysis.samples_per_unit_3d'" "$work/bad.log" && grep -q "16" "$work/bad.log" \
  && [ ! -e "$work/bad_out" ] \
  && pass "analysis.samples_per_unit_3d not a multiple of 16 -> exit 2: $(head -1 "$work/bad.log")" \
  || { fail "analysis.samples_per_unit_3d 24 ($status)"; cat "$work/bad.log"; }
rm -rf "$work/bad_out"
"$gelnet" run "$config" --out "$work/bad_out" --set relax.minimizer=fire > "$work/bad.log" 2>&1
status=$?
[ $status -eq 2 ] && grep -q "key 'relax.minimizer': fire relaxes 2D networks only, not allowed with network.dimension 3 (.*three_d.yaml:9); allowed: lbfgs, preconditioned_lbfgs" "$work/bad.log" \
  && [ ! -e "$work/bad_out" ] \
  && pass "a 2D minimiser with dimension 3 -> exit 2 naming lbfgs and preconditioned_lbfgs, nothing written" \
  || { fail "a 2D minimiser with dimension 3 ($status)"; cat "$work/bad.log"; }

echo "$passes passed, $failures failed"
[ $failures -eq 0 ]
