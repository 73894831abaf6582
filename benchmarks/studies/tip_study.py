#!/usr/bin/python3
"""The tip study's tables and figure from a tip-sweep directory.

    /usr/bin/python3 benchmarks/studies/tip_study.py SWEEP_DIR OUT_DIR [--label NAME]

SWEEP_DIR is the output of a run or re-analysis with analysis.tips (it has
tips/NN_LABEL/cC/ensemble/hurst.csv). Writes into OUT_DIR:

- NAME_hurst.csv: one row per (tip, concentration, L) at the midpoints
  L = 2^-3.5, 2^0.5, 2^2.5, 2^4.5 (lattice units): the tip, its size, H_q with
  jackknife errors, and the spread H_0.5 - H_2.5 (zero for a self-affine
  surface) with its error (the two errors added in quadrature: an upper
  bound, the two are positively correlated);
- NAME_hurst.md: the same as Markdown tables (one per concentration);
- NAME_hurst.png: H_q(L) of the raw surface and of three tips per
  concentration, and the spread against the tip size at each L.
"""
import argparse
import csv
import glob
import math
import os
import re
import sys

import numpy as np

LENGTHS = [2 ** -3.5, 2 ** 0.5, 2 ** 2.5, 2 ** 4.5]
LENGTH_NAMES = ["2^-3.5", "2^0.5", "2^2.5", "2^4.5"]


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


def tip_size(shape, name):
    """(size, unit) of a tip from its directory name: radius or width."""
    match = re.search(r"_(r|w)([0-9.e+-]+)", name)
    if shape == "none" or not match:
        return 0.0, ""
    return float(match.group(2)), "radius" if match.group(1) == "r" else "width"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("sweep")
    parser.add_argument("out")
    parser.add_argument("--label", default="tips")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)

    rows = []
    curves = {}
    for tip_dir in sorted(glob.glob(os.path.join(args.sweep, "tips", "*"))):
        name = os.path.basename(tip_dir)
        index, _, label = name.partition("_")
        shape = label.split("_r")[0].split("_w")[0]
        if shape.startswith("running_average"):
            shape = "running_average"
        size, _ = tip_size(shape, label)
        for ensemble in sorted(glob.glob(os.path.join(tip_dir, "c*", "ensemble"))):
            c = float(os.path.basename(os.path.dirname(ensemble))[1:])
            hurst = read_csv(os.path.join(ensemble, "hurst.csv"))
            qs = [n[2:] for n in hurst if n.startswith("H_")]
            curves[(label, c)] = (hurst, qs)
            for length, length_name in zip(LENGTHS, LENGTH_NAMES):
                i = int(np.argmin(np.abs(hurst["L"] / length - 1)))
                if abs(hurst["L"][i] / length - 1) > 1e-6:
                    continue
                values = [hurst["H_" + q][i] for q in qs]
                # One realisation: no jackknife, no err_ columns.
                errors = [hurst["err_H_" + q][i] if "err_H_" + q in hurst
                          else float("nan") for q in qs]
                spread = values[0] - values[-1]
                spread_error = math.hypot(errors[0], errors[-1])
                rows.append((int(index), label, shape, size, c, length_name,
                             hurst["L"][i], values, errors, spread, spread_error))
    if not rows:
        raise SystemExit(f"{args.sweep}: no tips/*/c*/ensemble/hurst.csv")
    qs = curves[next(iter(curves))][1]

    csv_path = os.path.join(args.out, args.label + "_hurst.csv")
    with open(csv_path, "w") as out:
        out.write("tip,label,shape,size,vacancy_concentration,L,"
                  + ",".join("H_" + q for q in qs) + ","
                  + ",".join("err_H_" + q for q in qs)
                  + ",spread,err_spread\n")
        for r in rows:
            out.write(f"{r[0]},{r[1]},{r[2]},{r[3]:g},{r[4]:g},{r[6]!r},"
                      + ",".join(f"{v:.6f}" for v in r[7]) + ","
                      + ",".join(f"{e:.6f}" for e in r[8])
                      + f",{r[9]:.6f},{r[10]:.6f}\n")

    md_path = os.path.join(args.out, args.label + "_hurst.md")
    with open(md_path, "w") as out:
        for c in sorted({r[4] for r in rows}):
            out.write(f"\nc = {c:g}: H_0.5 - H_2.5 (and H_2) at L = "
                      + ", ".join(LENGTH_NAMES) + "\n\n")
            out.write("| tip | " + " | ".join(
                f"L = {n}: spread / H_2" for n in LENGTH_NAMES) + " |\n")
            out.write("|---" * (1 + len(LENGTH_NAMES)) + "|\n")
            by_tip = {}
            for r in rows:
                if r[4] == c:
                    by_tip.setdefault((r[0], r[1]), {})[r[5]] = r
            for (_, label), cells in sorted(by_tip.items()):
                text = []
                for n in LENGTH_NAMES:
                    if n not in cells:
                        text.append("")
                        continue
                    r = cells[n]
                    h2 = r[7][qs.index("2")] if "2" in qs else float("nan")
                    text.append(f"{r[9]:+.3f} ± {r[10]:.3f} / {h2:.3f}")
                out.write(f"| `{label}` | " + " | ".join(text) + " |\n")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    concentrations = sorted({r[4] for r in rows})
    fig, axes = plt.subplots(2, len(concentrations),
                             figsize=(4.2 * len(concentrations), 7.5),
                             squeeze=False)
    labels = sorted({r[1] for r in rows}, key=lambda s: [x[0] for x in rows if x[1] == s][0])
    shown = [l for l in labels if l == "none"]
    shown += [l for l in labels if l in ("running_average_w2", "paraboloid_r1")]
    styles = ["-", "--", ":", "-."]
    for j, c in enumerate(concentrations):
        ax = axes[0][j]
        for k, label in enumerate(shown):
            if (label, c) not in curves:
                continue
            hurst, _ = curves[(label, c)]
            for iq, q in enumerate(qs):
                ax.semilogx(hurst["L"], hurst["H_" + q], styles[k % 4],
                            color=plt.cm.viridis(iq / max(len(qs) - 1, 1)),
                            label=(f"{label} ({styles[k % 4]})" if iq == 0 else None))
        for iq, q in enumerate(qs):
            ax.plot([], [], "-", color=plt.cm.viridis(iq / max(len(qs) - 1, 1)),
                    label=f"q = {q}")
        ax.set_title(f"c = {c:g}")
        ax.set_xlabel("L (lattice units)")
        ax.set_ylabel("H_q(L)")
        ax.set_ylim(-0.1, 1.4)
        ax.legend(fontsize=7)
        ax = axes[1][j]
        for shape, marker in (("paraboloid", "o"), ("running_average", "s")):
            for n, length_name in enumerate(LENGTH_NAMES):
                pts = sorted((r[3], r[9], r[10]) for r in rows
                             if r[4] == c and r[2] == shape and r[5] == length_name)
                if not pts:
                    continue
                x, y, e = zip(*pts)
                e = None if all(math.isnan(v) for v in e) else e
                ax.errorbar(x, y, yerr=e, marker=marker, ms=4,
                            color=plt.cm.plasma(n / len(LENGTH_NAMES)),
                            ls="-" if shape == "paraboloid" else "--",
                            label=f"{shape} L={length_name}")
            raw = [r for r in rows if r[4] == c and r[2] == "none"]
            for r in raw:
                n = LENGTH_NAMES.index(r[5])
                ax.axhline(r[9], color=plt.cm.plasma(n / len(LENGTH_NAMES)),
                           lw=0.6, ls=":")
        ax.set_xscale("log")
        ax.axhline(0, color="k", lw=0.5)
        ax.set_xlabel("tip radius or window width (lattice units)")
        ax.set_ylabel("H_0.5 - H_2.5")
        ax.legend(fontsize=6)
    fig.suptitle("Tip-seen surfaces: dotted lines in the lower row are the raw surface's")
    fig.tight_layout()
    png_path = os.path.join(args.out, args.label + "_hurst.png")
    fig.savefig(png_path, dpi=110)
    print(f"wrote {csv_path}, {md_path}, {png_path}")


if __name__ == "__main__":
    main()
