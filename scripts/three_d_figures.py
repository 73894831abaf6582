#!/usr/bin/python3
"""Draws a 3D run of gelnet (network.dimension: 3) as PNG files.

    /usr/bin/python3 scripts/three_d_figures.py RUN_DIR [--out DIR]

Writes into DIR (default RUN_DIR/figures):
  three_d_surfaces.png  h(x, y) of the first realisation of every
                        concentration (RUN_DIR/cC/r000/surface.npy), as images
                        on a common colour scale
  three_d_hurst.png     the ensemble's H_q(L) of every concentration, along x
                        (RUN_DIR/cC/ensemble/hurst.csv, solid) and along y
                        (RUN_DIR/y/cC/ensemble/hurst.csv, dashed), with their
                        jackknife errors
Every PNG written is printed on stdout. A directory that is not a 3D run, or
a missing or malformed file, is an error (exit status 1) naming it. The
files are described in docs/outputs.md, "3D runs".
"""
import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

DPI = 120


class DataError(Exception):
    """A missing or malformed input; the message names the file."""


def read_hurst(path):
    if not path.is_file():
        raise DataError(f"{path}: missing")
    table = np.genfromtxt(path, delimiter=",", names=True, deletechars="")
    names = table.dtype.names or ()
    if "L" not in names or table.size == 0:
        raise DataError(f"{path}: not a hurst.csv (no L column or no rows)")
    table = np.atleast_1d(table)
    qs = [name[2:] for name in names if name.startswith("H_")]
    return table, qs


def concentrations(run, config):
    dirs = []
    values = config["network"]["vacancy_concentrations"]
    for c in values if isinstance(values, list) else [values]:
        d = f"c{float(c):.3f}"
        if (run / d).is_dir():
            dirs.append((float(c), d))
    if not dirs:
        raise DataError(f"{run}: no concentration directories")
    return dirs


def draw_surfaces(run, cs, spacing, out):
    images = []
    for c, d in cs:
        path = run / d / "r000" / "surface.npy"
        if not path.is_file():
            raise DataError(f"{path}: missing")
        h = np.load(path)
        if h.ndim != 2:
            raise DataError(f"{path}: not a 2-D array")
        images.append((c, h))
    low = min(float(h.min()) for _, h in images)
    high = max(float(h.max()) for _, h in images)
    fig, axes = plt.subplots(1, len(images), figsize=(4.2 * len(images), 4), squeeze=False)
    for ax, (c, h) in zip(axes[0], images):
        ny, nx = h.shape
        shown = ax.imshow(h, origin="lower", extent=(0, nx * spacing, 0, ny * spacing),
                          vmin=low, vmax=high, cmap="viridis")
        ax.set_title(f"c = {c:g}, realisation 0")
        ax.set_xlabel("x")
        ax.set_ylabel("y")
    fig.colorbar(shown, ax=axes[0].tolist(), label="h(x, y)")
    path = out / "three_d_surfaces.png"
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def draw_hurst(run, cs, out):
    fig, axes = plt.subplots(1, len(cs), figsize=(4.5 * len(cs), 4), squeeze=False, sharey=True)
    for ax, (c, d) in zip(axes[0], cs):
        for prefix, style, axis in (("", "-", "x"), ("y/", "--", "y")):
            table, qs = read_hurst(run / prefix / d / "ensemble" / "hurst.csv")
            for i, q in enumerate(qs):
                err_name = "err_H_" + q
                err = table[err_name] if err_name in table.dtype.names else None
                ax.errorbar(table["L"], table["H_" + q], yerr=err, fmt=style, color=f"C{i}",
                            capsize=2, label=f"q = {q}, {axis}" if axis == "x" or i == 0 else None)
        ax.set_xscale("log")
        ax.set_xlabel("L")
        ax.set_title(f"c = {c:g}")
    axes[0][0].set_ylabel("H_q(L)  (x solid, y dashed)")
    axes[0][0].legend(fontsize=7)
    path = out / "three_d_hurst.png"
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("run", type=Path, help="the output directory of a 3D gelnet run")
    parser.add_argument("--out", type=Path, help="where the PNG files go (default RUN/figures)")
    args = parser.parse_args()
    run = args.run
    try:
        config_path = run / "config.yaml"
        if not config_path.is_file():
            raise DataError(f"{config_path}: missing (not a gelnet run directory)")
        config = yaml.safe_load(open(config_path))
        if config.get("network", {}).get("dimension") != 3:
            raise DataError(f"{config_path}: not a 3D run (network.dimension is not 3)")
        spacing = 1.0 / float(config["analysis"]["samples_per_unit_3d"])
        cs = concentrations(run, config)
        out = args.out or run / "figures"
        out.mkdir(parents=True, exist_ok=True)
        for path in (draw_surfaces(run, cs, spacing, out), draw_hurst(run, cs, out)):
            print(path)
    except DataError as e:
        print(f"three_d_figures.py: error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
