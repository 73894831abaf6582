#!/usr/bin/python3
"""The agreement criterion for fast relaxation paths (docs/minimizers.md,
"When a fast path agrees with the reference"), applied to stored paired
networks.

    /usr/bin/python3 benchmarks/studies/agreement_criterion.py [NETWORKS.csv ...]
        [--reference fused_lbfgs] [--controls lbfgs,fused_lbfgs_rank10]
        [--tolerance-controls lbfgs,fused_lbfgs_rank10,fused_lbfgs_force_1e-7]
        [--level 0.05] [--out data/relax_vacancies/agreement_criterion.csv]
        [--markdown]

NETWORKS.csv are per-network tables of benchmarks/studies/paired_statistics.py
(--networks-csv: run, concentration, realization, energy_per_spring, H_q,
w_sat, Csat_q, ...), all of the same networks (config, seed, size): a run is
paired with the reference network by network. Default: data/relax_vacancies/
paired_64x48_networks.csv, paired_64x48_protocols_networks.csv,
paired_64x48_newton_tr_networks.csv and paired_64x48_initial_shift_networks.csv
(16 networks of 64 x 48 per concentration, seed 12345; the last two are
optional).

Over the twelve statistics s (energy per spring in per cent, H_q at
L = 2^-3.5 and C_sat^(1/q) for q = 0.5 .. 2.5, w_sat), with d_s the mean
paired difference run - reference, e_s its standard error over the N
networks and z_s = |d_s| / e_s:

The decision (`agrees`): issue 27's rule (a)/(b), applied at every
concentration (the issue applies it at c = 0.4 only and asks "consistent
with zero" elsewhere; the controls themselves fail that at c = 0, 0.1, 0.45
and 0.495, and the reference continued to max force 1e-7 at c = 0.2 and
0.4, so the reference is unique nowhere at the z level). The controls are
the reference's own variants (`--controls`: plain L-BFGS through Ceres'
residual path, other rounding; plain L-BFGS of rank 10). At c a run agrees
if (a) its number of statistics with z_s > 2 is at most that of the control
with the most, and (b) its largest z_s is at most the largest z_s of the
controls (the statistics have different units, so "the largest difference"
is compared in standard errors).

A second, statistical reading (`tolerance_agrees`, reported, not deciding):
  - tolerance: t_s = max |d_s| over `--tolerance-controls` (the controls and
    the reference continued to max force 1e-7), at that concentration.
  - excess:    x = max_s (|d_s| - t_s) / e_s, in standard errors.
  - critical value k: the (1 - level) quantile of max_s |d*_s| / e*_s over
    the 2^N sign flips of the run's per-network differences (exact for
    N <= 16, else 65536 random flips), i.e. a max-T randomisation test over
    the twelve correlated statistics. Over a sweep of concentrations k is the
    quantile of the largest of the concentrations' independent maxima, so
    that a setting within tolerance everywhere fails somewhere with
    probability at most `level`. c = 0 (no vacancy setting acts there) is a
    family of its own.
  - the run agrees at c if x <= k.
p_zero is the max-T p-value of "all twelve differences zero".

Writes one row per (concentration, run); --markdown prints the tables of
docs/minimizers.md.
"""
import argparse
import collections
import csv
import math
import os
import sys

import numpy as np

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
DEFAULT_INPUTS = [os.path.join(ROOT, "data", "relax_vacancies", f)
                  for f in ("paired_64x48_networks.csv",
                            "paired_64x48_protocols_networks.csv",
                            "paired_64x48_newton_tr_networks.csv",
                            "paired_64x48_initial_shift_networks.csv")]
STATISTICS = ["energy_per_spring", "H_0.5", "H_1", "H_1.5", "H_2", "H_2.5",
              "w_sat", "Csat_0.5", "Csat_1", "Csat_1.5", "Csat_2", "Csat_2.5"]
# The same minimum to round-off (paired_statistics.py's floors): a mean
# difference below 1e-5 per cent of the energy or 1e-6 counts as zero.
FLOORS = np.array([1e-5] + [1e-6] * (len(STATISTICS) - 1))
RANDOM_FLIPS = 65536


def fail(message):
    sys.exit(f"agreement_criterion.py: {message}")


def read(paths):
    """{(run, c): {realisation: values}}"""
    table = collections.defaultdict(dict)
    read_any = False
    for path in paths:
        if not os.path.exists(path) and path in DEFAULT_INPUTS[2:]:
            continue  # an optional default
        try:
            with open(path, newline="") as f:
                rows = list(csv.DictReader(f))
        except OSError as e:
            fail(f"cannot read {path}: {e.strerror}")
        read_any = True
        for line, row in enumerate(rows, start=2):
            try:
                c = round(float(row["concentration"]), 6)
                values = np.array([float(row[s]) for s in STATISTICS])
                key = int(row["realization"])
            except (KeyError, TypeError, ValueError):
                fail(f"{path}:{line}: needs run, concentration, realization and "
                     f"numeric {', '.join(STATISTICS)}")
            table[(row["run"], c)][key] = values
    if not read_any:
        fail("no input file")
    return table


def differences(table, run, reference, c):
    """Per-network differences (N x 12): the energy in per cent."""
    ref = table[(reference, c)]
    mine = table[(run, c)]
    keys = sorted(set(ref) & set(mine))
    if len(keys) < 2:
        return None
    d = np.array([mine[k] - ref[k] for k in keys])
    d[:, 0] = 100.0 * d[:, 0] / np.array([ref[k][0] for k in keys])
    return d


def mean_and_error(d):
    n = d.shape[0]
    mean = d.mean(axis=0)
    error = d.std(axis=0, ddof=1) / math.sqrt(n)
    mean = np.where(np.abs(mean) <= FLOORS, 0.0, mean)
    return mean, error


def sign_flip_maxima(d):
    """max_s |z*_s| for every sign flip of the rows of d (exact up to 16
    networks, else RANDOM_FLIPS random flips with a fixed seed)."""
    n = d.shape[0]
    if n <= 16:
        codes = np.arange(2 ** n, dtype=np.int64)
        signs = 1.0 - 2.0 * ((codes[:, None] >> np.arange(n)) & 1)
    else:
        rng = np.random.default_rng(27)
        signs = rng.choice([-1.0, 1.0], size=(RANDOM_FLIPS, n))
    means = signs @ d / n
    squares = (d ** 2).sum(axis=0) / n
    variance = np.maximum(squares - means ** 2, 0.0) * n / (n - 1) / n
    varying = d.std(axis=0) > 0
    z = np.zeros_like(means)
    z[:, varying] = np.abs(means[:, varying]) / np.sqrt(
        np.maximum(variance[:, varying], 1e-300))
    return np.sort(z.max(axis=1))


def quantile(sorted_values, level):
    """The smallest value v with P(max <= v) >= 1 - level."""
    index = int(math.ceil((1.0 - level) * len(sorted_values))) - 1
    return sorted_values[min(max(index, 0), len(sorted_values) - 1)]


def sweep_critical_value(null_maxima, level):
    """k with prod_c P(max_c <= k) = 1 - level, the maxima independent (other
    networks at every concentration)."""
    candidates = np.unique(np.concatenate(null_maxima))
    lo, hi = 0, len(candidates) - 1
    def coverage(k):
        return np.prod([np.searchsorted(m, k, side="right") / len(m) for m in null_maxima])
    while lo < hi:
        mid = (lo + hi) // 2
        if coverage(candidates[mid]) >= 1.0 - level:
            hi = mid
        else:
            lo = mid + 1
    return candidates[lo]


def z_values(mean, error):
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(error > 0, np.abs(mean) / error,
                        np.where(mean != 0, np.inf, 0.0))


def paired_means(table, runs, reference, c):
    """mean_and_error() of the paired differences at c of each of `runs`
    that has two networks or more in common with the reference there."""
    result = []
    for run in runs:
        if (run, c) in table:
            d = differences(table, run, reference, c)
            if d is not None:
                result.append(mean_and_error(d))
    return result


def judge(table, reference, controls, tolerance_controls, level):
    concentrations = sorted({c for run, c in table if run == reference})
    runs = sorted({run for run, _ in table if run != reference})
    tolerance = {}
    control_counts = {}
    for c in concentrations:
        tolerance_means = paired_means(table, tolerance_controls, reference, c)
        if tolerance_means:
            t = np.zeros(len(STATISTICS))
            for mean, _ in tolerance_means:
                t = np.maximum(t, np.abs(mean))
            tolerance[c] = t
        counts = []
        for mean, error in paired_means(table, controls, reference, c):
            z = z_values(mean, error)
            counts.append((int((z > 2).sum()), float(z.max())))
        if counts:
            control_counts[c] = (max(n for n, _ in counts), max(z for _, z in counts))
    rows = []
    for run in runs:
        cells = []
        for c in concentrations:
            if (run, c) not in table or c not in tolerance or c not in control_counts:
                continue
            d = differences(table, run, reference, c)
            if d is None:
                continue
            mean, error = mean_and_error(d)
            excess_value = np.abs(mean) - tolerance[c]
            with np.errstate(divide="ignore", invalid="ignore"):
                excess = np.where(error > 0, excess_value / error,
                                  np.where(excess_value > 0, np.inf, -np.inf))
            z = z_values(mean, error)
            worst = int(np.argmax(excess))
            maxima = sign_flip_maxima(d)
            p_zero = float((maxima >= z.max() - 1e-12).mean())
            cells.append({"c": c, "mean": mean, "error": error, "excess": excess,
                          "worst": worst, "maxima": maxima, "z": z, "p_zero": p_zero,
                          "networks": d.shape[0]})
        # The families: c = 0 alone, the concentrations with vacancies together.
        families = [[x for x in cells if x["c"] == 0.0], [x for x in cells if x["c"] > 0.0]]
        for family in families:
            if not family:
                continue
            k = sweep_critical_value([x["maxima"] for x in family], level)
            for x in family:
                i = x["worst"]
                most, largest = control_counts[x["c"]]
                beyond = int((x["z"] > 2).sum())
                top = int(np.argmax(x["z"]))
                rows.append({
                    "vacancy_concentration": x["c"], "run": run,
                    "control": run in controls, "networks": x["networks"],
                    "beyond_2se": beyond, "max_abs_z": float(x["z"].max()),
                    "max_abs_z_statistic": STATISTICS[top] if top else "energy_per_spring_percent",
                    "controls_most_beyond_2se": most, "controls_max_abs_z": largest,
                    "agrees": bool(beyond <= most and x["z"].max() <= largest),
                    "worst_statistic": STATISTICS[i] if i else "energy_per_spring_percent",
                    "paired_difference": x["mean"][i], "standard_error": x["error"][i],
                    "tolerance": tolerance[x["c"]][i], "excess_se": x["excess"][i],
                    "critical_value": k, "family_concentrations": len(family),
                    "critical_value_alone": quantile(x["maxima"], level),
                    "p_zero": x["p_zero"],
                    "tolerance_agrees": bool(x["excess"][i] <= k)})
    rows.sort(key=lambda r: (r["vacancy_concentration"], r["run"]))
    return rows


def fmt(value):
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, float):
        return "inf" if math.isinf(value) else f"{value:.4g}"
    return value


def markdown(rows, controls):
    cs = sorted({r["vacancy_concentration"] for r in rows})
    runs = sorted({r["run"] for r in rows}, key=lambda r: (r not in controls, r))
    cell = {(r["vacancy_concentration"], r["run"]): r for r in rows}
    print("The decision, rule (a)/(b): beyond 2 SE, largest z (**yes** if both "
          "are at most the controls')\n")
    controls_line = "| controls (most, largest) | " + " | ".join(
        "{} / {:.2f}".format(*next((r["controls_most_beyond_2se"], r["controls_max_abs_z"])
                                   for r in rows if r["vacancy_concentration"] == c))
        for c in cs) + " | |"
    table(runs, cs, cell, "agrees",
          lambda r: f"{r['beyond_2se']} / {r['max_abs_z']:.2f}", controls_line)
    print("\nThe statistical reading: excess over the tolerance / critical value, in SE\n")
    table(runs, cs, cell, "tolerance_agrees", excess_text)


def excess_text(r):
    x = r["excess_se"]
    text = "-" if math.isinf(x) and x < 0 else f"{x:.1f}"
    return f"{text} / {r['critical_value']:.1f}"


def table(runs, cs, cell, verdict, text, first_line=None):
    """A markdown table, a row per run and a column per concentration: each
    cell '**yes**' or 'no' by the row's `verdict` column and text(row), the
    last column how many of the c > 0 cells agree; `first_line` (if any)
    before the runs' rows."""
    print("| run | " + " | ".join(f"c = {c:g}" for c in cs) + " | c > 0 |")
    print("|---|" + "---|" * (len(cs) + 1))
    if first_line is not None:
        print(first_line)
    for run in runs:
        cells = []
        every = []
        for c in cs:
            r = cell.get((c, run))
            if r is None:
                cells.append("")
                continue
            if c > 0:
                every.append(r[verdict])
            cells.append(f"{'**yes**' if r[verdict] else 'no'} {text(r)}")
        total = f"{sum(every)} of {len(every)}" if every else ""
        print(f"| `{run}` | " + " | ".join(cells) + f" | {total} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("inputs", nargs="*", default=DEFAULT_INPUTS)
    parser.add_argument("--reference", default="fused_lbfgs")
    parser.add_argument("--controls", default="lbfgs,fused_lbfgs_rank10")
    parser.add_argument("--tolerance-controls",
                        default="lbfgs,fused_lbfgs_rank10,fused_lbfgs_force_1e-7")
    parser.add_argument("--level", type=float, default=0.05)
    parser.add_argument("--out")
    parser.add_argument("--markdown", action="store_true")
    args = parser.parse_args()
    if not 0.0 < args.level < 1.0:
        fail(f"--level must be in (0, 1), not {args.level}")
    controls = [c for c in args.controls.split(",") if c]
    tolerance_controls = [c for c in args.tolerance_controls.split(",") if c]
    if not controls or not tolerance_controls:
        fail("--controls and --tolerance-controls need at least one run each")
    table = read(args.inputs)
    if not any(run == args.reference for run, _ in table):
        fail(f"no rows of the reference {args.reference}")
    rows = judge(table, args.reference, controls, tolerance_controls, args.level)
    if not rows:
        fail("no concentration has a control and a run")
    if args.out:
        with open(args.out, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(rows[0]))
            writer.writeheader()
            for row in rows:
                writer.writerow({k: fmt(v) for k, v in row.items()})
    if args.markdown:
        markdown(rows, controls)
    else:
        for r in rows:
            print(f"c = {r['vacancy_concentration']:<6g} {r['run']:<34} "
                  f"(a)/(b): {r['beyond_2se']:2d} beyond 2 SE, max z {r['max_abs_z']:5.2f} "
                  f"(controls {r['controls_most_beyond_2se']}, {r['controls_max_abs_z']:.2f}) "
                  f"{'agrees' if r['agrees'] else 'no    '} | tolerance: "
                  f"{r['worst_statistic']} excess {r['excess_se']:5.2f} SE, critical "
                  f"{r['critical_value']:.2f}, p_zero {r['p_zero']:.3f} "
                  f"{'agrees' if r['tolerance_agrees'] else 'no'}")


if __name__ == "__main__":
    main()
