#!/usr/bin/python3
"""Compares a gelnet Table I study with the paper's Table I and its findings.

    /usr/bin/python3 scripts/check_table1.py RUN_DIR [--paper data/paper/table1.csv]
        [--known data/paper/known_differences.csv] [--z 3.3] [--report OUT.csv]

RUN_DIR is a `gelnet run` directory of a Table I config (hurst_table.csv,
saturation.csv and crossover.csv with their jackknife errors), or a stored
study (data/reproduction/paper/table1). Concentrations with fewer than
--min-realizations realisations (default 2: no jackknife error with one) are
listed as unchecked and left out of every check below.

1. Every cell H_q(c) of the paper's Table I is compared with gelnet's at the
   same c: z = (H_gelnet - H_paper) / sigma, sigma^2 = e^2 + e_paper^2, e the
   jackknife error over gelnet's realisations and e_paper the paper's, which
   it did not print: estimated as e sqrt(lx / 1024) sqrt(n / n_paper) (C_q
   averages over the lx positions of each surface; the paper had 1024 and
   n_paper = 10 realisations, 13 at c = 0.495). A cell disagrees if |z| > Z
   (default 3.3: a two-sided false-alarm rate of 0.1% per cell, about 4% for
   the 45 cells if they were independent).
2. The disagreeing cells must be exactly those listed in --known
   (vacancy_concentration,q,reason: each a difference explained in
   docs/reproduction.md). A new disagreement fails, and so does a listed one
   that now agrees (the explanation would be stale).
3. The paper's qualitative findings. Two must hold outright:
   - H_q decreases with q at every c (each step H_q - H_q' > -2 sigma);
   - H_1 is near 0.96 at every c (|H_1 - 0.96| <= 0.03 + 2 e; the paper's
     H_1 are 0.954-0.971).
   The trends are tested as t = change / sigma: "holds" for t > 2, a failure
   for t < -2 (the data contradict the paper), "not resolved" between (the
   errors are too large to tell; reported, not a failure):
   - H_q falls with c for q > 1 and rises for q < 1 (from the lowest to the
     highest c), and no step between neighbouring concentrations goes against
     that by more than 3 sigma;
   - C_sat^(1/q) grows from c = 0 and from c = 0.4 to the highest c, and so
     does w_sat from 0.4;
   - l_x grows from c = 0.4 to the highest c, for q >= 1 (the paper: a
     background value up to 40%, then a rise).

Prints one line per cell and per check; exit status 0 if everything holds,
1 otherwise. --report writes every cell (c, q, gelnet, error, paper, z,
disagrees, known) as CSV.
"""
import argparse
import csv
import math
import os
import sys

import yaml

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def read_table(path, allow_empty=False):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"check_table1.py: cannot read {path}: {e.strerror}")
    if not rows and not allow_empty:
        sys.exit(f"check_table1.py: {path}: no rows")
    parsed = []
    for line, row in enumerate(rows, start=2):
        values = {}
        for key, text in row.items():
            if key == "reason":
                values[key] = text
                continue
            try:
                values[key] = float(text)
            except (TypeError, ValueError):
                sys.exit(f"check_table1.py: {path}:{line}: column {key}: "
                         f"not a number: {text!r}")
        parsed.append(values)
    return parsed


def find_row(rows, c):
    for row in rows:
        if abs(row["vacancy_concentration"] - c) < 1e-9:
            return row
    return None


def read_lx(run_dir):
    """network.lx of the run's config.yaml."""
    path = os.path.join(run_dir, "config.yaml")
    try:
        with open(path) as f:
            config = yaml.safe_load(f)
    except OSError as e:
        sys.exit(f"check_table1.py: cannot read {path}: {e.strerror}")
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f"{path}:{mark.line + 1}" if mark is not None else path
        sys.exit(f"check_table1.py: {where}: not valid YAML: {getattr(e, 'problem', None) or e}")
    network = config.get("network") if isinstance(config, dict) else None
    lx = network.get("lx") if isinstance(network, dict) else None
    if isinstance(lx, bool) or not isinstance(lx, (int, float)):
        sys.exit(f"check_table1.py: {path} has no numeric network.lx")
    return float(lx)


def q_names(row, prefix):
    return [k[len(prefix):] for k in row if k.startswith(prefix)]


def weighted_slope(xs, ys, es):
    """Slope and its standard error of a weighted least-squares line."""
    w = [1.0 / (e * e) for e in es]
    sw = sum(w)
    mx = sum(wi * x for wi, x in zip(w, xs)) / sw
    my = sum(wi * y for wi, y in zip(w, ys)) / sw
    sxx = sum(wi * (x - mx) ** 2 for wi, x in zip(w, xs))
    sxy = sum(wi * (x - mx) * (y - my) for wi, x, y in zip(w, xs, ys))
    return sxy / sxx, math.sqrt(1.0 / sxx)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("run_dir")
    parser.add_argument("--paper", default=os.path.join(ROOT, "data", "paper", "table1.csv"))
    parser.add_argument("--known", default=os.path.join(ROOT, "data", "paper",
                                                        "known_differences.csv"))
    parser.add_argument("--z", type=float, default=3.3)
    parser.add_argument("--report")
    parser.add_argument("--min-realizations", type=int, default=2,
                        help="check only concentrations with at least this many "
                             "realisations (a jackknife error needs 2); the others "
                             "are listed as unchecked (default 2)")
    parser.add_argument("--allow-none-checked", action="store_true",
                        help="exit 0 when no concentration has --min-realizations "
                             "realisations yet (a production study just begun)")
    args = parser.parse_args()

    hurst = read_table(os.path.join(args.run_dir, "hurst_table.csv"))
    saturation = read_table(os.path.join(args.run_dir, "saturation.csv"))
    crossover = read_table(os.path.join(args.run_dir, "crossover.csv"))
    # A study still running (or cut short) has concentrations with too few
    # realisations for an error: those are reported, not checked.
    unchecked = sorted(row["vacancy_concentration"] for row in hurst
                       if row["realizations"] < args.min_realizations)
    if unchecked:
        print(f"unchecked (fewer than {args.min_realizations} realisations): c = "
              + ", ".join(f"{c:g}" for c in unchecked))

    def checked(rows):
        return [row for row in rows
                if not any(abs(row["vacancy_concentration"] - c) < 1e-9 for c in unchecked)]

    hurst, saturation, crossover = checked(hurst), checked(saturation), checked(crossover)
    if not hurst:
        message = (f"{args.run_dir}: no concentration has {args.min_realizations} "
                   f"realisations")
        if args.allow_none_checked:
            print(f"check_table1.py: {message} yet: nothing checked")
            sys.exit(0)
        sys.exit(f"check_table1.py: {message}")
    paper = read_table(args.paper)
    known = {}
    if os.path.exists(args.known):
        for row in read_table(args.known, allow_empty=True):
            known[(round(row["vacancy_concentration"], 6), row["q"])] = row["reason"]
    lx = read_lx(args.run_dir)
    failures = []

    # 1 and 2: the cells.
    print(f"Table I cells: gelnet {args.run_dir} (lx {lx:g}) against the paper, |z| <= {args.z}")
    print(f"{'c':>6} {'q':>4} {'gelnet':>8} {'error':>7} {'paper':>7} {'z':>6}")
    report = []
    flagged = set()
    for prow in paper:
        c = prow["vacancy_concentration"]
        grow = find_row(hurst, c)
        if grow is None:
            why = ("unchecked: too few realisations"
                   if any(abs(c - u) < 1e-9 for u in unchecked)
                   else f"not in {args.run_dir}/hurst_table.csv, skipped")
            print(f"{c:6.3f}: {why}")
            continue
        n = grow["realizations"]
        n_paper = 13 if abs(c - 0.495) < 1e-9 else 10
        for q in q_names(prow, "H_"):
            value, error = grow[f"H_{q}"], grow[f"err_H_{q}"]
            paper_error = error * math.sqrt(lx / 1024.0) * math.sqrt(n / n_paper)
            sigma = math.hypot(error, paper_error)
            z = (value - prow[f"H_{q}"]) / sigma
            disagrees = not abs(z) <= args.z
            key = (round(c, 6), float(q))
            if disagrees:
                flagged.add(key)
            mark = ("DIFFERS (known)" if key in known else "DIFFERS") if disagrees else ""
            print(f"{c:6.3f} {q:>4} {value:8.4f} {error:7.4f} {prow[f'H_{q}']:7.4f} "
                  f"{z:6.2f}  {mark}")
            report.append({"vacancy_concentration": c, "q": q, "gelnet": value,
                           "error": error, "paper": prow[f"H_{q}"],
                           "z": z, "disagrees": disagrees, "known": key in known})
    for key in sorted(flagged - set(known)):
        failures.append(f"H_{key[1]:g} at c = {key[0]:g} disagrees with the paper "
                        f"and is not among the known differences ({args.known})")
    checked_cs = {round(row["vacancy_concentration"], 6) for row in hurst}
    for key in sorted(k for k in set(known) - flagged if k[0] in checked_cs):
        failures.append(f"H_{key[1]:g} at c = {key[0]:g} is listed as a known "
                        f"difference ({known[key]}) but agrees now: update "
                        f"{args.known} and docs/reproduction.md")

    # 3: the findings. A trend t (in units of its sigma) holds if t > 2, is
    # contradicted if t < -2 (a failure) and is "not resolved" between.
    def check(ok, text):
        print(f"{'holds ' if ok else 'FAILS '} {text}")
        if not ok:
            failures.append(text)

    def trend(t, text):
        if t > 2:
            print(f"holds  {text} (t = {t:.1f})")
        elif t < -2:
            print(f"FAILS  {text}: contradicted (t = {t:.1f})")
            failures.append(f"{text}: contradicted (t = {t:.1f})")
        else:
            print(f"open   {text}: not resolved by these errors (t = {t:.1f})")

    def step(rows, low, high, column):
        """(value(high) - value(low)) / sigma."""
        a, b = find_row(rows, low), find_row(rows, high)
        sigma = math.hypot(a.get("err_" + column, 0.0), b.get("err_" + column, 0.0))
        difference = b[column] - a[column]
        if not sigma > 0:
            return math.copysign(math.inf, difference)
        return difference / sigma

    qs = q_names(hurst[0], "H_")
    for row in hurst:
        c = row["vacancy_concentration"]
        for a, b in zip(qs, qs[1:]):
            difference = row[f"H_{a}"] - row[f"H_{b}"]
            sigma = math.hypot(row[f"err_H_{a}"], row[f"err_H_{b}"])
            check(difference > -2 * sigma, f"H_{a} >= H_{b} at c = {c:g} "
                  f"({row[f'H_{a}']:.4f} vs {row[f'H_{b}']:.4f})")
        check(abs(row["H_1"] - 0.96) <= 0.03 + 2 * row["err_H_1"],
              f"H_1 near 0.96 at c = {c:g} ({row['H_1']:.4f} +- {row['err_H_1']:.4f})")
    cs = sorted(row["vacancy_concentration"] for row in hurst)
    c_min, c_max = cs[0], cs[-1]
    if len(cs) < 2:
        print("open   the trends with c: one concentration checked")
    for q in (qs if len(cs) >= 2 else []):
        if float(q) == 1.0:
            continue
        sign = -1.0 if float(q) > 1 else 1.0
        word = "falls" if sign < 0 else "rises"
        trend(sign * step(hurst, c_min, c_max, f"H_{q}"),
              f"H_{q} {word} from c = {c_min:g} to {c_max:g}")
        # No step between neighbouring concentrations against the trend.
        for low, high in zip(cs, cs[1:]):
            t = sign * step(hurst, low, high, f"H_{q}")
            check(t >= -3, f"H_{q} does not turn between c = {low:g} and {high:g} "
                  f"(t = {t:.1f} along the trend; a turn is t < -3)")
    if c_max > 0.4 and find_row(saturation, 0.4) and find_row(crossover, 0.4):
        for q in q_names(saturation[0], "Csat_"):
            trend(step(saturation, c_min, c_max, f"Csat_{q}"),
                  f"C_sat^(1/{q}) grows from c = {c_min:g} to {c_max:g}")
            trend(step(saturation, 0.4, c_max, f"Csat_{q}"),
                  f"C_sat^(1/{q}) grows from c = 0.4 to {c_max:g}")
        trend(step(saturation, 0.4, c_max, "w_sat"), f"w_sat grows from c = 0.4 to {c_max:g}")
        for q in q_names(crossover[0], "lx_"):
            if float(q) < 1:
                continue
            trend(step(crossover, 0.4, c_max, f"lx_{q}"),
                  f"l_x(q = {q}) grows from c = 0.4 to {c_max:g}")

    if args.report:
        with open(args.report, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(report[0]))
            writer.writeheader()
            writer.writerows(report)
    if failures:
        print(f"\n{len(failures)} failure(s):")
        for text in failures:
            print(f"  - {text}")
        return 1
    print("\nall checks hold")
    return 0


if __name__ == "__main__":
    sys.exit(main())
