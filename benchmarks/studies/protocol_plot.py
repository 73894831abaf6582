#!/usr/bin/python3
"""Where relaxation protocols end at one vacancy concentration, as a picture.

    /usr/bin/python3 benchmarks/studies/protocol_plot.py [--c 0.400] [--out PNG]

Reads data/relax_vacancies/paired_64x48_protocols.csv and paired_64x48.csv,
and data/reproduction/protocol/64x48/protocol_table.csv (paired differences from plain L-BFGS, `fused_lbfgs`, stopped at max force
1e-6, on the same 16 networks of 64 x 48; docs/notes/2026-12-17-protocols-and-the-references-drift.md) and
draws, for H_0.5, H_2 and w_sat, the reference's own path (the same runs
stopped at max force 1e-3 ... 1e-7) against the stopping force, with the end
points of the other protocols beside it. Error bars are one standard error of
the paired mean.
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data",
                    "relax_vacancies")

# (label, file, run) of the protocols drawn beside the reference's path.
PROTOCOLS = [
    ("lbfgs (other rounding)", "paired_64x48.csv", "lbfgs"),
    ("L-BFGS rank 10", "paired_64x48.csv", "fused_lbfgs_rank10"),
    ("Liu-Nocedal L-BFGS (the paper's), converged",
     os.path.join("..", "reproduction", "protocol", "64x48", "protocol_table.csv"),
     "paper_converged"),
    ("default (floppy shift 1e-2)", "paired_64x48.csv", "floor_0.1_floppy_shift_1e-2"),
    ("floppy shift 1e-1", "paired_64x48_protocols.csv", "floppy_shift_1e-1"),
    ("floppy shift after warm-up to 1e-3", "paired_64x48_protocols.csv",
     "floppy_warmup_to_force_1e-3"),
    ("floppy shift after warm-up to 1e-4", "paired_64x48_protocols.csv",
     "floppy_warmup_to_force_1e-4"),
    ("overdamped dynamics (gradient_flow)", "paired_64x48_protocols.csv",
     "gradient_flow"),
    ("floor alone", "paired_64x48.csv", "floor_0.1"),
]
LADDER = [(1e-3, "fused_lbfgs_force_1e-3"), (1e-4, "fused_lbfgs_force_1e-4"),
          (1e-5, "fused_lbfgs_force_1e-5"), (1e-6, None),
          (1e-7, "fused_lbfgs_force_1e-7")]
STATISTICS = [("H_0.5", "H_0.5 at L = 2^-3.5"), ("H_2", "H_2 at L = 2^-3.5"),
              ("w_sat", "w_sat")]


def read(name, concentration):
    """{(run, statistic): (difference, error)} against fused_lbfgs."""
    table = {}
    with open(os.path.join(DATA, name)) as f:
        for row in csv.DictReader(f):
            if row.get("reference", "fused_lbfgs") != "fused_lbfgs":
                continue
            if abs(float(row["vacancy_concentration"]) - concentration) > 1e-9:
                continue
            if "paper_converged_minus_reference" in row:
                if not row["paper_converged_minus_reference"]:
                    continue
                # protocol_table.csv: one row per statistic, a column pair
                # per protocol.
                table[("paper_converged", row["statistic"])] = (
                    float(row["paper_converged_minus_reference"]),
                    float(row["paper_converged_minus_reference_error"]))
                continue
            table[(row["run"], row["statistic"])] = (
                float(row["paired_difference"]), float(row["standard_error"]))
    return table


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--c", type=float, default=0.4)
    parser.add_argument("--out", default=os.path.join(DATA, "protocols_c0.4.png"))
    args = parser.parse_args()
    tables = {name: read(name, args.c) for name in {p[1] for p in PROTOCOLS}}
    ladder_table = tables["paired_64x48_protocols.csv"]
    figure, axes = plt.subplots(1, 3, figsize=(14, 4.8))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for axis, (statistic, title) in zip(axes, STATISTICS):
        forces, values, errors = [], [], []
        for force, run in LADDER:
            value, error = (0.0, 0.0) if run is None else ladder_table.get(
                (run, statistic), (float("nan"), 0.0))
            forces.append(force)
            values.append(value)
            errors.append(error)
        axis.errorbar(forces, values, yerr=errors, color="black", marker="o",
                      label="plain L-BFGS stopped at this max force")
        # The other protocols all stop at max force 1e-6: drawn at 1e-6,
        # spread sideways so that their error bars stay apart.
        for index, (label, name, run) in enumerate(PROTOCOLS):
            if (run, statistic) not in tables[name]:
                continue
            value, error = tables[name][(run, statistic)]
            offset = 10 ** (0.12 * (index - (len(PROTOCOLS) - 1) / 2))
            axis.errorbar([1e-6 * offset], [value], yerr=[error], marker="s",
                          linestyle="none", color=colours[index % len(colours)],
                          label=label)
        axis.axhline(0.0, color="grey", linewidth=0.8)
        axis.set_xscale("log")
        axis.invert_xaxis()
        axis.set_xlabel("max force at which the run stopped")
        axis.set_title(title)
        axis.set_ylabel("difference from plain L-BFGS at max force 1e-6")
    axes[2].set_yscale("symlog", linthresh=0.1)
    handles, labels = axes[0].get_legend_handles_labels()
    figure.legend(handles, labels, loc="lower center", ncol=4, fontsize=8)
    figure.suptitle(f"64 x 48, c = {args.c:g}: where relaxation protocols end "
                    "(16 paired networks, 1 standard error)")
    figure.tight_layout(rect=(0, 0.12, 1, 0.95))
    figure.savefig(args.out, dpi=110)
    print(args.out)


if __name__ == "__main__":
    main()
