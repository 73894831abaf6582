#!/usr/bin/python3
"""Table I side by side: the paper's and gelnet's, as a markdown table.

    /usr/bin/python3 benchmarks/studies/table1_side_by_side.py LABEL=HURST_TABLE.csv ...
        [--paper data/paper/table1.csv] [--digits 3]

Each LABEL=FILE is a hurst_table.csv (with err_H_q columns); for every
concentration of the paper's table the paper's row comes first, then one row
per file that has that concentration, values with their jackknife errors in
units of the last digit, e.g. 0.719(20).
"""
import argparse
import csv
import math
import os
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")


def read(path):
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"table1_side_by_side.py: cannot read {path}: {e.strerror}")


def with_error(value, error, digits):
    if math.isnan(error):
        return f"{value:.{digits}f}"
    return f"{value:.{digits}f}({round(error * 10 ** digits):d})"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("tables", nargs="+", help="LABEL=hurst_table.csv")
    parser.add_argument("--paper", default=os.path.join(ROOT, "data", "paper", "table1.csv"))
    parser.add_argument("--digits", type=int, default=3)
    args = parser.parse_args()
    paper = read(args.paper)
    qs = [k[2:] for k in paper[0] if k.startswith("H_")]
    sources = []
    for spec in args.tables:
        if "=" not in spec:
            sys.exit(f"table1_side_by_side.py: expected LABEL=FILE, got {spec!r}")
        label, path = spec.split("=", 1)
        sources.append((label, read(path)))
    print("| c | source | " + " | ".join(f"H_{q}" for q in qs) + " |")
    print("|---|---|" + "---|" * len(qs))
    for prow in paper:
        c = float(prow["vacancy_concentration"])
        print(f"| {c:g} | paper | " + " | ".join(prow[f"H_{q}"] for q in qs) + " |")
        for label, rows in sources:
            for row in rows:
                if abs(float(row["vacancy_concentration"]) - c) < 1e-9:
                    cells = [with_error(float(row[f"H_{q}"]), float(row[f"err_H_{q}"]),
                                        args.digits) for q in qs]
                    print(f"| | {label}, {int(float(row['realizations']))} real. | " +
                          " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
