#!/usr/bin/python3
"""The cost of relaxing from Python: gelnet.relax against gelnet run on the
same network (docs/python.md, "Overhead").

    PYTHONPATH=build/python /usr/bin/python3 benchmarks/studies/python_overhead.py \
        [--lx 256 --ly 192 --c 0 --minimizer preconditioned_lbfgs --threads 1 --repeats 5]

Each repeat runs, in alternating order, `gelnet run` on a one-task config
(analysis and network.h5 off) and gelnet.relax on the same network (the
same seed, so the same iterations bit for bit), and records

  cli      summary.yaml's wall_seconds: Relax() alone, inside the CLI;
  python   the wall time of the gelnet.relax call, as the caller sees it
           (option parsing, the network's arrays, the GIL, the progress
           poll every 0.1 s, the result's conversion), in a fresh
           interpreter per repeat as the CLI is a fresh process
           (--same-process: all in this one);
  inside   the Python summary's wall_seconds (Relax() alone, inside
           Python).

It prints one row per repeat and the medians, and python/cli - 1 (the
overhead the issue bounds by 2%). With --progress a callback is passed too
(a progress bar's cost).
"""

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

import yaml

import gelnet


def relax_once(args, summary_path=None):
    net = gelnet.Network(lx=args.lx, ly=args.ly, vacancy_concentration=args.c, seed=args.seed)
    progress = (lambda p: None) if args.progress else None
    start = time.perf_counter()
    u, summary = gelnet.relax(net, args.minimizer, threads=args.threads, progress=progress)
    seconds = time.perf_counter() - start
    if summary_path is not None:
        summary.write(summary_path)
    return seconds, summary


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--lx", type=int, default=256)
    parser.add_argument("--ly", type=int, default=192)
    parser.add_argument("--c", type=float, default=0.0)
    parser.add_argument("--seed", type=int, default=12345)
    parser.add_argument("--minimizer", default="preconditioned_lbfgs")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--progress", action="store_true")
    parser.add_argument("--gelnet", default=os.environ.get("GELNET", "build/gelnet"))
    parser.add_argument("--same-process", action="store_true",
                        help="relax every repeat in this process (heap warm after the first)")
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        path = tempfile.mktemp(prefix="gelnet_overhead_", suffix=".yaml")
        seconds, _ = relax_once(args, path)
        print(seconds, path)
        return 0

    config = {"name": "overhead", "seed": args.seed,
              "network": {"lx": args.lx, "ly": args.ly, "vacancy_concentrations": [args.c]},
              "relax": {"minimizer": args.minimizer, "threads": args.threads, "quiet": True},
              "analysis": {"enabled": False}, "output": {"network": False}}
    work = tempfile.mkdtemp(prefix="gelnet_overhead_")
    config_path = os.path.join(work, "config.yaml")
    with open(config_path, "w") as f:
        yaml.safe_dump(config, f)

    def run_cli(i):
        out = os.path.join(work, f"cli{i}")
        subprocess.run([args.gelnet, "run", config_path, "--out", out, "-q"], check=True,
                       stdout=subprocess.DEVNULL)
        summary = gelnet.read_summary(os.path.join(out, f"c{args.c:.3f}", "r000", "summary.yaml"))
        return summary

    def run_python():
        if args.same_process:
            return relax_once(args)
        # A fresh interpreter per repeat, as the CLI is a fresh process: a
        # process that has relaxed before re-uses its heap's pages, which
        # makes a second relaxation in it faster than any first one.
        out = subprocess.run([sys.executable, __file__, "--worker", *sys.argv[1:]], check=True,
                             capture_output=True, text=True).stdout.split()
        return float(out[0]), gelnet.read_summary(out[1])

    rows = []
    print(f"{args.lx} x {args.ly}, c = {args.c}, {args.minimizer}, {args.threads} thread(s)"
          f"{', progress callback' if args.progress else ''}")
    print(f"{'repeat':>6} {'cli s':>9} {'python s':>9} {'inside s':>9} {'iterations':>10}")
    for i in range(args.repeats):
        order = (0, 1) if i % 2 == 0 else (1, 0)
        for which in order:
            if which == 0:
                cli = run_cli(i)
            else:
                python_seconds, inside = run_python()
        assert inside.iterations == cli.iterations and inside.energy == cli.energy, \
            "not the same relaxation"
        rows.append((cli.wall_seconds, python_seconds, inside.wall_seconds))
        print(f"{i:>6} {cli.wall_seconds:9.3f} {python_seconds:9.3f} {inside.wall_seconds:9.3f} "
              f"{cli.iterations:>10}")
    cli_median = statistics.median(r[0] for r in rows)
    python_median = statistics.median(r[1] for r in rows)
    inside_median = statistics.median(r[2] for r in rows)
    print(f"{'median':>6} {cli_median:9.3f} {python_median:9.3f} {inside_median:9.3f}")
    print(f"python / cli - 1 = {100 * (python_median / cli_median - 1):+.2f}% "
          f"(python call / Relax() inside Python - 1 = "
          f"{100 * (python_median / inside_median - 1):+.2f}%)")


if __name__ == "__main__":
    sys.exit(main())
