#!/usr/bin/python3
"""Plots the surface scaling of a gelnet run or analysis directory:
C_q(L)^(1/q) and the effective exponents H_q(L) (paper Figs. 5-6), one panel
pair per concentration (its ensemble/ directory), or for a single directory
holding correlation.csv and hurst.csv.

    /usr/bin/python3 scripts/plot_scaling.py RESULTS_DIR [-o scaling.png]
"""
import argparse
import glob
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

TABLE_LENGTH = 2 ** -3.5


def load(path):
    # deletechars="" keeps the dots of column names such as C_0.5.
    return np.genfromtxt(path, delimiter=",", names=True, deletechars="")


def orders(table, prefix):
    return [name[len(prefix):] for name in table.dtype.names
            if name.startswith(prefix)]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("directory")
    parser.add_argument("-o", "--output")
    args = parser.parse_args()

    panels = sorted(glob.glob(os.path.join(args.directory, "c*", "ensemble")))
    if not panels:
        panels = [args.directory]
    fig, axes = plt.subplots(2, len(panels), figsize=(4.5 * len(panels), 8),
                             squeeze=False)
    for column, directory in enumerate(panels):
        correlation = load(os.path.join(directory, "correlation.csv"))
        hurst = load(os.path.join(directory, "hurst.csv"))
        label = os.path.basename(os.path.dirname(directory)) if panels != [args.directory] else ""
        top, bottom = axes[0][column], axes[1][column]
        for q in orders(correlation, "C_"):
            value = correlation["C_" + q]
            top.loglog(correlation["L"], value ** (1 / float(q)),
                       label=f"q = {q}")
        for q in orders(hurst, "H_"):
            errors = "err_H_" + q
            if errors in hurst.dtype.names:
                bottom.errorbar(hurst["L"], hurst["H_" + q], yerr=hurst[errors],
                                label=f"q = {q}", capsize=2)
            else:
                bottom.semilogx(hurst["L"], hurst["H_" + q],
                                label=f"q = {q}")
        bottom.set_xscale("log")
        bottom.axvline(TABLE_LENGTH, color="grey", lw=0.5, ls="--")
        bottom.axhline(0.3, color="grey", lw=0.5, ls=":")
        top.set_title(label)
        top.set_xlabel("L")
        top.set_ylabel("C_q(L)^(1/q)")
        bottom.set_xlabel("L (midpoint of the doubling)")
        bottom.set_ylabel("H_q(L)")
        bottom.set_ylim(-0.2, 1.3)
        top.legend(fontsize=7)
        bottom.legend(fontsize=7)
    output = args.output or os.path.join(args.directory, "scaling.png")
    fig.tight_layout()
    fig.savefig(output, dpi=130)
    print(output)


if __name__ == "__main__":
    main()
