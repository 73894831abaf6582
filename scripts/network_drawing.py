"""Reading and drawing a relaxed network from network.h5 (shared by
plot_network.py and figures.py).

network.h5 (gelnet-network-1): attributes lx, ly, seed, vacancy_concentration;
/nodes/position (n x 2), /nodes/fixed (substrate flag); /springs/nodes (m x 2
node indices), /springs/image_shift (periodic image of the second end, in
units of lx), /springs/rest_length; with the attribute periodic_y (a periodic
bulk) also /springs/image_shift_y (the image in y, in units of ly sqrt(3)/2).
Files without them are not periodic in y.
"""
import h5py
import numpy as np
from matplotlib.collections import LineCollection


def load_network(path):
    """The arrays of network.h5 that the drawings need, plus each spring's
    unwrapped segment and strain (l - l0) / l0."""
    with h5py.File(path, "r") as f:
        lx = int(f.attrs["lx"])
        net = {
            "lx": lx,
            "ly": int(f.attrs["ly"]),
            "vacancy_concentration": float(f.attrs["vacancy_concentration"]),
            "seed": int(f.attrs["seed"]),
            "position": f["/nodes/position"][...],
            "fixed": f["/nodes/fixed"][...].astype(bool),
            "ends": f["/springs/nodes"][...],
            "shift": f["/springs/image_shift"][...],
            "rest_length": f["/springs/rest_length"][...],
            "periodic_y": bool(f.attrs.get("periodic_y", 0)),
        }
        springs = f["/springs"]
        net["shift_y"] = (springs["image_shift_y"][...] if "image_shift_y" in springs
                          else np.zeros(len(net["ends"]), dtype=np.int8))
    net["period_y"] = net["ly"] * np.sqrt(3.0) / 2.0
    start = net["position"][net["ends"][:, 0]]
    end = net["position"][net["ends"][:, 1]].copy()
    # Unwrap across the periodic boundaries: r_b + (s lx, t ly sqrt(3)/2).
    end[:, 0] += net["shift"] * lx
    end[:, 1] += net["shift_y"] * net["period_y"]
    length = np.hypot(*(end - start).T)
    net["segments"] = np.stack([start, end], axis=1)
    net["strain"] = (length - net["rest_length"]) / net["rest_length"]
    return net


def strain_limit(strain):
    """Symmetric colour limit: the 98th percentile of |strain|."""
    if strain.size == 0:
        return 1.0
    return max(float(np.percentile(np.abs(strain), 98)), 1e-12)


def draw_network(ax, net, window=None, linewidth=0.6, limit=None, node_size=0):
    """Draws the springs of `net` coloured by strain (coolwarm, symmetric
    limits) and the substrate nodes in black (the one pinned node of a
    periodic bulk; its seam springs are drawn from their row-ly-1 end, up
    past the top of the box). window = (x0, x1, y0, y1)
    restricts the drawing to springs with an end inside it (and sets the
    axes limits; periodic images across x = 0 / lx are drawn too). Returns
    the LineCollection (for a colour bar)."""
    segments = net["segments"]
    strain = net["strain"]
    position = net["position"]
    if window is not None:
        x0, x1, y0, y1 = window
        parts, part_strain = [], []
        for image in (-1, 0, 1):  # periodic copies that may reach the window
            shifted = segments.copy()
            shifted[:, :, 0] += image * net["lx"]
            inside = np.zeros(len(shifted), dtype=bool)
            for k in (0, 1):
                inside |= ((shifted[:, k, 0] >= x0 - 2) & (shifted[:, k, 0] <= x1 + 2)
                           & (shifted[:, k, 1] >= y0 - 2) & (shifted[:, k, 1] <= y1 + 2))
            parts.append(shifted[inside])
            part_strain.append(strain[inside])
        segments = np.concatenate(parts)
        strain = np.concatenate(part_strain)
    if limit is None:
        limit = strain_limit(strain)
    lines = LineCollection(segments, cmap="coolwarm", linewidths=linewidth)
    lines.set_array(strain)
    lines.set_clim(-limit, limit)
    ax.add_collection(lines)
    fixed = position[net["fixed"]]
    ax.plot(fixed[:, 0], fixed[:, 1], "k.", markersize=2)
    if node_size > 0:
        ax.plot(position[:, 0], position[:, 1], "k.", markersize=node_size)
    if window is None:
        ax.set_xlim(-1, net["lx"] + 1)
        top = net["period_y"] if net.get("periodic_y") else position[:, 1].max()
        ax.set_ylim(-1, top + 1)
    else:
        ax.set_xlim(window[0], window[1])
        ax.set_ylim(window[2], window[3])
    ax.set_aspect("equal")
    return lines
