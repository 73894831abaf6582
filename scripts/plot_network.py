#!/usr/bin/python3
"""Draws a relaxed network from network.h5: springs coloured by strain
(l - l0) / l0, the substrate row in black (a periodic bulk: its pinned node;
the springs across the y seam reach past the top of the box).

    /usr/bin/python3 scripts/plot_network.py OUT/c0.400/r000/network.h5 [-o network.png]
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from network_drawing import draw_network, load_network  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("network", help="network.h5 written by gelnet run")
    parser.add_argument("-o", "--output", help="PNG file (default: next to the input)")
    args = parser.parse_args()

    net = load_network(args.network)
    lx = net["lx"]
    height = net["period_y"] if net["periodic_y"] else net["position"][:, 1].max()
    fig, ax = plt.subplots(figsize=(10, 10 * height / lx + 1))
    lines = draw_network(ax, net)
    ax.set_xlabel("x (lattice units)")
    ax.set_ylabel("y")
    ax.set_title(f"relaxed network, c = {net['vacancy_concentration']:.3f}, seed {net['seed']}")
    fig.colorbar(lines, ax=ax, label="strain (l - l0) / l0", shrink=0.6)
    output = args.output or args.network.rsplit(".", 1)[0] + ".png"
    fig.savefig(output, dpi=150, bbox_inches="tight")
    print(output)


if __name__ == "__main__":
    main()
