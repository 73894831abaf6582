"""Experiments from Python: gelnet run, compare, collect and analyze, by the
experiment layer the CLI calls (the same tasks, seeds, resume and files)."""

import os

from . import _gelnet, _options
from ._results import RunReport


def _log_function(log):
    if log is None or log is False:
        return None
    if log is True:
        return print
    if not callable(log):
        raise TypeError("log must be callable (e.g. print), True or None")
    return log


def _out_dir(config, out, suffix=""):
    return os.fspath(out) if out is not None else os.path.join("results", config.name + suffix)


def run(config, out=None, overrides=(), *, overwrite=False, tasks=None, quiet=False,
        log=True):
    """Runs an experiment as `gelnet run CONFIG --out OUT --set ...` does.

    config: a YAML file, YAML text, a dict nested like the YAML, or a
    gelnet.Config; overrides: --set assignments (["relax.threads=1"] or
    {"relax.threads": 1}); out: the output directory (default
    results/<name>). A task whose summary.yaml exists is skipped (resume);
    a different configuration into the same out raises RunSetupError
    unless overwrite=True. tasks: a list of task indices or a selection such
    as "0-3,7" (gelnet run --tasks). quiet: no progress lines (relax.quiet);
    log: where the CLI's lines go (True: print; a callable; None: nowhere).

    A config whose relax.minimizer is a list runs a comparison (as gelnet
    run does; see compare()). Ctrl-C stops the relaxation under way at its
    next iteration and raises KeyboardInterrupt: the tasks before are
    complete, that one is left without its summary.yaml, so that running
    the same call again continues (from its checkpoint with
    relax.checkpoint_seconds).

    Returns a RunReport (its read() gives the run directory as a gelnet.Run).
    """
    cfg = _options.experiment_config("run", config, overrides)
    log = _log_function(log)
    if len(cfg.minimizers) > 1:
        if tasks is not None:
            raise _gelnet.RunSetupError(
                "run: relax.minimizer lists several minimisers (a comparison); select "
                "tasks of a single-minimiser config")
        return compare(cfg, out=out, overwrite=overwrite, log=log)
    if quiet:
        cfg = _gelnet.parse_config(cfg.yaml(), "<config>", ["relax.quiet=true"])
    out = _out_dir(cfg, out)
    selected = []
    if tasks is not None:
        if isinstance(tasks, str):
            selected = _gelnet.parse_task_selection(tasks, cfg.num_tasks)
        else:
            selected = [int(t) for t in tasks]
            for t in selected:
                if not 0 <= t < cfg.num_tasks:
                    raise _gelnet.RunSetupError(
                        f"task {t} does not exist; the experiment has tasks 0.."
                        f"{cfg.num_tasks - 1}")
    if log is not None:
        log(f"gelnet run -> {out} ({cfg.as_dict()['network']['lx']} x "
            f"{cfg.as_dict()['network']['ly']}, {len(cfg.vacancy_concentrations)} "
            f"concentrations, {cfg.num_tasks} networks, minimizer {cfg.minimizers[0]})")
    report = RunReport(_gelnet.run(cfg, out, bool(overwrite), selected, log, 0.1), out)
    if log is not None:
        log(f"done: {report.tasks} tasks ({report.skipped} from earlier runs), "
            f"{report.converged} converged; results in {out}")
    return report


def compare(config, minimizers=None, out=None, overrides=(), *, overwrite=False, log=True):
    """gelnet compare: every minimiser of `minimizers` (default: the
    config's list, else all) on the same networks into OUT/<minimizer>/, and
    OUT/comparison.csv. Returns (rows, table): a dict per (minimiser,
    concentration) and the table gelnet compare prints."""
    cfg = _options.experiment_config("compare", config, overrides)
    if minimizers is None:
        minimizers = cfg.minimizers if len(cfg.minimizers) > 1 else _gelnet.minimizers()
    elif isinstance(minimizers, str):
        minimizers = minimizers.split(",")
    rows, table = _gelnet.compare(cfg, list(minimizers), _out_dir(cfg, out, "_compare"),
                                  bool(overwrite), _log_function(log))
    return rows, table


def collect(out):
    """gelnet collect: runs.csv, the ensembles and the tables of a run
    directory from its finished tasks. Returns a dict: tasks, complete,
    missing, running, corrupt."""
    return _gelnet.collect(os.fspath(out))


def _analysis_overrides(caller, options):
    return _options.assignments(caller, "analysis.", options)


def analyze_run(run_dir, out=None, *, log=True, **options):
    """gelnet analyze RUN_DIR: re-analyses every stored network.h5 with the
    run's analysis options and `options` (the analysis: keys) on top, into
    `out` (default run_dir itself). Returns the number of networks
    analysed."""
    overrides = _analysis_overrides("analyze_run", options)
    _options.parse("analyze_run", overrides)
    return _gelnet.analyze_run(os.fspath(run_dir), "" if out is None else os.fspath(out),
                               overrides, _log_function(log))


def analyze_image_file(path, out, pixel_size=None, channel=-1, **options):
    """gelnet analyze IMAGE --out OUT: reads the image (.gwy, .npy, text),
    analyses it and writes width.csv ... image.yaml into `out`. Returns
    (ImageFile, ImageAnalysis)."""
    overrides = _analysis_overrides("analyze_image_file", options)
    _options.parse("analyze_image_file", overrides)
    path = os.fspath(path)
    with open(path, "rb"):
        pass
    return _gelnet.analyze_image_file(path, os.fspath(out), overrides, pixel_size,
                                      int(channel))


def analyze_profile_file(path, out, **options):
    """gelnet analyze PROFILE.csv --out OUT: a profile with columns x, h,
    analysed and written as surface.csv ... crossover.csv. Returns the
    ProfileAnalysis."""
    overrides = _analysis_overrides("analyze_profile_file", options)
    _options.parse("analyze_profile_file", overrides)
    path = os.fspath(path)
    with open(path, "rb"):
        pass
    return _gelnet.analyze_profile_file(path, os.fspath(out), overrides)
