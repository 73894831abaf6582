"""The small result objects of gelnet: a relaxation's Summary (the fields of
summary.yaml), RelaxResult, RunReport, and a run directory read back (Run,
Task)."""

import os

import numpy as np

from . import _gelnet


class Summary:
    """What one relaxation did: the fields of summary.yaml (docs/outputs.md).

    Every field is an attribute (summary.energy, summary.termination,
    summary.timing["evaluation_seconds"]); as_dict() gives them all, in
    summary.yaml's order, and yaml() the text gelnet run writes (with its
    checksum). trace is trace.csv as a structured array (iteration, seconds,
    energy, max_force).
    """

    __slots__ = ("_fields", "_yaml", "trace")

    def __init__(self, fields, yaml_text, trace):
        self._fields = dict(fields)
        self._yaml = yaml_text
        self.trace = trace

    def __getattr__(self, name):
        try:
            return self._fields[name]
        except KeyError:
            raise AttributeError(f"Summary has no field '{name}' "
                                 f"(fields: {', '.join(self._fields)})") from None

    def __getitem__(self, name):
        return self._fields[name]

    def __contains__(self, name):
        return name in self._fields

    def __dir__(self):
        return list(self._fields) + ["as_dict", "yaml", "write", "trace", "interrupted"]

    def keys(self):
        return self._fields.keys()

    def as_dict(self):
        """Every field of summary.yaml (nested maps as dicts), a copy."""
        return {k: (dict(v) if isinstance(v, dict) else v) for k, v in self._fields.items()}

    def yaml(self):
        """The summary.yaml text of this result, as gelnet run writes it."""
        return self._yaml

    def write(self, path):
        """Writes yaml() to `path`."""
        with open(path, "w", encoding="utf-8") as f:
            f.write(self._yaml)

    @property
    def interrupted(self):
        """True if the relaxation was stopped on request (Ctrl-C)."""
        return self._fields.get("termination") == "interrupted"

    def __repr__(self):
        f = self._fields
        state = "converged" if f.get("converged") else f.get("termination")
        return (f"<gelnet.Summary {f.get('minimizer')}: {state} after {f.get('iterations')} "
                f"iterations, E {f.get('initial_energy'):.12g} -> {f.get('energy'):.12g}, "
                f"max force {f.get('max_force'):.3e}, {f.get('wall_seconds'):.2f} s>")


class RelaxResult(tuple):
    """(displacement, summary) of gelnet.relax, also as .displacement (N x
    2, x and y of every node) and .summary (a Summary)."""

    __slots__ = ()

    def __new__(cls, displacement, summary):
        return super().__new__(cls, (displacement, summary))

    @property
    def displacement(self):
        return self[0]

    @property
    def summary(self):
        return self[1]


class RunReport:
    """What gelnet.run did: tasks (selected), skipped (done earlier), busy
    (run by another process), converged, results (a Summary per task, in
    task order), out (the output directory); read() reads it back as a
    Run."""

    def __init__(self, report, out):
        self.tasks = report["tasks"]
        self.skipped = report["skipped"]
        self.busy = report["busy"]
        self.converged = report["converged"]
        self.results = report["results"]
        self.out = out

    def read(self):
        return read_run(self.out)

    def __repr__(self):
        return (f"<gelnet.RunReport {self.out}: {self.tasks} tasks, {self.skipped} done "
                f"earlier, {self.busy} busy, {self.converged} converged>")


def _table(path):
    return _gelnet.read_csv(path) if os.path.exists(path) else None


class Task:
    """One (concentration, realisation) task of a run directory.

    index, vacancy_concentration, realization, seed, directory (absolute),
    state ('done', 'running', 'pending'); summary (its summary.yaml, None
    until done); network() -> (Network, displacement) from network.h5;
    analysis() -> NetworkAnalysis from the task's CSVs; table(name) -> one
    of its CSVs ('width', 'hurst', 'trace', ...) as a structured array.
    """

    def __init__(self, row, out):
        self.index = row["index"]
        self.vacancy_concentration = row["vacancy_concentration"]
        self.realization = row["realization"]
        self.seed = row["seed"]
        self.directory = os.path.join(out, row["directory"])
        self.state = row["state"]
        self._summary = None

    @property
    def summary(self):
        path = os.path.join(self.directory, "summary.yaml")
        if self._summary is None and os.path.exists(path):
            self._summary = _gelnet.read_summary(path)
        return self._summary

    def network(self):
        """(Network, displacement (N, 2)) read from the task's network.h5."""
        return _gelnet.read_network(os.path.join(self.directory, "network.h5"))

    def analysis(self, has_surface=None):
        """The task's analysis files read back (width, correlations, bulk,
        profile, surface), as gelnet collect reads them."""
        if has_surface is None:
            has_surface = os.path.exists(os.path.join(self.directory, "width.csv"))
        return _gelnet.read_network_analysis(self.directory, has_surface)

    def table(self, name):
        """OUT/cC/rRRR/NAME.csv as a structured array (None if absent)."""
        return _table(os.path.join(self.directory, name + ".csv"))

    def __repr__(self):
        return (f"<gelnet.Task {self.index}: c = {self.vacancy_concentration:.3f}, "
                f"r = {self.realization}, {self.state}>")


class Run:
    """A gelnet run directory read back (gelnet.read_run).

    out, config (gelnet.Config of OUT/config.yaml; config.as_dict() for the
    values), tasks (every task of the configuration, with its state), runs
    (runs.csv as a structured array), hurst_table, saturation, crossover
    (the top-level tables; None if absent), ensemble(c, name) (a
    concentration's ensemble/NAME.csv), summaries() (the Summary of every
    finished task).
    """

    def __init__(self, out):
        self.out = os.path.abspath(out)
        config_path = os.path.join(self.out, "config.yaml")
        if not os.path.isdir(self.out):
            raise FileNotFoundError(2, "no such run directory", out)
        if not os.path.exists(config_path):
            raise _gelnet.InputFileError(f"{out}: not a gelnet run directory (no config.yaml)")
        self.config = _gelnet.load_config(config_path, [])
        self.tasks = [Task(row, self.out) for row in _gelnet.task_states(self.config, self.out)]
        runs = os.path.join(self.out, "runs.csv")
        self.runs = (np.genfromtxt(runs, delimiter=",", names=True, dtype=None,
                                   encoding="utf-8")
                     if os.path.exists(runs) else None)
        if self.runs is not None and self.runs.ndim == 0:
            self.runs = self.runs.reshape(1)
        self.hurst_table = _table(os.path.join(self.out, "hurst_table.csv"))
        self.saturation = _table(os.path.join(self.out, "saturation.csv"))
        self.crossover = _table(os.path.join(self.out, "crossover.csv"))

    def ensemble(self, vacancy_concentration, name):
        """OUT/cC/ensemble/NAME.csv (width, correlation, hurst, bulk,
        profile) of a concentration, as a structured array."""
        directory = f"c{vacancy_concentration:.3f}"
        return _table(os.path.join(self.out, directory, "ensemble", name + ".csv"))

    def summaries(self):
        return [t.summary for t in self.tasks if t.state == "done"]

    def __repr__(self):
        done = sum(t.state == "done" for t in self.tasks)
        return f"<gelnet.Run {self.out}: {done} of {len(self.tasks)} tasks done>"


def read_run(out):
    """Reads a run directory (gelnet run's OUT) into a gelnet.Run."""
    return Run(os.fspath(out))
