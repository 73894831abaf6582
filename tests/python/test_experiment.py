"""gelnet.run: the CLI's experiment from Python: the same files bit for bit,
resume, refusal of another configuration, Ctrl-C leaving the task
unfinished."""

import os
import signal
import subprocess
import sys

import pytest

import gelnet
from conftest import REGRESSION, REGRESSION_SET, SOURCE_DIR, cli


def _compare_runs(before, after):
    result = subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "scripts", "compare_runs.py"),
                             before, after], capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr
    return result.stdout


def test_run_writes_what_gelnet_run_writes(cli_run, python_run):
    # Every file, network.h5 and the tables included, bit for bit (times,
    # the commit and the time-sampled trace aside: scripts/compare_runs.py).
    output = _compare_runs(cli_run, python_run)
    assert "0 differences" in output


def test_run_from_a_dict_and_resume(tmp_path, cli_run):
    out = str(tmp_path / "dict")
    config = {"name": "regression", "seed": 2002,
              "network": {"lx": 32, "ly": 24, "vacancy_concentrations": [0.0, 0.3],
                          "realizations": 2},
              "relax": {"force_tolerance": 1e-6, "threads": 1, "quiet": True,
                        "minimizer": "lbfgs"},
              "output": {"network": True}}
    lines = []
    report = gelnet.run(config, out, log=lines.append)
    assert (report.tasks, report.skipped, report.converged) == (4, 0, 4)
    assert [s.realization for s in report.results] == [0, 1, 0, 1]
    assert any("[4/4] c=0.300 r=001" in line for line in lines)
    _compare_runs(cli_run, out)
    # Again: every task is done, nothing is recomputed.
    again = gelnet.run(config, out, log=None)
    assert (again.tasks, again.skipped) == (4, 4)
    assert [s.energy for s in again.results] == [s.energy for s in report.results]
    # Another configuration into the same directory is refused.
    with pytest.raises(gelnet.RunSetupError, match="different configuration"):
        gelnet.run(config, out, {"relax.minimizer": "fire"}, log=None)
    assert isinstance(report.read(), gelnet.Run)


def test_selected_tasks_and_collect(tmp_path):
    out = str(tmp_path / "tasks")
    report = gelnet.run(REGRESSION, out, REGRESSION_SET, tasks="1,3", log=None)
    assert report.tasks == 2
    run = gelnet.read_run(out)
    assert [t.state for t in run.tasks] == ["pending", "done", "pending", "done"]
    assert run.hurst_table is None  # left to collect, as gelnet run --tasks does
    collected = gelnet.collect(out)
    assert (collected["tasks"], collected["complete"]) == (4, 2)
    assert [t["index"] for t in collected["missing"]] == [0, 2]
    assert gelnet.read_run(out).hurst_table.shape == (2,)
    with pytest.raises(gelnet.RunSetupError, match="does not exist"):
        gelnet.run(REGRESSION, out, REGRESSION_SET, tasks=[7], log=None)


def test_ctrl_c_leaves_the_task_unfinished_and_a_rerun_completes_it(tmp_path):
    out = str(tmp_path / "interrupted")
    config = {"name": "long", "network": {"lx": 64, "ly": 48},
              "relax": {"minimizer": "steepest_descent", "threads": 1, "quiet": True,
                        "max_iterations": 4000},
              "analysis": {"enabled": False}}

    # Ctrl-C once the task's network is built (its log line), that is while
    # it relaxes: SIGINT to this process.
    def log(line):
        if "nodes discarded" in line:
            os.kill(os.getpid(), signal.SIGINT)

    with pytest.raises(KeyboardInterrupt):
        gelnet.run(config, out, log=log)
    task = os.path.join(out, "c0.000", "r000")
    assert os.path.isdir(task) and not os.path.exists(os.path.join(task, "summary.yaml"))
    assert gelnet.read_run(out).tasks[0].state == "pending"
    report = gelnet.run(config, out, log=None)
    assert (report.tasks, report.skipped) == (1, 0)
    assert report.results[0].termination == "max_iterations"
    assert report.results[0].iterations == 4000


def test_comparison_and_reanalysis(tmp_path, cli_run):
    out = str(tmp_path / "compare")
    rows, table = gelnet.compare(os.path.join(os.path.dirname(__file__), "small.yaml"),
                                 ["lbfgs", "fire"], out, log=None)
    assert [r["minimizer"] for r in rows] == ["lbfgs", "fire"]
    assert all(r["converged"] == 1 for r in rows)
    assert "lbfgs" in table and os.path.exists(os.path.join(out, "comparison.csv"))
    reanalysed = str(tmp_path / "reanalysed")
    assert gelnet.analyze_run(cli_run, reanalysed, remove_jumps_threshold=0.05, log=None) == 4
    cli_out = str(tmp_path / "cli_reanalysed")
    cli("analyze", cli_run, "--out", cli_out, "--set", "analysis.remove_jumps_threshold=0.05")
    with open(os.path.join(reanalysed, "hurst_table.csv")) as a, \
            open(os.path.join(cli_out, "hurst_table.csv")) as b:
        assert a.read() == b.read()
