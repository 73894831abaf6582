#!/usr/bin/python3
"""Growth of iterations per doubling of the linear size, from the CSVs of
benchmarks/studies/measure_preconditioned.sh.

Least-squares fit of log2(iterations) = a + b log2(lx) over every converged
run of one variant (every network of every size counts once), reported as
the growth factor 2^b per doubling with its standard error, and the
geometric mean and range of the iterations per size.

    /usr/bin/python3 benchmarks/studies/iteration_growth.py CSV [CSV ...] [--variant pcl]
        [--min-lx 64] [--max-lx 1024]

--variant takes a comma list: a run of a later variant replaces the run of
an earlier one on the same network (lx and seed), e.g. pcl,pcl_nostall for
the rows re-measured with the stall rule off.

Prints one line per size and the fit; the exit status is 1 if no size has a
converged run.
"""
import argparse
import csv
import math
import sys

import numpy as np


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv", nargs="+")
    parser.add_argument("--variant", default="pcl")
    parser.add_argument("--min-lx", type=int, default=0)
    parser.add_argument("--max-lx", type=int, default=1 << 30)
    args = parser.parse_args()

    variants = args.variant.split(",")
    # (lx, seed) -> (variant rank, iterations); a later variant, or a later
    # row of the same variant, replaces an earlier one.
    runs = {}
    for path in args.csv:
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                if row["variant"] not in variants or row["converged"] != "true":
                    continue
                lx = int(row["lx"])
                if not args.min_lx <= lx <= args.max_lx:
                    continue
                rank = variants.index(row["variant"])
                key = (lx, row.get("seed", ""))
                if key not in runs or runs[key][0] <= rank:
                    runs[key] = (rank, int(row["iterations"]))
    runs = {key: n for key, (_, n) in runs.items()}
    if not runs:
        print("no converged %s runs" % args.variant, file=sys.stderr)
        return 1
    sizes = sorted({lx for lx, _ in runs})
    print("%6s %8s %10s %14s" % ("lx", "networks", "geo.mean", "range"))
    for lx in sizes:
        counts = [n for (l, _), n in runs.items() if l == lx]
        print("%6d %8d %10.0f %8d-%-6d" % (
            lx, len(counts), math.exp(np.mean(np.log(counts))),
            min(counts), max(counts)))
    x = np.array([math.log2(lx) for lx, _ in runs])
    y = np.array([math.log2(n) for n in runs.values()])
    if len(sizes) < 2:
        print("one size only: no growth fit")
        return 0
    design = np.vstack([np.ones_like(x), x]).T
    coefficients, residual, _, _ = np.linalg.lstsq(design, y, rcond=None)
    slope = coefficients[1]
    dof = len(x) - 2
    sigma2 = float(np.sum((y - design @ coefficients) ** 2)) / max(dof, 1)
    slope_error = math.sqrt(sigma2 / float(np.sum((x - x.mean()) ** 2)))
    growth = 2.0 ** slope
    # d(2^b) = 2^b ln 2 db
    print("growth per doubling: %.3f +- %.3f (%d runs, %d sizes)" % (
        growth, growth * math.log(2.0) * slope_error, len(x), len(sizes)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
