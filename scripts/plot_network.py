#!/usr/bin/python3
"""Draws a relaxed network from network.h5: springs coloured by strain
(l - l0) / l0, the substrate row in black.

    /usr/bin/python3 scripts/plot_network.py OUT/c0.400/r000/network.h5 [-o network.png]
"""
import argparse

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("network", help="network.h5 written by gelnet run")
    parser.add_argument("-o", "--output", help="PNG file (default: next to the input)")
    args = parser.parse_args()

    with h5py.File(args.network, "r") as f:
        lx = int(f.attrs["lx"])
        position = f["/nodes/position"][...]
        fixed = f["/nodes/fixed"][...].astype(bool)
        ends = f["/springs/nodes"][...]
        shift = f["/springs/image_shift"][...]
        rest_length = f["/springs/rest_length"][...]
        c = float(f.attrs["vacancy_concentration"])
        seed = int(f.attrs["seed"])

    start = position[ends[:, 0]]
    end = position[ends[:, 1]].copy()
    end[:, 0] += shift * lx  # unwrap across the periodic boundary
    length = np.hypot(*(end - start).T)
    strain = (length - rest_length) / rest_length
    segments = np.stack([start, end], axis=1)

    fig, ax = plt.subplots(figsize=(10, 10 * position[:, 1].max() / lx + 1))
    limit = np.percentile(np.abs(strain), 98)
    lines = LineCollection(segments, cmap="coolwarm", linewidths=0.6)
    lines.set_array(strain)
    lines.set_clim(-limit, limit)
    ax.add_collection(lines)
    ax.plot(position[fixed, 0], position[fixed, 1], "k.", markersize=2)
    ax.set_xlim(-1, lx + 1)
    ax.set_ylim(-1, position[:, 1].max() + 1)
    ax.set_aspect("equal")
    ax.set_xlabel("x (lattice units)")
    ax.set_ylabel("y")
    ax.set_title(f"relaxed network, c = {c:.3f}, seed {seed}")
    fig.colorbar(lines, ax=ax, label="strain (l - l0) / l0", shrink=0.6)
    output = args.output or args.network.rsplit(".", 1)[0] + ".png"
    fig.savefig(output, dpi=150, bbox_inches="tight")
    print(output)


if __name__ == "__main__":
    main()
