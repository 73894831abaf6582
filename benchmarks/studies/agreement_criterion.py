#!/usr/bin/python3
"""The agreement criterion for fast relaxation paths (docs/minimizers.md,
"When a fast path agrees with the reference"), applied to stored paired
statistics.

    /usr/bin/python3 benchmarks/studies/agreement_criterion.py [PAIRED.csv ...]
        [--out data/relax_vacancies/agreement_criterion.csv] [--markdown]

PAIRED.csv are tables of benchmarks/studies/paired_statistics.py (columns run,
reference?, vacancy_concentration, statistic, paired_difference,
standard_error, ...); only rows against the reference `fused_lbfgs` are used
(a file without a `reference` column is taken to be against it). Default:
data/relax_vacancies/paired_64x48.csv and paired_64x48_protocols.csv (16
paired 64 x 48 networks per concentration, the same networks in both).

Per concentration, with z = paired_difference / standard_error over the
twelve statistics (energy per spring, H_q and C_sat^(1/q) for five q, w_sat):
  - the controls are the reference's own variants: `lbfgs` (the same
    algorithm through Ceres' residual path, other rounding) and
    `fused_lbfgs_rank10` (plain L-BFGS of rank 10);
  - where the reference is not unique (c = 0.4: its high-q exponents still
    move between max force 1e-5 and 1e-7), a run agrees if (a) it has no
    more statistics with |z| > 2 than the control with the most, and (b) its
    largest |z| is no larger than the largest |z| of the controls (the
    statistics have different units, so "the largest difference" is compared
    in standard errors);
  - elsewhere the reference is unique and a run agrees if it is consistent
    with zero: no statistic with |z| > 2.
The controls are judged by the same rule, so that the table shows how often
the reference's own variants meet it.

Writes one row per (concentration, run): beyond_2se, max_abs_z, the rule,
agrees; --markdown prints the table docs/minimizers.md shows.
"""
import argparse
import collections
import csv
import math
import os
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
DEFAULT_INPUTS = [os.path.join(ROOT, "data", "relax_vacancies", f)
                  for f in ("paired_64x48.csv", "paired_64x48_protocols.csv")]
REFERENCE = "fused_lbfgs"
CONTROLS = ("lbfgs", "fused_lbfgs_rank10")
# The concentrations where the reference moves with its own stopping force
# (docs/notes/2026-12-17-protocols-and-the-references-drift.md).
NOT_UNIQUE = {0.4}


def read(paths):
    """{(c, run): {statistic: z}}"""
    table = collections.defaultdict(dict)
    for path in paths:
        try:
            with open(path, newline="") as f:
                rows = list(csv.DictReader(f))
        except OSError as e:
            sys.exit(f"agreement_criterion.py: cannot read {path}: {e.strerror}")
        for line, row in enumerate(rows, start=2):
            if row.get("reference", REFERENCE) != REFERENCE:
                continue
            try:
                c = round(float(row["vacancy_concentration"]), 6)
                difference = float(row["paired_difference"])
                error = float(row["standard_error"])
            except (KeyError, TypeError, ValueError):
                sys.exit(f"agreement_criterion.py: {path}:{line}: needs numeric "
                         "vacancy_concentration, paired_difference, standard_error")
            z = difference / error if error > 0 else (0.0 if difference == 0 else math.inf)
            table[(c, row["run"])][row["statistic"]] = z
    return table


def judge(table):
    rows = []
    for c in sorted({c for c, _ in table}):
        controls = [table[(c, r)] for r in CONTROLS if (c, r) in table]
        if len(controls) != len(CONTROLS):
            continue
        most_beyond = max(sum(abs(z) > 2 for z in s.values()) for s in controls)
        largest = max(max(abs(z) for z in s.values()) for s in controls)
        for run in sorted(r for cc, r in table if cc == c):
            z = table[(c, run)]
            beyond = sum(abs(v) > 2 for v in z.values())
            max_z = max(abs(v) for v in z.values())
            if c in NOT_UNIQUE:
                rule = "controls"
                agrees = beyond <= most_beyond and max_z <= largest
            else:
                rule = "zero"
                agrees = beyond == 0
            rows.append({"vacancy_concentration": c, "run": run,
                         "control": run in CONTROLS, "statistics": len(z),
                         "beyond_2se": beyond, "max_abs_z": max_z, "rule": rule,
                         "controls_most_beyond_2se": most_beyond,
                         "controls_max_abs_z": largest, "agrees": agrees})
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("inputs", nargs="*", default=DEFAULT_INPUTS)
    parser.add_argument("--out")
    parser.add_argument("--markdown", action="store_true")
    args = parser.parse_args()
    rows = judge(read(args.inputs))
    if not rows:
        sys.exit("agreement_criterion.py: no concentration has both controls")
    if args.out:
        with open(args.out, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(rows[0]))
            writer.writeheader()
            for row in rows:
                writer.writerow({k: (f"{v:.3f}" if isinstance(v, float) and k != "vacancy_concentration"
                                     else str(v).lower() if isinstance(v, bool) else v)
                                 for k, v in row.items()})
    if args.markdown:
        cs = sorted({r["vacancy_concentration"] for r in rows})
        runs = sorted({r["run"] for r in rows}, key=lambda r: (r not in CONTROLS, r))
        cell = {(r["vacancy_concentration"], r["run"]): r for r in rows}
        print("| run | " + " | ".join(f"c = {c:g}" for c in cs) + " |")
        print("|---|" + "---|" * len(cs))
        for run in runs:
            cells = []
            for c in cs:
                r = cell.get((c, run))
                cells.append("" if r is None else
                             f"{'**yes**' if r['agrees'] else 'no'} {r['beyond_2se']}, {r['max_abs_z']:.1f}")
            print(f"| `{run}` | " + " | ".join(cells) + " |")
    else:
        for r in rows:
            print(f"c = {r['vacancy_concentration']:<6g} {r['run']:<34} beyond 2 SE "
                  f"{r['beyond_2se']:>2}  max |z| {r['max_abs_z']:5.2f}  ({r['rule']}) "
                  f"{'agrees' if r['agrees'] else 'no'}")


if __name__ == "__main__":
    main()
