#!/usr/bin/python3
"""Side-by-side statistics of the relaxation protocols on paired networks.

    /usr/bin/python3 benchmarks/studies/protocol_table.py OUT STORED_NETWORKS_CSV
        [--csv OUT.csv] [--markdown OUT.md]

OUT is a benchmarks/studies/protocol_study.sh directory (OUT/protocol_networks.csv with
the runs OUT/paper and OUT/paper_converged, and their run directories);
STORED_NETWORKS_CSV a benchmarks/studies/paired_vacancies.sh networks file of the same
networks (data/relax_vacancies/paired_LXxLY_networks.csv) with the runs
fused_lbfgs (plain Ceres L-BFGS to convergence, the reference of issue 12)
and floor_0.1_floppy_shift_1e-2 (preconditioned_lbfgs with its defaults, the
fast path). Networks are matched by (concentration, realisation).

Per concentration and statistic (energy per spring, H_q at 2^-3.5, w_sat,
C_sat^(1/q)) it writes the mean of each protocol over the networks all four
have, and the paired mean difference of each from fused_lbfgs with its
standard error. Per concentration it adds the ensemble crossover lengths l_x
(crossover.csv, with jackknife errors) and the layer profile (the mean
relaxed height of rows at 1/4, 1/2, 3/4 of the height and of the top row over
their reference height, c*/ensemble/profile.csv) of the two runs in OUT.
"""
import argparse
import csv
import math
import os
import sys

PROTOCOLS = [("paper", "paper protocol (3e4 evaluations)"),
             ("paper_converged", "Liu-Nocedal L-BFGS, converged"),
             ("fused_lbfgs", "Ceres L-BFGS, converged (reference)"),
             ("floor_0.1_floppy_shift_1e-2", "fast path (preconditioned_lbfgs)")]
STATISTICS = ["energy_per_spring", "H_0.5", "H_1", "H_1.5", "H_2", "H_2.5",
              "w_sat", "Csat_0.5", "Csat_1", "Csat_1.5", "Csat_2", "Csat_2.5"]


def read_rows(path):
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"protocol_table.py: cannot read {path}: {e.strerror}")


def by_network(rows, run_name):
    table = {}
    for row in rows:
        if os.path.basename(row["run"].rstrip("/")) == run_name:
            key = (f"{float(row['concentration']):.3f}", row["realization"])
            table[key] = {k: float(v) for k, v in row.items()
                          if k not in ("run", "concentration", "realization")}
    return table


def mean_error(values):
    n = len(values)
    mean = sum(values) / n
    if n < 2:
        return mean, float("nan")
    return mean, math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1) / n)


def ensemble_extras(run_dir, concentration):
    """l_x per q (with errors) and the layer-profile ratios of one run."""
    extras = {}
    path = os.path.join(run_dir, "crossover.csv")
    if os.path.exists(path):
        for row in read_rows(path):
            if abs(float(row["vacancy_concentration"]) - float(concentration)) < 1e-9:
                for k, v in row.items():
                    if k.startswith("lx_") or k.startswith("err_lx_"):
                        extras[k] = float(v)
    profile = os.path.join(run_dir, f"c{float(concentration):.3f}", "ensemble", "profile.csv")
    if os.path.exists(profile):
        rows = [r for r in read_rows(profile) if float(r["y_reference"]) > 0
                and r["y_mean"] not in ("nan", "")]
        if rows:
            top = len(rows)
            for name, index in (("profile_quarter", top // 4), ("profile_half", top // 2),
                                ("profile_three_quarters", 3 * top // 4),
                                ("profile_top", top - 1)):
                row = rows[min(index, top - 1)]
                extras[name] = float(row["y_mean"]) / float(row["y_reference"])
    return extras


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out")
    parser.add_argument("stored")
    parser.add_argument("--csv")
    parser.add_argument("--markdown")
    args = parser.parse_args()
    new_rows = read_rows(os.path.join(args.out, "protocol_networks.csv"))
    stored_rows = read_rows(args.stored)
    tables = {name: by_network(new_rows if name.startswith("paper") else stored_rows, name)
              for name, _ in PROTOCOLS}
    for name, table in tables.items():
        if not table:
            sys.exit(f"protocol_table.py: no networks of run {name}")
    common = set.intersection(*(set(t) for t in tables.values()))
    concentrations = sorted({key[0] for key in common}, key=float)
    out_rows = []
    lines = ["| c | networks | statistic | " +
             " | ".join(label for _, label in PROTOCOLS) +
             " | paper - reference | converged Liu-Nocedal - reference | fast path - reference |",
             "|---" * (6 + len(PROTOCOLS)) + "|"]
    for c in concentrations:
        keys = sorted(k for k in common if k[0] == c)
        n = len(keys)
        for statistic in STATISTICS:
            row = {"vacancy_concentration": c, "networks": n, "statistic": statistic}
            cells = []
            for name, _ in PROTOCOLS:
                mean, error = mean_error([tables[name][k][statistic] for k in keys])
                row[f"{name}_mean"] = mean
                row[f"{name}_error"] = error
                cells.append(f"{mean:.4g} ± {error:.2g}")
            differences = []
            for name in ("paper", "paper_converged", "floor_0.1_floppy_shift_1e-2"):
                mean, error = mean_error([tables[name][k][statistic] -
                                          tables["fused_lbfgs"][k][statistic] for k in keys])
                row[f"{name}_minus_reference"] = mean
                row[f"{name}_minus_reference_error"] = error
                flag = " **" if abs(mean) > 2 * error and abs(mean) > 1e-6 else ""
                differences.append(f"{mean:+.4f} ± {error:.4f}{flag}")
            out_rows.append(row)
            if statistic in ("energy_per_spring", "H_0.5", "H_2", "w_sat", "Csat_2"):
                lines.append(f"| {c} | {n} | {statistic} | " + " | ".join(cells) + " | " +
                             " | ".join(differences) + " |")
        for name in ("paper", "paper_converged"):
            extras = ensemble_extras(os.path.join(args.out, name), c)
            for key, value in extras.items():
                out_rows.append({"vacancy_concentration": c, "networks": n,
                                 "statistic": key, f"{name}_mean": value})
    if args.csv:
        fields = ["vacancy_concentration", "networks", "statistic"]
        for row in out_rows:
            fields += [k for k in row if k not in fields]
        with open(args.csv, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=fields)
            writer.writeheader()
            writer.writerows(out_rows)
    text = "\n".join(lines) + "\n"
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(text)
    print(text)
    # l_x and the profile.
    print("ensemble l_x (q = 0.5, 2) and layer profile y/y_ref at 1/4, 1/2, 3/4, top:")
    for c in concentrations:
        for name in ("paper", "paper_converged"):
            e = ensemble_extras(os.path.join(args.out, name), c)
            lx = "  ".join(f"lx_{q} {e.get('lx_' + q, float('nan')):.3g} ± "
                           f"{e.get('err_lx_' + q, float('nan')):.2g}" for q in ("0.5", "2"))
            prof = " ".join(f"{e.get(k, float('nan')):.4f}" for k in
                            ("profile_quarter", "profile_half", "profile_three_quarters",
                             "profile_top"))
            print(f"  c {c} {name:16s} {lx}   profile {prof}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
