#!/usr/bin/python3
"""Plots max force and energy against wall time for every minimiser of a
`gelnet compare` directory (realisation r000 of each concentration).

    /usr/bin/python3 benchmarks/studies/plot_comparison.py COMPARE_DIR [-o comparison.png]
"""
import argparse
import glob
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("directory")
    parser.add_argument("-o", "--output")
    args = parser.parse_args()
    variants = sorted(d for d in os.listdir(args.directory)
                      if os.path.isdir(os.path.join(args.directory, d)))
    concentrations = sorted({os.path.basename(p) for v in variants for p in
                             glob.glob(os.path.join(args.directory, v, "c*"))
                             if os.path.isdir(p)})
    fig, axes = plt.subplots(2, max(1, len(concentrations)),
                             figsize=(6 * max(1, len(concentrations)), 8),
                             squeeze=False)
    for column, c in enumerate(concentrations):
        traces = {}
        for v in variants:
            path = os.path.join(args.directory, v, c, "r000", "trace.csv")
            if os.path.exists(path):
                traces[v] = np.genfromtxt(path, delimiter=",", names=True)
        if not traces:
            continue
        lowest = min(t["energy"].min() for t in traces.values())
        for v, t in traces.items():
            seconds = np.maximum(t["seconds"], 1e-4)
            axes[0][column].loglog(seconds, t["max_force"], label=v)
            axes[1][column].loglog(seconds, t["energy"] - lowest + 1e-12, label=v)
        axes[0][column].set_title(c)
        axes[0][column].set_ylabel("max force |dE/dx|")
        axes[1][column].set_ylabel("E - lowest final E (all variants)")
        for row in (0, 1):
            axes[row][column].set_xlabel("wall time (s)")
            axes[row][column].legend(fontsize=8)
    fig.tight_layout()
    output = args.output or os.path.join(args.directory, "comparison.png")
    fig.savefig(output, dpi=120)
    print(output)


if __name__ == "__main__":
    main()
