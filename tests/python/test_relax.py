"""gelnet.relax: every minimiser bit for bit as gelnet run, the summary's
fields, progress, Ctrl-C as a clean stop, the GIL released."""

import os
import signal
import threading
import time

import h5py
import numpy as np
import pytest
import yaml

import gelnet
from conftest import cli

# A small network with vacancies: every minimiser converges on it in well
# under a second.
SMALL = dict(lx=16, ly=12, vacancy_concentration=0.1, seed=12)


def _summary_keys(d, prefix=""):
    keys = set()
    for k, v in d.items():
        keys.add(prefix + k)
        if isinstance(v, dict):
            keys |= _summary_keys(v, prefix + k + ".")
    return keys


# Fields that differ between two runs of the same relaxation: the times and
# the commit (as scripts/compare_runs.py ignores them).
def _comparable(d):
    out = {}
    for k, v in d.items():
        if k.endswith("seconds") or k in ("gelnet_commit", "termination_message"):
            continue
        out[k] = _comparable(v) if isinstance(v, dict) else v
    return out


@pytest.mark.parametrize("minimizer", gelnet.minimizers())
def test_every_minimizer_bit_for_bit_as_the_cli(minimizer, tmp_path):
    out = str(tmp_path / "cli")
    cli("run", "--out", out, "-q", os.path.join(os.path.dirname(__file__), "small.yaml"),
        "--set", f"relax.minimizer={minimizer}")
    task = os.path.join(out, "c0.100", "r000")
    net = gelnet.Network(**SMALL)
    u, summary = gelnet.relax(net, minimizer, threads=1)
    with h5py.File(os.path.join(task, "network.h5"), "r") as f:
        np.testing.assert_array_equal(u, f["/nodes/displacement"][()])
        np.testing.assert_array_equal(f["/springs/rest_length"][()], net.rest_length)
    stored = gelnet.read_summary(os.path.join(task, "summary.yaml"))
    assert summary.energy == stored.energy
    assert summary.initial_energy == stored.initial_energy
    assert summary.max_force == stored.max_force
    assert _comparable(summary.as_dict()) == _comparable(stored.as_dict())
    # The same fields as the summary.yaml the CLI wrote.
    with open(os.path.join(task, "summary.yaml")) as f:
        written = yaml.safe_load(f)
    written.pop("checksum")
    assert _summary_keys(summary.as_dict()) == _summary_keys(written)
    # yaml() is that file but for the times and the commit.
    reread = yaml.safe_load(summary.yaml())
    reread.pop("checksum")
    assert _comparable(reread) == _comparable(written)
    # The energy of the returned displacements is the summary's.
    assert net.energy(u) == summary.energy
    assert summary.converged and summary.termination == "force_tolerance"
    assert summary.minimizer == minimizer
    assert summary.trace.dtype.names == ("iteration", "seconds", "energy", "max_force")
    assert summary.trace["iteration"][-1] == summary.iterations


def test_relax_options_reach_the_minimiser():
    net = gelnet.Network(**SMALL)
    u, summary = gelnet.relax(net, "fire", max_iterations=7, threads=1)
    assert summary.termination == "max_iterations" and summary.iterations == 7
    assert not summary.converged
    _, tight = gelnet.relax(net, "lbfgs", force_tolerance=1e-7, threads=1)
    assert tight.max_force < 1e-7 and tight.force_tolerance == 1e-7
    # A start: relaxing from a relaxed state takes (almost) nothing.
    u0, first = gelnet.relax(net, "lbfgs", threads=1)
    _, again = gelnet.relax(net, "lbfgs", displacement=u0, threads=1)
    assert again.iterations <= 2 and again.initial_energy == first.energy


def test_progress_callback_sees_the_iterations_and_the_end():
    net = gelnet.Network(lx=32, ly=24, seed=4)
    seen = []
    u, summary = gelnet.relax(net, "lbfgs", threads=1, progress=seen.append,
                              progress_interval=0)
    assert len(seen) >= 2
    assert all(isinstance(p, gelnet.RelaxProgress) for p in seen)
    assert seen[0].iteration == 0 and not seen[0].final
    assert seen[-1].final and seen[-1].iteration == summary.iterations
    assert seen[-1].energy == summary.energy and seen[-1].fraction == 1.0
    iterations = [p.iteration for p in seen]
    assert iterations == sorted(iterations)
    fractions = [p.fraction for p in seen]
    assert all(0.0 <= f <= 1.0 for f in fractions)
    assert fractions == sorted(fractions)  # a progress bar never goes back
    # With an interval, far fewer calls than iterations.
    few = []
    gelnet.relax(net, "lbfgs", threads=1, progress=few.append, progress_interval=10)
    assert len(few) == 2  # the first iteration and the end


def test_progress_returning_true_stops_as_interrupted():
    net = gelnet.Network(lx=32, ly=24, seed=4)
    u, summary = gelnet.relax(net, "lbfgs", threads=1, progress_interval=0,
                              progress=lambda p: p.iteration >= 20)
    assert summary.interrupted and summary.termination == "interrupted"
    assert not summary.converged
    assert 20 <= summary.iterations <= 21
    assert net.energy(u) == summary.energy < summary.initial_energy


def _long_relaxation():
    # Steepest descent on 96 x 72 needs far more than the time the tests
    # allow it: only an interruption ends it early.
    return gelnet.Network(lx=96, ly=72, vacancy_concentration=0.1, seed=8)


def test_keyboard_interrupt_from_the_callback_stops_cleanly():
    net = _long_relaxation()

    def interrupt(progress):
        if progress.iteration >= 30:
            raise KeyboardInterrupt

    u, summary = gelnet.relax(net, "steepest_descent", threads=1, progress=interrupt,
                              progress_interval=0, max_wall_seconds=60)
    # (Not stopped by max_wall_seconds or convergence: by the interrupt.)
    assert summary.interrupted and not summary.converged
    assert 30 <= summary.iterations <= 31
    assert "stopped on request" in summary.termination_message
    assert np.isfinite(u).all()
    assert net.energy(u) == summary.energy < summary.initial_energy
    assert (u[net.fixed] == 0).all()


def test_sigint_to_the_process_stops_the_relaxation_cleanly():
    # Ctrl-C: SIGINT to this process while relax runs with the GIL released
    # in the main thread. Python's handler raises KeyboardInterrupt at the
    # next poll; relax returns the state so far instead of raising.
    net = _long_relaxation()
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    try:
        u, summary = gelnet.relax(net, "steepest_descent", threads=1,
                                  max_wall_seconds=60)
    finally:
        timer.cancel()
    # Otherwise it would have ended at max_wall_seconds.
    assert summary.termination == "interrupted", summary
    assert summary.wall_seconds < 60
    assert np.isfinite(u).all()
    assert net.energy(u) == summary.energy < summary.initial_energy


def test_other_exceptions_of_the_callback_are_raised():
    net = gelnet.Network(lx=32, ly=24, seed=4)

    def broken(progress):
        raise ZeroDivisionError("from the callback")

    with pytest.raises(ZeroDivisionError, match="from the callback"):
        gelnet.relax(net, "lbfgs", threads=1, progress=broken)
    with pytest.raises(TypeError, match="progress must be callable"):
        gelnet.relax(net, "lbfgs", progress=3)


def test_log_gets_the_cli_progress_lines():
    net = gelnet.Network(lx=32, ly=24, seed=4)
    lines = []
    gelnet.relax(net, "lbfgs", threads=1, log=lines.append)
    assert lines and "iter" in lines[0] and "max force" in lines[0]


def _count_while(work):
    """Iterations of a Python loop in another thread while `work()` runs."""
    stop = threading.Event()
    count = [0]

    def spin():
        while not stop.is_set():
            count[0] += 1

    thread = threading.Thread(target=spin)
    thread.start()
    try:
        start = time.monotonic()
        result = work()
        elapsed = time.monotonic() - start
    finally:
        stop.set()
        thread.join()
    return count[0], elapsed, result


def test_relax_releases_the_gil():
    net = _long_relaxation()
    # The spinning thread's rate when nothing holds the GIL from it.
    idle, idle_seconds, _ = _count_while(lambda: time.sleep(0.3))
    count, seconds, (u, summary) = _count_while(
        lambda: gelnet.relax(net, "steepest_descent", threads=1, max_wall_seconds=1.0,
                             progress=lambda p: None))
    assert summary.termination == "max_wall_seconds"
    assert seconds >= 0.9
    # Held, the other thread would get nothing in 1 s; released, it runs at
    # a good part of its idle rate (the machine may be busy: a tenth).
    assert count / seconds > 0.1 * idle / idle_seconds, (count, seconds, idle, idle_seconds)


def test_relax_in_a_thread_while_python_runs():
    net = gelnet.Network(lx=32, ly=24, seed=4)
    results = []
    thread = threading.Thread(target=lambda: results.append(gelnet.relax(net, "lbfgs", threads=1)))
    thread.start()
    ticks = 0
    while thread.is_alive():
        ticks += 1
        time.sleep(0.001)
    thread.join()
    (u, summary), = results
    assert summary.converged and ticks > 0
    # The same result as in the main thread.
    u2, s2 = gelnet.relax(net, "lbfgs", threads=1)
    np.testing.assert_array_equal(u, u2)


def test_network_without_free_nodes_is_an_error():
    # 3 x 2 with 5 of the 6 sites vacant: the one site left is in row 0, or
    # it floats and is discarded.
    net = gelnet.Network(lx=3, ly=2, vacancy_concentration=0.9, seed=1)
    assert net.num_free_nodes == 0
    with pytest.raises(ValueError, match="no free nodes"):
        gelnet.relax(net)


def test_bad_displacement_is_an_error():
    net = gelnet.Network(lx=8, ly=6, seed=1)
    with pytest.raises(ValueError, match=r"displacement: expected shape \(48, 2\)"):
        gelnet.relax(net, displacement=np.zeros((47, 2)))
    with pytest.raises(ValueError, match="displacement: expected a 2-D array"):
        gelnet.relax(net, displacement=np.zeros(96))
    bad = np.zeros((48, 2))
    bad[7, 1] = np.inf
    with pytest.raises(ValueError, match=r"displacement: the value at \[7, 1\] is not finite"):
        gelnet.relax(net, displacement=bad)
    with pytest.raises(TypeError, match="displacement: expected an array of real numbers"):
        gelnet.relax(net, displacement=np.zeros((48, 2), dtype=complex))
    with pytest.raises(TypeError, match="network must be a gelnet.Network"):
        gelnet.relax("net")
