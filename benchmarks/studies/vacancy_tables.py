#!/usr/bin/python3
"""The tables of docs/notes/2026-12-17-vacancy-preconditioners.md ("Which
minimum: paired statistics" and "Cost against c and size"), from
data/relax_vacancies/: the cost of the uniform shift and of the floor
against c (cost_1thread.csv), and the paired differences from fused_lbfgs of
each statistic named on the command line, with the mean iterations
(paired_64x48.csv).

    /usr/bin/python3 benchmarks/studies/vacancy_tables.py H_2 w_sat
"""
import csv
import os
import statistics
import sys
if any(arg.startswith("-") for arg in sys.argv[1:]):
    print(__doc__.strip().split("\n\n")[1], file=sys.stderr)
    sys.exit(0 if sys.argv[1:] in (["-h"], ["--help"]) else 2)
D = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data", "relax_vacancies") + os.sep
rows = list(csv.DictReader(open(D + "cost_1thread.csv")))
cs = ["0", "0.1", "0.2", "0.3", "0.4", "0.45", "0.47", "0.49", "0.495"]
def cell(rs):
    if not rs: return ""
    its = sorted(int(r["iterations"]) for r in rs)
    conv = all(r["converged"] == "true" for r in rs)
    med = statistics.median(its)
    s = "%s" % format(int(med), ",")
    if not conv:
        s = "> " + s + " (%d of %d not converged)" % (sum(r["converged"] != "true" for r in rs), len(rs))
    return s
print("| c | 128 x 96: uniform shift | floppy shift (default) | floor | 256 x 192: uniform shift | floppy shift (default) | floor |")
print("|---|---|---|---|---|---|---|")
for c in cs:
    # At c = 0 no vacancy key applies: every variant is the same run.
    get = lambda v, lx: [r for r in rows if r["variant"] == ("default" if c == "0" else v) and r["lx"] == lx and r["vacancy_concentration"] == c]
    print("| %s | %s |" % (c, " | ".join(cell(get(v, lx)) for lx in ("128", "256") for v in ("before", "floppy", "default"))))
print()
p = list(csv.DictReader(open(D + "paired_64x48.csv")))
t = {(r["run"], r["vacancy_concentration"], r["statistic"]): r for r in p}
runs = ["lbfgs", "fused_lbfgs_rank10", "uniform_shift_1e-2", "floor_0.1_floppy_shift_1e-2", "floor_0.1_shift_1e-2", "floor_0.1_shift_3e-3", "floor_0.1_shift_1e-3", "floor_0.1", "floor_0.1_no_warmup", "floor_0.1_warmup_1000", "floor_0.1_warmup_to_force_1e-2"]
for stat in sys.argv[1:]:
    print("\n%s, paired difference from fused_lbfgs (* = more than 2 standard errors)\n" % stat)
    print("| run | " + " | ".join("c = " + c[:5] for c in ["0.000","0.100","0.200","0.300","0.400","0.450","0.470","0.490","0.495"]) + " |")
    print("|---|" + "---|" * 9)
    for run in runs:
        cells = []
        for c in ["0.000","0.100","0.200","0.300","0.400","0.450","0.470","0.490","0.495"]:
            r = t.get((run, c, stat))
            if r is None: cells.append(""); continue
            d, e = float(r["paired_difference"]), float(r["standard_error"])
            cells.append("%+.3f ± %.3f%s" % (d, e, "" if r["consistent_with_zero"] == "true" else " *"))
        print("| `%s` | " % run + " | ".join(cells) + " |")
print("\nagreement over c = 0.1-0.495 (8 concentrations x 12 statistics)\n")
print("| run | statistics more than 2 standard errors from fused_lbfgs | sum of (difference / error)^2 |")
print("|---|---|---|")
for run in runs:
    flagged = total = 0
    chi = 0.0
    for (r_run, c, stat), r in t.items():
        if r_run != run or c.startswith("0.000"):
            continue
        total += 1
        flagged += r["consistent_with_zero"] != "true"
        e = float(r["standard_error"])
        if e > 0:
            chi += (float(r["paired_difference"]) / e) ** 2
    print("| `%s` | %d of %d | %.0f |" % (run, flagged, total, chi))
print("\nmean iterations\n")
print("| run | " + " | ".join(["0", "0.1", "0.2", "0.3", "0.4", "0.45", "0.47", "0.49", "0.495"]) + " |")
print("|---|" + "---|" * 9)
for run in ["fused_lbfgs"] + runs:
    cells = []
    for c in ["0.000","0.100","0.200","0.300","0.400","0.450","0.470","0.490","0.495"]:
        key = ("lbfgs" if run == "fused_lbfgs" else run, c, "H_2")
        r = t.get(key)
        if r is None: cells.append(""); continue
        cells.append(format(int(r["reference_mean_iterations" if run == "fused_lbfgs" else "mean_iterations"]), ","))
    print("| `%s` | " % run + " | ".join(cells) + " |")
print("\nsurface convergence (256 x 192, seed 1; floor, and the default where marked)\n")
print("| c | iterations | max force | H_2 | w_sat | largest surface change to the end |")
print("|---|---|---|---|---|---|")
for c in ["0", "0.3", "0.45", "0.3_default", "0.45_default"]:
    path = D + "surface_convergence_256x192_c%s.csv" % c
    if not os.path.exists(path):
        continue
    for r in csv.DictReader(open(path)):
        print("| %s | %s | %.1e | %.4f | %.4f | %.2g |" % (
            c.replace("_default", " (default)"), format(int(r["iterations"]), ","), float(r["max_force"]),
            float(r["H_2"]), float(r["w_sat"]), float(r["surface_max_difference"])))
path = D + "paired_128x96.csv"
if os.path.exists(path):
    p128 = {(r["run"], r["vacancy_concentration"], r["statistic"]): r for r in csv.DictReader(open(path))}
    cs128 = sorted({k[1] for k in p128})
    print("\n128 x 96 (8 networks per concentration): paired differences from fused_lbfgs, H_2 / w_sat (* = more than 2 standard errors)\n")
    print("| run | " + " | ".join("c = %s" % c[:5] for c in cs128) + " |")
    print("|---|" + "---|" * len(cs128))
    for run in ["floor_0.1_floppy_shift_1e-2", "uniform_shift_1e-2", "floor_0.1"]:
        cells = []
        for c in cs128:
            parts = []
            for stat in ("H_2", "w_sat"):
                r = p128[(run, c, stat)]
                parts.append("%+.3f ± %.3f%s" % (float(r["paired_difference"]), float(r["standard_error"]),
                                                 "" if r["consistent_with_zero"] == "true" else " *"))
            cells.append(" / ".join(parts))
        print("| `%s` | " % run + " | ".join(cells) + " |")
    print("\nmean iterations at 128 x 96\n")
    print("| run | " + " | ".join("c = %s" % c[:5] for c in cs128) + " |")
    print("|---|" + "---|" * len(cs128))
    for run in ["fused_lbfgs", "floor_0.1_floppy_shift_1e-2", "uniform_shift_1e-2", "floor_0.1"]:
        key = lambda c: ("floor_0.1" if run == "fused_lbfgs" else run, c, "H_2")
        field = "reference_mean_iterations" if run == "fused_lbfgs" else "mean_iterations"
        print("| `%s` | " % run + " | ".join(format(int(p128[key(c)][field]), ",") for c in cs128) + " |")
