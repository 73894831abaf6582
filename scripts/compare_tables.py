#!/usr/bin/python3
"""Compares two gelnet CSV tables (e.g. hurst_table.csv) column by column:
exits 1 and names every entry whose difference exceeds the tolerance.

    /usr/bin/python3 scripts/compare_tables.py STORED.csv NEW.csv [--atol 5e-3] [--columns H_]
"""
import argparse
import sys

import numpy as np


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("stored")
    parser.add_argument("new")
    parser.add_argument("--atol", type=float, default=5e-3)
    parser.add_argument("--columns", default="",
                        help="compare only columns starting with this prefix")
    args = parser.parse_args()
    load = lambda p: np.genfromtxt(p, delimiter=",", names=True, deletechars="",
                                   ndmin=1)
    stored, new = load(args.stored), load(args.new)
    if stored.dtype.names != new.dtype.names or stored.shape != new.shape:
        print(f"tables differ in shape or columns: {stored.dtype.names} "
              f"{stored.shape} vs {new.dtype.names} {new.shape}")
        return 1
    bad = 0
    for name in stored.dtype.names:
        if not name.startswith(args.columns):
            continue
        for row, (a, b) in enumerate(zip(stored[name], new[name])):
            if np.isnan(a) and np.isnan(b):
                continue
            if not abs(a - b) <= args.atol:
                print(f"row {row} {name}: stored {a:.6g}, new {b:.6g}, "
                      f"difference {abs(a - b):.3g} > {args.atol:g}")
                bad += 1
    print(f"{args.new}: {bad} entries outside {args.atol:g} of {args.stored}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
