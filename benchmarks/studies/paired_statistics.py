#!/usr/bin/python3
"""Network-by-network differences of the surface statistics between runs.

    /usr/bin/python3 benchmarks/studies/paired_statistics.py REFERENCE RUN [RUN ...]
        [--csv OUT] [--networks-csv OUT] [--gelnet build/gelnet] [--L 0.0884]

Each argument is a `gelnet run` output directory of the same config and seed
(so realisation r at concentration c is the same network in every run), with
analysis on, so that every c*/r*/ holds surface.csv and hurst.csv. For every
network present in REFERENCE and RUN this reads

  - the energy per spring (summary.yaml),
  - H_q at the lag nearest to --L (hurst.csv; 2^-3.5 = 0.0884, the paper's
    Table I),
  - w_sat and C_sat^(1/q), by `gelnet analyze surface.csv` of that network
    alone (the project's own definitions, applied to one profile),

and prints, per RUN and concentration, the mean paired difference RUN -
REFERENCE with its standard error over the networks (the energy in per cent
of the reference's), the reference's mean, and whether |mean| <= 2 standard
errors ("consistent with zero" at about 95%; differences below 1e-5 per cent
of the energy or 1e-6 in the others, the same minimum to round-off, count as
zero). REFERENCE (or a RUN) may also be CSV#NAME: the rows of run NAME in a
--networks-csv file written earlier (data/relax_vacancies/*_networks.csv),
so that a new variant is compared with a stored reference without rerunning
it. A REFERENCE of several specs joined by "+" (e.g. CSV#lbfgs+CSV#fused_lbfgs)
is their network-by-network mean: two runs of the same algorithm that differ
only in rounding, whose end points differ where the landscape is flat. --csv writes one row per (run,
concentration, statistic); --networks-csv one row per network and run with
every statistic.
"""
import argparse
import csv
import glob
import math
import os
import subprocess
import sys
import tempfile

import yaml


def read_summary(path):
    """A task's summary.yaml (yaml.safe_load: numbers as numbers, converged
    as a bool)."""
    try:
        with open(path) as f:
            summary = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as error:
        mark = getattr(error, "problem_mark", None)
        where = f"{path}:{mark.line + 1}" if mark is not None else path
        sys.exit(f"{os.path.basename(sys.argv[0])}: {where}: {getattr(error, 'problem', None) or error}")
    if not isinstance(summary, dict):
        sys.exit(f"{os.path.basename(sys.argv[0])}: {path}: not a summary (no key: value mapping)")
    return summary


def read_rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def network_statistics(directory, lag, gelnet, cache):
    """{statistic: value} of one realisation directory."""
    summary = read_summary(os.path.join(directory, "summary.yaml"))
    stats = {"energy_per_spring": float(summary["energy_per_spring"]),
             "iterations": float(summary["iterations"]),
             "wall_seconds": float(summary["wall_seconds"]),
             "converged": 1.0 if summary["converged"] is True else 0.0}
    hurst = read_rows(os.path.join(directory, "hurst.csv"))
    row = min(hurst, key=lambda r: abs(math.log(float(r["L"]) / lag)))
    for key, value in row.items():
        if key.startswith("H_"):
            stats[key] = float(value)
    out = os.path.join(cache, directory.strip(os.sep).replace(os.sep, "_"))
    saturation_csv = os.path.join(out, "saturation.csv")
    if not os.path.exists(saturation_csv):
        subprocess.run([gelnet, "analyze", os.path.join(directory, "surface.csv"),
                        "--out", out], check=True, stdout=subprocess.DEVNULL)
    saturation = read_rows(saturation_csv)[0]
    stats["w_sat"] = float(saturation["w_sat"])
    for key, value in saturation.items():
        if key.startswith("Csat_"):
            stats[key] = float(value)
    return stats


def load_networks_csv(spec):
    """{(concentration dir, realisation dir): statistics} of CSV#NAME."""
    path, name = spec.rsplit("#", 1)
    runs = {}
    for row in read_rows(path):
        if row["run"] != name:
            continue
        key = ("c" + row["concentration"], "r" + row["realization"])
        runs[key] = {k: float(v) for k, v in row.items()
                     if k not in ("run", "concentration", "realization")}
    if not runs:
        sys.exit(f"paired_statistics.py: no rows of run {name} in {path}")
    return runs


def load(spec, lag, gelnet, cache):
    """{(concentration dir, realisation dir): statistics} of a run."""
    if "+" in spec:
        parts = [load(part, lag, gelnet, cache) for part in spec.split("+")]
        keys = set(parts[0]).intersection(*parts[1:])
        return {key: {statistic: sum(part[key][statistic] for part in parts) / len(parts)
                      for statistic in parts[0][key]}
                for key in keys}
    if ".csv#" in spec:
        return load_networks_csv(spec)
    runs = {}
    for directory in spec.split(","):
        found = glob.glob(os.path.join(directory, "c*", "r*", "summary.yaml"))
        if not found:
            sys.exit(f"paired_statistics.py: no c*/r*/summary.yaml under {directory}")
        for path in found:
            realisation = os.path.dirname(path)
            if not os.path.exists(os.path.join(realisation, "surface.csv")):
                sys.exit(f"paired_statistics.py: {realisation} has no surface.csv "
                         "(run with analysis.enabled: true)")
            parts = realisation.split(os.sep)
            runs[(parts[-2], parts[-1])] = network_statistics(
                realisation, lag, gelnet, cache)
    return runs


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("reference")
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--csv", help="summary rows (run, concentration, statistic)")
    parser.add_argument("--networks-csv", help="one row per network and run")
    parser.add_argument("--gelnet", default=os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "..", "build", "gelnet"))
    parser.add_argument("--L", type=float, default=2 ** -3.5,
                        help="lag of H_q (default 2^-3.5)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as cache:
        reference = load(args.reference, args.L, args.gelnet, cache)
        runs = [(spec, load(spec, args.L, args.gelnet, cache)) for spec in args.runs]
    rows, network_rows = [], []
    for key in sorted(reference):
        network_rows.append({"run": args.reference, "concentration": key[0][1:],
                             "realization": key[1][1:], **reference[key]})
    for spec, run in runs:
        for key in sorted(run):
            network_rows.append({"run": spec, "concentration": key[0][1:],
                                 "realization": key[1][1:], **run[key]})
        for concentration in sorted({key[0] for key in reference}):
            keys = sorted(k for k in reference if k[0] == concentration and k in run)
            n = len(keys)
            if n < 2:
                continue
            statistics = [s for s in reference[keys[0]]
                          if s not in ("iterations", "wall_seconds", "converged")]
            print(f"{spec}  c = {concentration[1:]}  ({n} networks, "
                  f"{int(sum(run[k]['converged'] for k in keys))} converged, "
                  f"reference {int(sum(reference[k]['converged'] for k in keys))}; "
                  f"mean iterations {sum(run[k]['iterations'] for k in keys) / n:.0f} "
                  f"against {sum(reference[k]['iterations'] for k in keys) / n:.0f})")
            for statistic in statistics:
                if statistic == "energy_per_spring":
                    diffs = [100.0 * (run[k][statistic] / reference[k][statistic] - 1.0)
                             for k in keys]
                    name = "energy_per_spring_percent"
                else:
                    diffs = [run[k][statistic] - reference[k][statistic] for k in keys]
                    name = statistic
                mean = sum(diffs) / n
                error = math.sqrt(sum((d - mean) ** 2 for d in diffs) / (n - 1) / n)
                reference_mean = sum(reference[k][statistic] for k in keys) / n
                # Networks that end in the same minimum differ by round-off
                # and the convergence criterion only: 1e-5 per cent of the
                # energy, 1e-6 in the other statistics count as equal.
                floor = 1e-5 if statistic == "energy_per_spring" else 1e-6
                consistent = abs(mean) <= 2.0 * error + floor
                print(f"  {name:28s} {mean:+.5f} +- {error:.5f}  "
                      f"(reference {reference_mean:.5f})"
                      f"{'' if consistent else '  <- differs'}")
                rows.append({"run": spec, "vacancy_concentration": concentration[1:],
                             "networks": n, "statistic": name,
                             "paired_difference": f"{mean:.6g}",
                             "standard_error": f"{error:.6g}",
                             "reference_mean": f"{reference_mean:.6g}",
                             "consistent_with_zero": str(consistent).lower(),
                             "converged": int(sum(run[k]["converged"] for k in keys)),
                             "reference_converged": int(sum(reference[k]["converged"]
                                                            for k in keys)),
                             "mean_iterations": round(sum(run[k]["iterations"]
                                                          for k in keys) / n),
                             "reference_mean_iterations": round(
                                 sum(reference[k]["iterations"] for k in keys) / n)})
    if args.csv and rows:
        with open(args.csv, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)
    if args.networks_csv and network_rows:
        fields = list(network_rows[0])
        with open(args.networks_csv, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=fields)
            writer.writeheader()
            writer.writerows(network_rows)


if __name__ == "__main__":
    main()
