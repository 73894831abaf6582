#!/usr/bin/python3
"""Compares two gelnet output trees bit for bit, ignoring what must differ.

    /usr/bin/python3 scripts/compare_runs.py BEFORE_DIR AFTER_DIR

For checking that a change of code that should not change results (a
restructuring, a faster kernel) leaves them bit-identical: run the same
configs with both binaries on one thread into BEFORE_DIR and AFTER_DIR and
compare. Every file of BEFORE_DIR must exist in AFTER_DIR with the same
content, except
  - in YAML files (read with PyYAML, every scalar kept as the text written),
    the keys holding times or the commit (`*_seconds`, `gelnet_commit`,
    `date`, `command`, at any depth) and times inside summary.yaml's
    termination_message ("0.42 s");
  - summary.yaml's `checksum` (of the text, times included) and
    `checkpoints.written` (checkpoints are written by the wall clock), and
    its `preconditioner` map if BEFORE_DIR predates it;
  - trace.csv, whose points are sampled by elapsed time as well as by
    iteration (reported, not counted);
  - runs.csv and comparison.csv, whose columns hold wall times: they are
    compared without those columns (and ms_per_iteration);
  - *.log files and the .lock files (who held a lock, and when).
network.h5 datasets are compared exactly, every other file byte for byte. Exit status 1 on any difference.
"""
import csv
import os
import re
import sys

import h5py
import numpy as np
import yaml

TIMING = re.compile(r"gelnet_commit|[a-z_]*seconds|date|command")
SECONDS = re.compile(r"[0-9.]+ s\b")


def h5_differences(a, b):
    differences = []

    def walk(x, y, path):
        for key in x:
            if isinstance(x[key], h5py.Group):
                walk(x[key], y[key], path + "/" + key)
            elif key not in y or not np.array_equal(x[key][()], y[key][()]):
                differences.append(path + "/" + key)
        for key in x.attrs:
            if key not in y.attrs or not np.array_equal(x.attrs[key], y.attrs[key]):
                differences.append(path + "@" + key)

    with h5py.File(a, "r") as x, h5py.File(b, "r") as y:
        walk(x, y, "")
    return differences


def csv_without_times(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    keep = [i for i, name in enumerate(rows[0]) if "second" not in name and "per_iteration" not in name]
    return [[row[i] for i in keep if i < len(row)] for row in rows]


def without_times(node):
    """A YAML document without the keys that hold times (TIMING), at any depth."""
    if isinstance(node, dict):
        return {key: without_times(value) for key, value in node.items()
                if not TIMING.fullmatch(str(key))}
    if isinstance(node, list):
        return [without_times(value) for value in node]
    return node


def yaml_entries(path, name):
    """The YAML file's document for comparison: every scalar as its text
    (yaml.BaseLoader), without times; for summary.yaml also without the
    checksum, the count of checkpoints written and times in the message."""
    try:
        with open(path) as f:
            document = yaml.load(f, Loader=yaml.BaseLoader)
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f"{path}:{mark.line + 1}" if mark is not None else path
        sys.exit(f"compare_runs.py: {where}: not valid YAML: {getattr(error, 'problem', None) or error}")
    document = without_times(document)
    if name == "summary.yaml" and isinstance(document, dict):
        document.pop("checksum", None)
        if isinstance(document.get("checkpoints"), dict):
            document["checkpoints"].pop("written", None)
        if isinstance(document.get("termination_message"), str):
            document["termination_message"] = SECONDS.sub("", document["termination_message"])
    return document


def first_difference(x, y, path=""):
    """The dotted key of the first difference of two documents, and the two values."""
    if isinstance(x, dict) and isinstance(y, dict):
        for key in list(x) + [k for k in y if k not in x]:
            if key not in x or key not in y:
                return f"{path}{key}", x.get(key, "(absent)"), y.get(key, "(absent)")
            found = first_difference(x[key], y[key], f"{path}{key}.")
            if found:
                return found
        return None
    if isinstance(x, list) and isinstance(y, list) and len(x) == len(y):
        for i, (a, b) in enumerate(zip(x, y)):
            found = first_difference(a, b, f"{path}{i}.")
            if found:
                return found
        return None
    return None if x == y else (path.rstrip("."), x, y)


def main():
    before, after = sys.argv[1], sys.argv[2]
    files = differences = 0
    for root, _, names in os.walk(before):
        for name in sorted(names):
            a = os.path.join(root, name)
            b = os.path.join(after, os.path.relpath(a, before))
            if name.endswith(".log") or name == ".lock":
                continue
            files += 1
            if not os.path.exists(b):
                print("missing", b)
                differences += 1
            elif name.endswith(".h5"):
                for dataset in h5_differences(a, b):
                    print("differs", a, dataset)
                    differences += 1
            elif name == "trace.csv":
                if csv_without_times(a) != csv_without_times(b):
                    print("trace differs (time-sampled, not counted)", a)
            elif name in ("runs.csv", "comparison.csv"):
                if csv_without_times(a) != csv_without_times(b):
                    print("differs", a)
                    differences += 1
            elif name.endswith((".yaml", ".yml")):
                ya, yb = yaml_entries(a, name), yaml_entries(b, name)
                if name == "summary.yaml" and isinstance(ya, dict) and isinstance(yb, dict) \
                        and "preconditioner" not in ya:
                    yb.pop("preconditioner", None)
                found = first_difference(ya, yb)
                if found:
                    print("differs", a)
                    differences += 1
                    key, x, y = found
                    print(f"    {key}: {str(x)[:150]}\n  > {key}: {str(y)[:150]}")
            else:
                with open(a, "rb") as fa, open(b, "rb") as fb:
                    if fa.read() != fb.read():
                        print("differs", a)
                        differences += 1
    print(f"{files} files, {differences} differences")
    return 1 if differences else 0


if __name__ == "__main__":
    sys.exit(main())
