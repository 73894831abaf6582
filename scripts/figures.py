#!/usr/bin/python3
"""Draws the figures of Buendia, Mitchell & Rikvold, PRE 66, 046119 (2002)
from gelnet's result directories, as PNG files.

    /usr/bin/python3 scripts/figures.py RESULTS [--out DIR] [--subset default|all]
                                        [--paper data/paper/table1.csv]

RESULTS is a reproduction directory (studies table1/, sizes/, bulk/,
synthetic/, nojumps/) or a single run, synthetic or sizes directory; the
layout is detected by content. Every PNG written is printed on stdout, one
per line; a figure without its data is skipped with one line on stderr. A
malformed input file is an error (exit status 1) naming the file. See
docs/figures.md.
"""
import argparse
import csv
import re
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

try:
    import yaml  # noqa: E402
except ImportError:
    sys.exit("figures.py: error: needs PyYAML (Debian's python3-yaml; bash scripts/setup.sh installs it)")

sys.path.insert(0, str(Path(__file__).resolve().parent))
from network_drawing import draw_network, load_network  # noqa: E402

REPOSITORY = Path(__file__).resolve().parent.parent
DEFAULT_PAPER = REPOSITORY / "data" / "paper" / "table1.csv"
PERCOLATION_CONCENTRATION = 0.5  # eps = 1 - c / 0.5
CONNECTIVITY_SLOPE = -4.0 / 3.0  # percolation connectivity length ~ eps^(-4/3)
TABLE1_SCALE = 2.0 ** -3.5  # the paper's "L = 0.088"
MEAN_REST_LENGTH = 1.57  # Fig. 4's marker
PANEL_TARGETS = (0.0, 0.4, 0.495)  # the paper's concentrations of Figs. 1, 5, 6
STUDIES = ("table1", "sizes", "bulk", "synthetic", "nojumps", "layers")
DPI = 120


class DataError(Exception):
    """A malformed input file; the message starts with its path."""


class Skip(Exception):
    """A figure whose data is absent; the message says which."""


# --------------------------------------------------------------------------
# Reading tables
# --------------------------------------------------------------------------
class Table:
    """A CSV file with a header: columns (in order) and one array per column."""

    def __init__(self, path, columns, data):
        self.path = Path(path)
        self.columns = columns
        self.data = data

    def __contains__(self, name):
        return name in self.data

    def __getitem__(self, name):
        if name not in self.data:
            raise DataError(f"{self.path}: no column '{name}' (columns: {', '.join(self.columns)})")
        return self.data[name]

    def __len__(self):
        return len(next(iter(self.data.values()))) if self.data else 0


def read_table(path, text_columns=(), required=()):
    """Reads a CSV table of numbers (columns named in text_columns are kept
    as strings). Raises DataError naming the file for a missing header, a
    row of the wrong length, a cell that is not a number, no data rows, or a
    missing required column."""
    path = Path(path)
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except (OSError, UnicodeDecodeError) as error:
        raise DataError(f"{path}: cannot read: {error}") from None
    rows = [row for row in rows if row and any(cell.strip() for cell in row)]
    if not rows:
        raise DataError(f"{path}: empty file (no header)")
    header = [cell.strip() for cell in rows[0]]
    if any(not name for name in header) or len(set(header)) != len(header):
        raise DataError(f"{path}: bad header {rows[0]}")
    if len(rows) < 2:
        raise DataError(f"{path}: no data rows")
    values = {name: [] for name in header}
    for line, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise DataError(f"{path}:{line}: {len(row)} cells, header has {len(header)}")
        for name, cell in zip(header, row):
            cell = cell.strip()
            if name in text_columns:
                values[name].append(cell)
                continue
            try:
                values[name].append(float(cell))
            except ValueError:
                raise DataError(f"{path}:{line}: column '{name}': '{cell}' is not a number") from None
    data = {name: (np.array(v, dtype=object) if name in text_columns else np.array(v, dtype=float))
            for name, v in values.items()}
    table = Table(path, header, data)
    for name in required:
        table[name]  # raises DataError when absent
    return table


def q_columns(table, prefix):
    """The q values of the columns PREFIX_q (e.g. C_0.5, H_2, Csat_1, lx_2.5)
    as (column name, q) pairs sorted by q; error columns are not included."""
    found = []
    for name in table.columns:
        if name.startswith(prefix + "_") and not name.startswith("err_"):
            try:
                found.append((name, float(name[len(prefix) + 1:])))
            except ValueError:
                continue
    return sorted(found, key=lambda item: item[1])


def error_column(table, name):
    """The error of column `name` if the table has one (err_NAME, as in
    hurst.csv and correlation.csv, or NAME_err, as in width.csv and bulk.csv),
    else None."""
    for candidate in ("err_" + name, name + "_err"):
        if candidate in table:
            return table[candidate]
    return None


# --------------------------------------------------------------------------
# The numbers the figures plot
# --------------------------------------------------------------------------
def root_q(c, err, q):
    """C_q^(1/q) and its error (first-order propagation,
    err(C^(1/q)) = C^(1/q - 1) err(C) / q); err may be None."""
    c = np.asarray(c, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        value = c ** (1.0 / q)
        if err is None:
            return value, None
        return value, np.abs(value / c * np.asarray(err, dtype=float) / q)


def epsilon(c):
    """Distance from the percolation threshold, eps = 1 - c / 0.5."""
    return 1.0 - np.asarray(c, dtype=float) / PERCOLATION_CONCENTRATION


def reference_line(x, x0, y0, slope=CONNECTIVITY_SLOPE):
    """The power law y = y0 (x / x0)^slope through (x0, y0)."""
    return y0 * (np.asarray(x, dtype=float) / x0) ** slope


def anchor_point(x, y):
    """The point a reference line goes through: the one with the smallest
    positive x among those with finite positive x and y, or None."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    good = np.isfinite(x) & np.isfinite(y) & (x > 0) & (y > 0)
    if not good.any():
        return None
    i = np.flatnonzero(good)[np.argmin(x[good])]
    return float(x[i]), float(y[i])


def nearest_concentration(available, target):
    """The available concentration nearest to target (the smaller on a tie)."""
    available = sorted(available)
    if not available:
        raise ValueError("no concentrations")
    return min(available, key=lambda c: (abs(c - target), c))


def pick_concentrations(available, targets=PANEL_TARGETS):
    """The nearest available concentration to each target, each at most once,
    in the order of the targets."""
    picked = []
    for target in targets:
        if available:
            c = nearest_concentration(available, target)
            if c not in picked:
                picked.append(c)
    return picked


def offsets(ranges, gap=0.1):
    """Vertical offsets stacking curves of the given (min, max) ranges from
    the bottom up, each separated by gap times the largest range."""
    spacing = max((hi - lo for lo, hi in ranges), default=0.0)
    result, top = [], None
    for lo, hi in ranges:
        offset = 0.0 if top is None else top + gap * spacing - lo
        result.append(offset)
        top = hi + offset
    return result


# --------------------------------------------------------------------------
# Directories
# --------------------------------------------------------------------------
def flatten(mapping, prefix=""):
    """A nested mapping as {"network.lx": 64, "analysis.tips": [], ...}: the
    keys joined by dots, the values as YAML gives them (lists stay lists)."""
    entries = {}
    for key, value in mapping.items():
        full = f"{prefix}{key}"
        if isinstance(value, dict) and value:
            entries.update(flatten(value, full + "."))
        else:
            entries[full] = value
    return entries


def read_yaml(path):
    """The entries of a YAML file such as config.yaml or synthetic.yaml,
    flattened to dotted keys (see flatten). Raises DataError naming the file
    and the line for malformed YAML, and the file for one that is not a
    mapping."""
    try:
        text = Path(path).read_text()
    except (OSError, UnicodeDecodeError) as error:
        raise DataError(f"{path}: cannot read: {error}") from None
    try:
        document = yaml.safe_load(text)
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f"{path}:{mark.line + 1}" if mark is not None else str(path)
        problem = getattr(error, "problem", None)
        context = getattr(error, "context", None)
        start = getattr(error, "context_mark", None)
        if context and start is not None and mark is not None and start.line != mark.line:
            context += f" that starts on line {start.line + 1}"
        message = ", ".join(part for part in (problem, context) if part) if problem else str(error)
        raise DataError(f"{where}: not valid YAML: {message}") from None
    if document is None:
        return {}
    if not isinstance(document, dict):
        raise DataError(f"{path}: not a YAML mapping of keys (a {type(document).__name__})")
    return flatten(document)


def as_text(value):
    """A config value for a label: a list as its items joined by commas."""
    if isinstance(value, (list, tuple)):
        return ", ".join(str(item) for item in value)
    return str(value)


def concentration_dirs(run):
    """{c: directory} of a run directory's c0.400-style subdirectories."""
    found = {}
    if run is None or not Path(run).is_dir():
        return found
    for d in sorted(Path(run).iterdir()):
        m = re.fullmatch(r"c(\d+(?:\.\d+)?)", d.name)
        if m and d.is_dir():
            found[float(m.group(1))] = d
    return found


def is_run_dir(d):
    d = Path(d)
    if not d.is_dir():
        return False
    names = ("hurst_table.csv", "runs.csv", "saturation.csv", "crossover.csv", "config.yaml")
    return any((d / n).is_file() for n in names) or bool(concentration_dirs(d))


def size_dirs(d):
    """The NxM subdirectories of a sizes directory that are run directories,
    sorted by size."""
    if d is None or not Path(d).is_dir():
        return []
    found = []
    for sub in Path(d).iterdir():
        m = re.fullmatch(r"(\d+)x(\d+)", sub.name)
        if m and is_run_dir(sub):
            found.append((int(m.group(1)), int(m.group(2)), sub))
    return [sub for _, _, sub in sorted(found)]


class Run:
    """A run directory with its config.yaml and runs.csv, read lazily."""

    def __init__(self, path):
        self.path = Path(path)
        self._config = None
        self._runs = None

    @property
    def config(self):
        if self._config is None:
            file = self.path / "config.yaml"
            self._config = read_yaml(file) if file.is_file() else {}
        return self._config

    @property
    def runs(self):
        if self._runs is None:
            file = self.path / "runs.csv"
            self._runs = (read_table(file, text_columns=("minimizer", "termination"),
                                     required=("vacancy_concentration",))
                          if file.is_file() else False)
        return self._runs or None

    def size(self):
        """(lx, ly) from config.yaml or runs.csv or the directory's NxM name, or None."""
        if "network.lx" in self.config and "network.ly" in self.config:
            return int(float(self.config["network.lx"])), int(float(self.config["network.ly"]))
        runs = self.runs
        if runs is not None and "lx" in runs and "ly" in runs:
            return int(runs["lx"][0]), int(runs["ly"][0])
        m = re.fullmatch(r"(\d+)x(\d+)", self.path.name)
        return (int(m.group(1)), int(m.group(2))) if m else None

    def realizations(self, c):
        """Realisations at concentration c: rows of runs.csv, else the
        r000-style directories, else config.yaml's network.realizations."""
        runs = self.runs
        if runs is not None:
            n = int(np.sum(np.abs(runs["vacancy_concentration"] - c) < 1e-9))
            if n:
                return n
        dirs = concentration_dirs(self.path)
        if c in dirs:
            n = len([d for d in dirs[c].iterdir() if re.fullmatch(r"r\d+", d.name)])
            if n:
                return n
        value = self.config.get("network.realizations")
        return int(float(value)) if value not in (None, "") else None

    def jump_threshold(self):
        """analysis.remove_jumps_threshold of config.yaml, or None when the
        directory has none (`gelnet analyze` into another directory writes
        one since it records its settings; older results have none)."""
        value = self.config.get("analysis.remove_jumps_threshold")
        return float(value) if value not in (None, "") else None

    def describe(self):
        """One line: lattice size, realisations, minimiser, jump removal."""
        parts = []
        size = self.size()
        if size:
            parts.append(f"{size[0]} x {size[1]}")
        cs = sorted(concentration_dirs(self.path))
        runs = self.runs
        if runs is not None:
            cs = sorted(set(float(c) for c in runs["vacancy_concentration"]))
        if cs:
            counts = sorted(set(n for n in (self.realizations(c) for c in cs) if n))
            if counts:
                parts.append(f"{'/'.join(map(str, counts))} realisations per c")
        minimizer = self.config.get("relax.minimizer")
        if minimizer:
            parts.append(as_text(minimizer))
        if (self.jump_threshold() or 0) > 0:
            parts.append(f"jumps > {self.jump_threshold():g} removed")
        name = self.config.get("name")
        name = as_text(name) if name is not None else None
        label = f"{self.path.name}" + (f" ({name})" if name and name != self.path.name else "")
        return label + (": " + ", ".join(parts) if parts else "")

    def ensemble_file(self, c, name):
        """c*/ensemble/NAME of concentration c, or None."""
        d = concentration_dirs(self.path).get(c)
        if d is not None and (d / "ensemble" / name).is_file():
            return d / "ensemble" / name
        return None

    def concentrations_with(self, name):
        return [c for c in concentration_dirs(self.path) if self.ensemble_file(c, name)]

    def networks(self):
        """{c: network.h5 of the first realisation that has one}."""
        found = {}
        for c, d in concentration_dirs(self.path).items():
            files = sorted(d.glob("r*/network.h5"))
            if files:
                found[c] = files[0]
        return found


def layout(root):
    """The studies present under RESULTS: {"table1": Run, "sizes": [Run],
    "bulk": Run, "synthetic": Path, "nojumps": Run, "kind": ...}."""
    root = Path(root)
    studies = {"kind": None, "table1": None, "sizes": [], "bulk": None, "synthetic": None,
               "nojumps": None, "layers": []}
    if any((root / s).is_dir() for s in STUDIES):
        studies["kind"] = "reproduction"
        if is_run_dir(root / "table1"):
            studies["table1"] = Run(root / "table1")
        studies["sizes"] = [Run(d) for d in size_dirs(root / "sizes")]
        if is_run_dir(root / "bulk"):
            studies["bulk"] = Run(root / "bulk")
        if (root / "synthetic").is_dir():
            studies["synthetic"] = root / "synthetic"
        if is_run_dir(root / "nojumps"):
            studies["nojumps"] = Run(root / "nojumps")
        # layers/<protocol>/: the same networks relaxed by each protocol.
        if (root / "layers").is_dir():
            studies["layers"] = [Run(d) for d in sorted((root / "layers").iterdir())
                                 if is_run_dir(d)]
    elif (root / "self_affine").is_dir() or (root / "with_jumps").is_dir():
        studies["kind"] = "synthetic"
        studies["synthetic"] = root
    elif is_run_dir(root):
        studies["kind"] = "run"
        run = Run(root)
        studies["table1"] = run
        studies["bulk"] = run
        studies["sizes"] = [run]
        if (run.jump_threshold() or 0) > 0:
            studies["nojumps"] = run
    elif size_dirs(root):
        studies["kind"] = "sizes"
        studies["sizes"] = [Run(d) for d in size_dirs(root)]
    return studies


def all_runs(studies):
    runs = [studies["table1"], studies["bulk"], studies["nojumps"], *studies["sizes"]]
    unique = []
    for run in runs:
        if run is not None and all(run.path != u.path for u in unique):
            unique.append(run)
    return unique


# --------------------------------------------------------------------------
# Drawing helpers
# --------------------------------------------------------------------------
def q_colours(qs):
    cmap = plt.get_cmap("plasma")
    span = max(qs) - min(qs) if len(qs) > 1 else 1.0
    return {q: cmap(0.85 * (q - min(qs)) / span) for q in qs}


def c_colour(c):
    return plt.get_cmap("viridis")(min(max(c / PERCOLATION_CONCENTRATION, 0.0), 1.0) * 0.9)


def errorbar(ax, x, y, err, **kwargs):
    kwargs.setdefault("capsize", 2)
    kwargs.setdefault("elinewidth", 0.8)
    kwargs.setdefault("markersize", 3)
    kwargs.setdefault("marker", "o")
    x, y = np.asarray(x, float), np.asarray(y, float)
    err = None if err is None else np.asarray(err, float)
    return ax.errorbar(x, y, yerr=err, **kwargs)


def positive(x, y, err=None):
    """The points that can be drawn on log-log axes."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    good = np.isfinite(x) & np.isfinite(y) & (x > 0) & (y > 0)
    return x[good], y[good], (None if err is None else np.asarray(err, float)[good])


def finite(x, y, err=None):
    x, y = np.asarray(x, float), np.asarray(y, float)
    good = np.isfinite(x) & np.isfinite(y)
    return x[good], y[good], (None if err is None else np.asarray(err, float)[good])


def plain_log_ticks(ax):
    """Log-axis tick labels as plain numbers (2, 0.4), not 2 x 10^0."""
    from matplotlib.ticker import LogFormatter

    class Plain(LogFormatter):
        def _num_to_string(self, x, vmin, vmax):
            return f"{x:g}"

    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_formatter(Plain(labelOnlyBase=False))
        axis.set_minor_formatter(Plain(labelOnlyBase=False, minor_thresholds=(1, 0.4)))


def save(fig, out, name, written):
    path = Path(out) / name
    fig.savefig(path, dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    written.append(path)
    print(path, flush=True)
    return path


def panel_title(run, c):
    n = run.realizations(c)
    return f"c = {c:g} (eps = {float(epsilon(c)):.3g})" + (f", {n} realisations" if n else "")


def require(condition, reason):
    if not condition:
        raise Skip(reason)


# --------------------------------------------------------------------------
# The figures
# --------------------------------------------------------------------------
def surface_of(network_file):
    file = Path(network_file).parent / "surface.csv"
    if not file.is_file():
        return None
    table = read_table(file, required=("x", "h"))
    return table["x"], table["h"]


def network_choices(studies, targets):
    """[(c, network.h5, Run)] nearest to each target among every run with networks
    (the first run listed wins a tie)."""
    candidates = {}
    for run in all_runs(studies):
        for c, file in run.networks().items():
            candidates.setdefault(c, (file, run))
    picked = pick_concentrations(list(candidates), targets)
    return [(c, *candidates[c]) for c in picked]


def closeup_window(net, width=100.0, height=60.0):
    """(x0, x1, y0, y1): the top `height` x `width` lattice units of a
    network (5 units above its highest node), or all of a smaller one."""
    top = float(net["position"][:, 1].max())
    height = min(height, top + 6.0)
    return 0.0, min(width, float(net["lx"])), top + 5.0 - height, top + 5.0


def fig01_closeups(studies, out, written):
    choices = network_choices(studies, PANEL_TARGETS)
    require(choices, "no network.h5 in any run directory (output.network: true writes them)")
    networks = []
    for c, file, run in choices:
        try:
            networks.append((c, file, run, load_network(file)))
        except (OSError, KeyError, ValueError) as error:
            raise DataError(f"{file}: {error}") from None
    windows = [closeup_window(net) for *_, net in networks]
    aspect = max((w[3] - w[2]) / (w[1] - w[0]) for w in windows)
    fig, axes = plt.subplots(len(choices), 1, figsize=(10, (8 * aspect + 1.2) * len(choices)),
                             squeeze=False)
    for ax, (c, file, run, net), window in zip(axes[:, 0], networks, windows):
        width = window[1]
        lines = draw_network(ax, net, window=window, linewidth=0.8)
        surface = surface_of(file)
        if surface is not None:
            x, h = surface
            inside = x <= width
            ax.plot(x[inside], h[inside], color="limegreen", linewidth=1.6, label="surface h(x)")
            ax.legend(loc="lower right", fontsize=8)
        ax.set_title(f"c = {c:g}: {run.path.name}/{file.parent.parent.name}/{file.parent.name}, "
                     f"{net['lx']} x {net['ly']}, seed {net['seed']}", fontsize=9)
        ax.set_xlabel("x (lattice units)")
        ax.set_ylabel("y")
        fig.colorbar(lines, ax=ax, label="strain (l - l0) / l0", shrink=0.8)
    fig.suptitle("Fig. 1: relaxed networks near the surface (window about 100 x 60), "
                 "surface h(x) in green")
    fig.tight_layout()
    save(fig, out, "fig01_closeups.png", written)


def fig02_bulk_detail(studies, out, written):
    # The paper's Fig. 2 shows the bulk of a vacancy-free network.
    choices = network_choices(studies, (0.0,))
    require(choices, "no network.h5 in any run directory (output.network: true writes them)")
    c, file, run = choices[0]
    try:
        net = load_network(file)
    except (OSError, KeyError, ValueError) as error:
        raise DataError(f"{file}: {error}") from None
    surface = surface_of(file)
    top = float(np.mean(surface[1])) if surface is not None else float(net["position"][:, 1].max())
    xc, yc = net["lx"] / 2.0, top / 2.0
    window = (xc - 10.0, xc + 10.0, yc - 7.5, yc + 7.5)
    fig, ax = plt.subplots(figsize=(9, 7.5))
    lines = draw_network(ax, net, window=window, linewidth=1.8, node_size=4)
    ax.set_xlabel("x (lattice units)")
    ax.set_ylabel("y")
    fig.colorbar(lines, ax=ax, label="strain (l - l0) / l0", shrink=0.8)
    ax.set_title(f"Fig. 2: bulk detail (20 x 15 around x = {xc:g}, y = {yc:.3g}), c = {c:g}\n"
                 f"{run.path.name}/{file.parent.parent.name}/{file.parent.name}, "
                 f"{net['lx']} x {net['ly']}, seed {net['seed']}", fontsize=10)
    save(fig, out, "fig02_bulk_detail.png", written)


def fig03_width(studies, out, written):
    curves = []
    for run in studies["sizes"]:
        cs = run.concentrations_with("width.csv")
        if cs:
            c = nearest_concentration(cs, 0.0)
            curves.append((run, c, read_table(run.ensemble_file(c, "width.csv"), required=("L", "w"))))
    require(curves, "no c*/ensemble/width.csv in sizes/ (or in the run directory)")
    fig, ax = plt.subplots(figsize=(7, 5))
    # One colour per Ly and one marker and line style per Lx, so that 15
    # sizes stay apart (the default cycle repeats after ten).
    sizes = [run.size() for run, _, _ in curves]
    lxs = sorted(set(size[0] for size in sizes if size))
    lys = sorted(set(size[1] for size in sizes if size))
    colors = plt.get_cmap("tab10").colors
    for (run, c, table), size in zip(curves, sizes):
        label = (f"{size[0]} x {size[1]}" if size else run.path.name) + f", c = {c:g}"
        n = run.realizations(c)
        label += f", {n} realisations" if n else ""
        style = {}
        if size:
            i, j = lxs.index(size[0]), lys.index(size[1])
            style = {"color": colors[j % len(colors)], "marker": "os^Dv"[i % 5],
                     "linestyle": ["-", "--", ":", "-."][i % 4]}
        errorbar(ax, *positive(table["L"], table["w"], error_column(table, "w")), label=label,
                 **style)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("L")
    ax.set_ylabel("surface width w_L")
    ax.legend(fontsize=8)
    ax.set_title("Fig. 3: surface width vs window L, one curve per system size", fontsize=10)
    save(fig, out, "fig03_width.png", written)


def bulk_tables(run):
    """[(c or None, bulk.csv table)]: per concentration, or a top-level bulk.csv."""
    tables = [(c, read_table(run.ensemble_file(c, "bulk.csv"), required=("L", "R")))
              for c in sorted(run.concentrations_with("bulk.csv"))]
    if not tables and (run.path / "bulk.csv").is_file():
        # a copied top-level bulk.csv (data/paper_check): its c if runs.csv has only one
        cs = set(float(c) for c in run.runs["vacancy_concentration"]) if run.runs is not None else set()
        tables = [(cs.pop() if len(cs) == 1 else None,
                   read_table(run.path / "bulk.csv", required=("L", "R")))]
    return tables


def fig04_bulk(studies, out, written):
    run = studies["bulk"] or studies["table1"]
    tables = bulk_tables(run) if run is not None else []
    require(tables, "no bulk.csv (bulk/c*/ensemble/bulk.csv or bulk/bulk.csv)")
    fig, ax = plt.subplots(figsize=(7, 5))
    for c, table in tables:
        label = "R(L)" if c is None else panel_title(run, c)
        errorbar(ax, *finite(table["L"], table["R"], error_column(table, "R")), label=label,
                 color=None if c is None else c_colour(c))
    ax.axvline(MEAN_REST_LENGTH, color="grey", linestyle=":", label=f"L = {MEAN_REST_LENGTH} (mean rest length)")
    ax.axhline(0, color="grey", linewidth=0.5)
    ax.set_xscale("log")
    ax.set_xlabel("box size L")
    ax.set_ylabel("bulk density ratio R(L)")
    ax.legend(fontsize=8)
    ax.set_title(f"Fig. 4: bulk density fluctuations\n{run.describe()}", fontsize=10)
    save(fig, out, "fig04_bulk.png", written)


def fig_layers(studies, out, written):
    """The layer profile of each protocol: mean relaxed height of every row
    over its reference height, against the row (the paper: a contraction
    limited to about the top 250 of 768 layers)."""
    runs = [run for run in studies["layers"]
            if run.ensemble_file(0.0, "profile.csv") is not None]
    require(runs, "no layers/<protocol>/c0.000/ensemble/profile.csv")
    fig, ax = plt.subplots(figsize=(7, 5))
    for run in runs:
        table = read_table(run.ensemble_file(0.0, "profile.csv"),
                           required=("row", "y_reference", "y_mean"))
        row, reference, mean = table["row"], table["y_reference"], table["y_mean"]
        keep = (reference > 0) & np.isfinite(mean)
        minimizer = as_text(run.config.get("relax.minimizer", "?"))
        ax.plot(row[keep], mean[keep] / reference[keep],
                label=f"{run.path.name} ({minimizer}, {run.realizations(0.0)} realisations)")
    size = runs[0].size()
    if size is not None:
        ax.axvline(size[1] - 250, color="grey", linestyle=":",
                   label="250 rows below the top (the paper's contracted skin)")
    ax.set_xlabel("row j (0 = substrate)")
    ax.set_ylabel("mean relaxed y / reference y")
    ax.legend(fontsize=8)
    where = f"{size[0]} x {size[1]}" if size is not None else str(runs[0].path)
    ax.set_title(f"layer profile by protocol, c = 0, {where}", fontsize=10)
    save(fig, out, "layers_profile.png", written)


def correlation_panels(run, cs, out, name, title, written, kind):
    """Panels of C_q^(1/q)(L) (kind "C") or H_q(L) (kind "H"), one per c."""
    file_name = "correlation.csv" if kind == "C" else "hurst.csv"
    fig, axes = plt.subplots(1, len(cs), figsize=(5.2 * len(cs), 4.6), squeeze=False, sharey=True)
    for ax, c in zip(axes[0], cs):
        table = read_table(run.ensemble_file(c, file_name), required=("L",))
        draw_q_curves(ax, table, kind)
        ax.set_title(panel_title(run, c), fontsize=9)
    axes[0, 0].legend(fontsize=7, ncol=2)
    fig.suptitle(f"{title}\n{run.describe()}", fontsize=10, y=1.04)
    save(fig, out, name, written)


def draw_q_curves(ax, table, kind):
    columns = q_columns(table, kind)
    if not columns:
        raise DataError(f"{table.path}: no {kind}_q columns")
    colours = q_colours([q for _, q in columns])
    for column, q in columns:
        if kind == "C":
            y, err = root_q(table[column], error_column(table, column), q)
            errorbar(ax, *positive(table["L"], y, err), color=colours[q], label=f"q = {q:g}")
        else:
            errorbar(ax, *finite(table["L"], table[column], error_column(table, column)),
                     color=colours[q], label=f"q = {q:g}")
    ax.set_xscale("log")
    ax.set_xlabel("L")
    if kind == "C":
        ax.set_yscale("log")
        ax.set_ylabel("C_q(L)^(1/q)")
    else:
        ax.axhline(0.3, color="grey", linestyle=":", linewidth=0.8)
        ax.axvline(TABLE1_SCALE, color="grey", linestyle="--", linewidth=0.8)
        ax.set_ylabel("H_q(L)")
        ax.text(TABLE1_SCALE, 0.02, " Table I", transform=ax.get_xaxis_transform(), fontsize=7,
                color="grey")


def fig05_correlation(studies, out, written, targets=PANEL_TARGETS, name="fig05_correlation.png",
                      title="Fig. 5: generalised increment correlations C_q^(1/q)(L)"):
    run = studies["table1"]
    cs = run.concentrations_with("correlation.csv") if run else []
    require(cs, "no c*/ensemble/correlation.csv in table1/ (or in the run directory)")
    chosen = pick_concentrations(cs, targets) if targets else sorted(cs)
    correlation_panels(run, chosen, out, name, title, written, "C")


def fig06_hurst(studies, out, written, targets=PANEL_TARGETS, name="fig06_hurst.png",
                title="Fig. 6: effective Hurst exponents H_q(L) (one per doubling of L)",
                run_key="table1"):
    run = studies[run_key]
    cs = run.concentrations_with("hurst.csv") if run else []
    require(cs, f"no c*/ensemble/hurst.csv in {run_key}/ (or in the run directory)")
    chosen = pick_concentrations(cs, targets) if targets else sorted(cs)
    correlation_panels(run, chosen, out, name, title, written, "H")


def hurst_table_series(table):
    """(c, [(q, H, err or None)]) for every row of hurst_table.csv-like tables."""
    columns = q_columns(table, "H")
    if not columns:
        raise DataError(f"{table.path}: no H_q columns")
    return table["vacancy_concentration"], [
        (q, table[column], error_column(table, column)) for column, q in columns]


def fig07_hurst_table(studies, out, written, paper):
    run = studies["table1"]
    file = run.path / "hurst_table.csv" if run else None
    require(file is not None and file.is_file(), "no hurst_table.csv in table1/ (or in the run directory)")
    table = read_table(file, required=("vacancy_concentration",))
    cs, series = hurst_table_series(table)
    paper_cs, paper_series = None, []
    if paper is not None and Path(paper).is_file():
        paper_cs, paper_series = hurst_table_series(
            read_table(paper, required=("vacancy_concentration",)))
    elif paper is not None:
        print(f"figures.py: fig07: paper table {paper} not found, drawn without it", file=sys.stderr)
    qs = sorted(set([q for q, _, _ in series] + [q for q, _, _ in paper_series]))
    colours = q_colours(qs)
    fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(12, 5))
    for i, c in enumerate(cs):
        q = np.array([s[0] for s in series])
        h = np.array([s[1][i] for s in series])
        err = None if any(s[2] is None for s in series) else np.array([s[2][i] for s in series])
        n = int(table["realizations"][i]) if "realizations" in table else None
        errorbar(ax_a, q, h, err, color=c_colour(c),
                 label=f"c = {c:g}" + (f" ({n} real.)" if n else ""))
    if paper_cs is not None:
        for i, c in enumerate(paper_cs):
            ax_a.plot([s[0] for s in paper_series], [s[1][i] for s in paper_series], linestyle="--",
                      marker="o", markerfacecolor="none", color=c_colour(c), linewidth=0.8,
                      markersize=4, label=f"paper c = {c:g}")
    ax_a.set_xlabel("q")
    ax_a.set_ylabel(f"H_q at L = 2^-3.5 = {TABLE1_SCALE:.4f}")
    ax_a.set_title("(a) H_q vs q, one curve per c", fontsize=9)
    ax_a.legend(fontsize=6, ncol=2)
    for q, h, err in series:
        errorbar(ax_b, cs, h, err, color=colours[q], label=f"q = {q:g}")
    for q, h, _ in paper_series:
        ax_b.plot(paper_cs, h, linestyle="--", marker="o", markerfacecolor="none", color=colours[q],
                  linewidth=0.8, markersize=4, label=f"paper q = {q:g}")
    ax_b.set_xlabel("vacancy concentration c")
    ax_b.set_ylabel("H_q")
    ax_b.set_title("(b) H_q vs c, one curve per q", fontsize=9)
    ax_b.legend(fontsize=6, ncol=2)
    source = " (open markers, dashed: paper's Table I, 1024 x 768)" if paper_cs is not None else ""
    fig.suptitle(f"Fig. 7: H_q at the Table I scale, filled: {file.parent.name}/hurst_table.csv{source}\n"
                 f"{run.describe()}", fontsize=10, y=1.03)
    save(fig, out, "fig07_hurst_table.png", written)


def fig08a_synthetic(studies, out, written):
    root = studies["synthetic"]
    kinds = [k for k in ("self_affine", "with_jumps")
             if root is not None and (root / k / "correlation.csv").is_file()
             and (root / k / "hurst.csv").is_file()]
    require(kinds, "no synthetic/self_affine or synthetic/with_jumps correlation.csv and hurst.csv")
    fig, axes = plt.subplots(len(kinds), 2, figsize=(11, 4.4 * len(kinds)), squeeze=False)
    for row, kind in zip(axes, kinds):
        correlation = read_table(root / kind / "correlation.csv", required=("L",))
        hurst = read_table(root / kind / "hurst.csv", required=("L",))
        draw_q_curves(row[0], correlation, "C")
        draw_q_curves(row[1], hurst, "H")
        length = ""
        surface = root / kind / "r000" / "surface.csv"
        if surface.is_file():
            x = read_table(surface, required=("x", "h"))["x"]
            length = f", profile length {x.max() - x.min() + (x[1] - x[0] if len(x) > 1 else 0):g}"
        label = f"{kind}{length}"
        row[0].set_title(f"{label}: C_q^(1/q)", fontsize=9)
        row[1].set_title(f"{label}: H_q", fontsize=9)
        row[0].legend(fontsize=7, ncol=2)
    record = root / "synthetic.yaml"
    settings = read_yaml(record) if record.is_file() else {}
    if settings.get("realizations"):
        ensemble = (f"averages over {settings['realizations']} realisations, H = {settings.get('hurst')}, "
                    f"{settings.get('jump-density')} jumps per unit length")
    else:
        ensemble = "ensemble averages; the number of realisations is not recorded"
    fig.suptitle("Fig. 8(a): synthetic self-affine profiles, without and with vertical jumps "
                 f"({ensemble})\n{root}",
                 fontsize=10, y=1.02)
    save(fig, out, "fig08a_synthetic.png", written)


def fig08b_nojumps(studies, out, written):
    run = studies["nojumps"]
    require(run is not None, "no nojumps/ run directory (analysis.remove_jumps_threshold > 0)")
    threshold = run.jump_threshold()
    threshold = f"threshold {threshold:g}" if threshold is not None else "threshold not recorded"
    fig06_hurst(studies, out, written, targets=None, name="fig08b_nojumps.png", run_key="nojumps",
                title="Fig. 8(b): H_q(L) of the model surfaces with the jumps removed "
                      f"({threshold})")


def vs_concentration(studies, out, written, file_name, prefix, extra, name, title, ylabel):
    """Two panels: the q columns PREFIX_q (and the column `extra`) of a
    top-level table vs c, and vs eps on log-log axes with eps^(-4/3)."""
    run = studies["table1"]
    file = run.path / file_name if run else None
    require(file is not None and file.is_file(), f"no {file_name} in table1/ (or in the run directory)")
    table = read_table(file, required=("vacancy_concentration",))
    columns = q_columns(table, prefix)
    if not columns:
        raise DataError(f"{file}: no {prefix}_q columns")
    c = table["vacancy_concentration"]
    eps = epsilon(c)
    colours = q_colours([q for _, q in columns])
    series = [(column, f"q = {q:g}", colours[q]) for column, q in columns]
    if extra and extra in table:
        series.append((extra, extra, "black"))
    fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(12, 5))
    anchor = None
    for column, label, colour in series:
        err = error_column(table, column)
        errorbar(ax_a, *finite(c, table[column], err), color=colour, label=label)
        errorbar(ax_b, *positive(eps, table[column], err), color=colour, label=label)
        if column == dict((q, col) for col, q in columns).get(2.0, columns[len(columns) // 2][0]):
            anchor = anchor_point(eps, table[column])
    if anchor is not None:
        x = np.array([min(eps[eps > 0].min(), anchor[0]), eps[eps > 0].max()])
        if x[0] < x[1]:
            ax_b.plot(x, reference_line(x, *anchor), "k--", linewidth=1,
                      label="eps^(-4/3) (percolation connectivity length)")
    ax_a.set_xlabel("vacancy concentration c")
    ax_a.set_ylabel(ylabel)
    ax_b.set_xscale("log")
    ax_b.set_yscale("log")
    plain_log_ticks(ax_b)
    ax_b.set_xlabel("eps = 1 - c/0.5")
    ax_b.set_ylabel(ylabel)
    ax_a.set_title("(a) vs c", fontsize=9)
    ax_b.set_title("(b) vs eps", fontsize=9)
    ax_a.legend(fontsize=7)
    ax_b.legend(fontsize=7)
    counts = sorted(set(int(n) for n in table["realizations"])) if "realizations" in table else []
    stated = f", {'/'.join(map(str, counts))} realisations per c" if counts else ""
    fig.suptitle(f"{title}, from {file.parent.name}/{file_name}{stated}\n{run.describe()}",
                 fontsize=10, y=1.03)
    save(fig, out, name, written)


def fig09_saturation(studies, out, written):
    vs_concentration(studies, out, written, "saturation.csv", "Csat", "w_sat", "fig09_saturation.png",
                     "Fig. 9: saturation values C_sat^(1/q) and w_sat", "C_sat^(1/q), w_sat")


def fig10_crossover(studies, out, written):
    vs_concentration(studies, out, written, "crossover.csv", "lx", None, "fig10_crossover.png",
                     "Fig. 10: crossover length l_x (H_q(L) falls to 0.3)", "l_x")


# --- --subset default ------------------------------------------------------
def default_surfaces(studies, out, written):
    run = studies["table1"]
    cs = sorted(concentration_dirs(run.path)) if run else []
    files = [(c, concentration_dirs(run.path)[c] / "r000" / "surface.csv") for c in cs]
    files = [(c, f) for c, f in files if f.is_file()]
    require(files, "no c*/r000/surface.csv in the run directory")
    tables = [(c, read_table(f, required=("x", "h"))) for c, f in files]
    shifts = offsets([(float(np.nanmin(t["h"])), float(np.nanmax(t["h"]))) for _, t in tables])
    fig, ax = plt.subplots(figsize=(10, 1.5 + 1.6 * len(tables)))
    for (c, t), shift in zip(tables, shifts):
        ax.plot(t["x"], t["h"] + shift, color=c_colour(c), linewidth=0.9,
                label=f"c = {c:g} (offset {shift:+.3g})")
    ax.set_xlabel("x (lattice units)")
    ax.set_ylabel("h(x) + offset")
    ax.legend(fontsize=8, loc="upper right")
    ax.set_title(f"relaxed surfaces h(x) of realisation r000, offset vertically\n{run.describe()}",
                 fontsize=10)
    save(fig, out, "default_surfaces.png", written)


def default_correlation(studies, out, written):
    fig05_correlation(studies, out, written, targets=None, name="default_correlation.png",
                      title="increment correlations C_q^(1/q)(L), one panel per concentration")


def default_hurst(studies, out, written):
    fig06_hurst(studies, out, written, targets=None, name="default_hurst.png",
                title="effective Hurst exponents H_q(L), one panel per concentration")


PAPER_FIGURES = [
    ("fig01_closeups.png", fig01_closeups),
    ("fig02_bulk_detail.png", fig02_bulk_detail),
    ("fig03_width.png", fig03_width),
    ("fig04_bulk.png", fig04_bulk),
    ("fig05_correlation.png", fig05_correlation),
    ("fig06_hurst.png", fig06_hurst),
    ("fig07_hurst_table.png", None),  # needs --paper
    ("fig08a_synthetic.png", fig08a_synthetic),
    ("fig08b_nojumps.png", fig08b_nojumps),
    ("fig09_saturation.png", fig09_saturation),
    ("fig10_crossover.png", fig10_crossover),
    ("layers_profile.png", fig_layers),
]
DEFAULT_FIGURES = [
    ("default_surfaces.png", default_surfaces),
    ("default_correlation.png", default_correlation),
    ("default_hurst.png", default_hurst),
]


def draw(results, out, subset="all", paper=DEFAULT_PAPER):
    """Draws the figures; returns the PNG paths written. Raises DataError."""
    studies = layout(results)
    if studies["kind"] is None:
        raise DataError(f"{results}: not a run, synthetic, sizes or reproduction directory "
                        "(no hurst_table.csv, runs.csv, c*/, self_affine/, NxM/ or study subdirectory)")
    Path(out).mkdir(parents=True, exist_ok=True)
    written = []
    for name, function in (PAPER_FIGURES if subset == "all" else DEFAULT_FIGURES):
        try:
            if function is None:
                fig07_hurst_table(studies, out, written, paper)
            else:
                function(studies, out, written)
        except Skip as reason:
            plt.close("all")
            print(f"figures.py: skipped {name}: {reason}", file=sys.stderr, flush=True)
    return written


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", help="reproduction, run, synthetic or sizes directory")
    parser.add_argument("--out", help="directory of the PNG files (default RESULTS/figures)")
    parser.add_argument("--subset", choices=("default", "all"), default="all",
                        help="all: the paper's figures; default: surfaces, C_q and H_q of a run")
    parser.add_argument("--paper", default=str(DEFAULT_PAPER),
                        help="the paper's Table I (default: data/paper/table1.csv of this repository)")
    args = parser.parse_args(argv)
    results = Path(args.results)
    if not results.is_dir():
        print(f"figures.py: error: {results}: not a directory", file=sys.stderr)
        return 1
    out = Path(args.out) if args.out else results / "figures"
    try:
        draw(results, out, args.subset, Path(args.paper))
    except DataError as error:
        print(f"figures.py: error: {error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
