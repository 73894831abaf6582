#!/usr/bin/python3
"""Wall time and iterations each minimiser of a `gelnet compare` directory
needs to come within a relative gap of the final energy the reference
minimiser reached on the same network: the paper's "equivalent final
energies" made a number.

    /usr/bin/python3 benchmarks/studies/time_to_energy.py COMPARE_DIR [--gaps 1e-2,1e-3,1e-4]
        [-o time_to_energy.csv]

For every network (concentration c, realisation r) E_ref is the final energy
of `--reference` (default fused_lbfgs); for every gap g the first trace point
with E <= E_ref (1 + g) gives the wall time and the iteration (traces are
sampled logarithmically, so both are upper bounds within one sample). A
minimiser that ends in another local minimum may never get there, or get
below E_ref. Prints one row per (minimiser, c, gap): the median over
realisations of the time and of its ratio to the reference's own time to the
same threshold; "-" where the minimiser never got there.
"""
import argparse
import csv
import glob
import os
import sys

import numpy as np


def load_trace(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    return np.atleast_1d(data)


def first_below(trace, threshold):
    hits = np.nonzero(trace["energy"] <= threshold)[0]
    if hits.size == 0:
        return None
    i = hits[0]
    return float(trace["seconds"][i]), int(trace["iteration"][i])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("directory")
    parser.add_argument("--gaps", default="1e-2,1e-3,1e-4")
    parser.add_argument("--reference", default="fused_lbfgs")
    parser.add_argument("-o", "--output")
    args = parser.parse_args()
    gaps = [float(g) for g in args.gaps.split(",")]
    minimizers = sorted(d for d in os.listdir(args.directory)
                        if os.path.isdir(os.path.join(args.directory, d)))
    traces = {}
    for m in minimizers:
        for path in glob.glob(os.path.join(args.directory, m, "c*", "r*",
                                           "trace.csv")):
            run = os.path.relpath(os.path.dirname(path),
                                  os.path.join(args.directory, m))
            traces[(m, run)] = load_trace(path)
    runs = sorted({run for (_, run) in traces})
    if not runs:
        sys.exit("no trace.csv under " + args.directory)
    rows = []
    for gap in gaps:
        for m in minimizers:
            for c in sorted({run.split(os.sep)[0] for run in runs}):
                times, ratios, iterations = [], [], []
                reached = total = 0
                for run in runs:
                    if not run.startswith(c + os.sep):
                        continue
                    if (m, run) not in traces or \
                            (args.reference, run) not in traces:
                        continue
                    e_ref = traces[(args.reference, run)]["energy"][-1]
                    threshold = e_ref * (1.0 + gap)
                    total += 1
                    hit = first_below(traces[(m, run)], threshold)
                    if hit is None:
                        continue
                    reached += 1
                    times.append(hit[0])
                    iterations.append(hit[1])
                    ref = first_below(traces[(args.reference, run)],
                                      threshold)
                    if ref is not None and ref[0] > 0:
                        ratios.append(hit[0] / ref[0])
                rows.append({
                    "minimizer": m,
                    "concentration": c[1:],
                    "gap": gap,
                    "reached": "%d/%d" % (reached, total),
                    "median_seconds": np.median(times) if times else np.nan,
                    "median_iterations":
                        np.median(iterations) if iterations else np.nan,
                    "median_ratio_to_reference":
                        np.median(ratios) if ratios else np.nan,
                })
    header = list(rows[0].keys())
    print("%-17s %6s %7s %8s %10s %11s %9s" %
          ("minimizer", "c", "gap", "reached", "seconds", "iterations",
           "x " + args.reference[:6]))
    for row in rows:
        def fmt(v, spec):
            return "-" if v != v else spec % v
        print("%-17s %6s %7.0e %8s %10s %11s %9s" %
              (row["minimizer"], row["concentration"], row["gap"],
               row["reached"], fmt(row["median_seconds"], "%.2f"),
               fmt(row["median_iterations"], "%.0f"),
               fmt(row["median_ratio_to_reference"], "%.1f")))
    if args.output:
        with open(args.output, "w", newline="") as out:
            writer = csv.DictWriter(out, fieldnames=header)
            writer.writeheader()
            writer.writerows(rows)


if __name__ == "__main__":
    main()
