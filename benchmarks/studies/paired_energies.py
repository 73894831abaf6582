#!/usr/bin/python3
"""Network-by-network energy differences between gelnet run directories.

    /usr/bin/python3 benchmarks/studies/paired_energies.py REFERENCE RUN [RUN ...] [--csv OUT]

Each argument is a `gelnet run` output directory (or several joined by
commas, e.g. two runs that split the concentrations). Runs of the same
config and seed hold the same networks, so realisation r at concentration c
can be compared directly: for every RUN and concentration this prints the
mean relative difference of the energy per spring from REFERENCE, in percent,
its standard error over the realisations, how many networks are higher,
and the convergence and mean iterations of RUN. --csv also writes those rows.
"""
import argparse
import csv
import glob
import math
import os
import sys

import yaml


def read_summary(path):
    """A task's summary.yaml (yaml.safe_load: numbers as numbers, converged
    as a bool)."""
    try:
        with open(path) as f:
            summary = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as error:
        mark = getattr(error, "problem_mark", None)
        where = f"{path}:{mark.line + 1}" if mark is not None else path
        sys.exit(f"{os.path.basename(sys.argv[0])}: {where}: {getattr(error, 'problem', None) or error}")
    if not isinstance(summary, dict):
        sys.exit(f"{os.path.basename(sys.argv[0])}: {path}: not a summary (no key: value mapping)")
    return summary


def load(spec):
    """{(concentration dir, realisation dir): summary dict} of a run."""
    runs = {}
    for directory in spec.split(","):
        files = glob.glob(os.path.join(directory, "c*", "r*", "summary.yaml"))
        if not files:
            sys.exit(f"paired_energies.py: no c*/r*/summary.yaml under {directory}")
        for path in files:
            parts = path.split(os.sep)
            runs[(parts[-3], parts[-2])] = read_summary(path)
    return runs


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("reference")
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--csv", help="also write the rows to this file")
    args = parser.parse_args()
    reference = load(args.reference)
    rows = []
    for spec in args.runs:
        run = load(spec)
        for concentration in sorted({key[0] for key in reference}):
            keys = sorted(k for k in reference if k[0] == concentration and k in run)
            if len(keys) < 2:
                continue
            diffs = [100.0 * (float(run[k]["energy_per_spring"]) /
                              float(reference[k]["energy_per_spring"]) - 1.0)
                     for k in keys]
            n = len(diffs)
            mean = sum(diffs) / n
            error = math.sqrt(sum((d - mean) ** 2 for d in diffs) / (n - 1) / n)
            rows.append({
                "run": spec,
                "lx": run[keys[0]].get("lx", ""),
                "ly": run[keys[0]].get("ly", ""),
                "vacancy_concentration": float(concentration[1:]),
                "networks": n,
                "energy_difference_percent": round(mean, 4),
                "energy_difference_error_percent": round(error, 4),
                "higher": sum(d > 0 for d in diffs),
                "converged": sum(run[k]["converged"] is True for k in keys),
                "reference_converged": sum(reference[k]["converged"] is True
                                           for k in keys),
                "mean_iterations": round(sum(int(run[k]["iterations"]) for k in keys) / n),
                "mean_wall_seconds": round(sum(float(run[k]["wall_seconds"])
                                               for k in keys) / n, 3),
            })
    for row in rows:
        print(f"{row['run']:40s} c={row['vacancy_concentration']:.3f}: "
              f"{row['energy_difference_percent']:+.2f}% +- "
              f"{row['energy_difference_error_percent']:.2f}%, higher in "
              f"{row['higher']}/{row['networks']}, converged "
              f"{row['converged']}/{row['networks']}, "
              f"{row['mean_iterations']} iterations")
    if args.csv:
        with open(args.csv, "w", newline="") as out:
            writer = csv.DictWriter(out, fieldnames=list(rows[0]), lineterminator="\n")
            writer.writeheader()
            writer.writerows(rows)


if __name__ == "__main__":
    main()
