#!/usr/bin/python3
"""Recovery of known exponents from synthetic images (benchmarks/studies/afm_recovery.sh).

    /usr/bin/python3 benchmarks/studies/afm_recovery.py WORK_DIR OUT_DIR

For each H and each case (raw: no levelling; levelled: the default per-row
line subtraction; steps: with terrace steps, no levelling), at each midpoint
L = sqrt(2) lag (lag = 1, 2, 4, 8, 16 pixels): the mean over the images of
H_q(L) (each image's H_q from its row-averaged C_q), the standard error of
that mean from the image-to-image spread (independent images), the mean of
the error gelnet states for one image (jackknife over its rows), and the
generator's exact expectation (gelnet synthetic-image --expected: the same
for every q). z = (mean - expected) / standard error. Writes recovery.csv
and recovery.md into OUT_DIR.
"""
import csv
import glob
import math
import os
import sys

import numpy as np

LAGS = [1, 2, 4, 8, 16]


def read_csv(path):
    """Columns of a CSV file of numbers by their names as written ("H_0.5":
    genfromtxt's own names drop the dot), each a float array."""
    with open(path, newline="") as f:
        rows = [row for row in csv.reader(f) if row]
    names, body = rows[0], rows[1:]
    try:
        data = np.array(body, dtype=float).reshape(len(body), len(names))
    except ValueError as error:
        sys.exit(f"{os.path.basename(sys.argv[0])}: {path}: not a table of numbers under its header: {error}")
    return {name: data[:, i] for i, name in enumerate(names)}


def main():
    if len(sys.argv) != 3 or sys.argv[1] in ("-h", "--help"):
        print(__doc__.strip().split("\n\n")[1], file=sys.stderr)
        sys.exit(0 if sys.argv[1:2] in (["-h"], ["--help"]) else 2)
    work, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    rows = []
    for case in ("raw", "levelled", "steps"):
        for hurst in ("0.3", "0.5", "0.8"):
            expected = read_csv(os.path.join(work, f"expected_H{hurst}.csv"))
            runs = sorted(glob.glob(os.path.join(work, case, f"H{hurst}_s*.gwy")))
            if not runs:
                continue
            curves = [read_csv(os.path.join(r, "hurst.csv")) for r in runs]
            qs = [n[2:] for n in curves[0] if n.startswith("H_")]
            for lag in LAGS:
                length = math.sqrt(2) * lag
                i = int(np.argmin(np.abs(curves[0]["L"] / length - 1)))
                if abs(curves[0]["L"][i] / length - 1) > 1e-9:
                    continue
                k = int(np.argmin(np.abs(expected["lag"] - lag)))
                h_expected = expected["H"][k] if case != "steps" else float("nan")
                for q in qs:
                    values = np.array([c["H_" + q][i] for c in curves])
                    stated = np.array([c["err_H_" + q][i] for c in curves])
                    mean = values.mean()
                    error = values.std(ddof=1) / math.sqrt(len(values))
                    rows.append(dict(case=case, hurst=float(hurst), lag=lag,
                                     L=length, q=float(q), images=len(values),
                                     mean=mean, error=error,
                                     spread=values.std(ddof=1),
                                     stated=stated.mean(),
                                     expected=h_expected,
                                     z=(mean - h_expected) / error))
    names = ["case", "hurst", "lag", "L", "q", "images", "mean", "error",
             "spread", "stated", "expected", "z"]
    with open(os.path.join(out, "recovery.csv"), "w") as f:
        f.write(",".join(names) + "\n")
        for r in rows:
            f.write(",".join(r[n] if isinstance(r[n], str) else f"{r[n]:.6g}"
                             for n in names) + "\n")
    with open(os.path.join(out, "recovery.md"), "w") as f:
        for case in ("raw", "levelled"):
            f.write(f"\n{case}: H_2 (mean over images ± standard error; "
                    "expected; z; image-to-image spread / error stated for "
                    "one image)\n\n")
            f.write("| H | " + " | ".join(f"L = {math.sqrt(2) * l:.3g}" for l in LAGS)
                    + " |\n" + "|---" * (1 + len(LAGS)) + "|\n")
            for hurst in (0.3, 0.5, 0.8):
                cells = []
                for lag in LAGS:
                    r = [x for x in rows if x["case"] == case and x["hurst"] == hurst
                         and x["lag"] == lag and x["q"] == 2.0]
                    if not r:
                        cells.append("")
                        continue
                    r = r[0]
                    cells.append(f"{r['mean']:.3f} ± {r['error']:.3f}; "
                                 f"{r['expected']:.3f}; z {r['z']:+.1f}; "
                                 f"{r['spread'] / r['stated']:.1f}x")
                f.write(f"| {hurst:g} | " + " | ".join(cells) + " |\n")
        worst = max((abs(r["z"]) for r in rows if r["case"] == "raw"), default=0)
        f.write(f"\nraw, every q and L: largest |z| = {worst:.2f} over "
                f"{sum(1 for r in rows if r['case'] == 'raw')} cells\n")
        f.write("\nsteps (8 terrace edges, rise sd 2): H_0.5 - H_2.5 "
                "(mean ± standard error)\n\n")
        f.write("| H | " + " | ".join(f"L = {math.sqrt(2) * l:.3g}" for l in LAGS)
                + " |\n" + "|---" * (1 + len(LAGS)) + "|\n")
        for case, label in (("raw", "no steps"), ("steps", "steps")):
            for hurst in (0.3, 0.5, 0.8):
                cells = []
                for lag in LAGS:
                    sel = {x["q"]: x for x in rows if x["case"] == case
                           and x["hurst"] == hurst and x["lag"] == lag}
                    if 0.5 not in sel or 2.5 not in sel:
                        cells.append("")
                        continue
                    d = sel[0.5]["mean"] - sel[2.5]["mean"]
                    e = math.hypot(sel[0.5]["error"], sel[2.5]["error"])
                    cells.append(f"{d:+.3f} ± {e:.3f}")
                f.write(f"| {hurst:g} ({label}) | " + " | ".join(cells) + " |\n")
    print(open(os.path.join(out, "recovery.md")).read())


if __name__ == "__main__":
    main()
