"""Fixtures of the tests of the Python package gelnet (label python).

Run by ctest (tests/CMakeLists.txt sets GELNET_PYTHONPATH, GELNET_BINARY and
GELNET_SOURCE_DIR), or by hand from the repository root after
scripts/setup.sh:

    PYTHONPATH=build/python /usr/bin/python3 -m pytest tests/python -q

The CLI runs a test compares with go to a session's temporary directory,
each made once.
"""

import os
import subprocess
import sys

import pytest

SOURCE_DIR = os.environ.get(
    "GELNET_SOURCE_DIR", os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
BUILD_DIR = os.path.join(SOURCE_DIR, "build")
PYTHONPATH = os.environ.get("GELNET_PYTHONPATH", os.path.join(BUILD_DIR, "python"))
if PYTHONPATH not in sys.path:
    sys.path.insert(0, PYTHONPATH)
GELNET = os.environ.get("GELNET_BINARY", os.path.join(BUILD_DIR, "gelnet"))
REGRESSION = os.path.join(SOURCE_DIR, "config", "regression.yaml")

import gelnet  # noqa: E402  (after the path)


def cli(*args, check=True):
    """Runs the gelnet binary; returns the CompletedProcess."""
    result = subprocess.run([GELNET, *args], capture_output=True, text=True)
    if check and result.returncode != 0:
        raise AssertionError(f"gelnet {' '.join(args)} failed ({result.returncode}):\n"
                             f"{result.stdout}\n{result.stderr}")
    return result


# The regression experiment (32 x 24, seed 2002, c = 0 and 0.3, two
# realisations each, one thread) with lbfgs and its networks stored.
REGRESSION_SET = ["relax.minimizer=lbfgs", "output.network=true"]


@pytest.fixture(scope="session")
def cli_run(tmp_path_factory):
    """OUT of `gelnet run config/regression.yaml` (lbfgs, network.h5)."""
    out = str(tmp_path_factory.mktemp("cli") / "regression")
    args = ["run", REGRESSION, "--out", out, "-q"]
    for assignment in REGRESSION_SET:
        args += ["--set", assignment]
    cli(*args)
    return out


@pytest.fixture(scope="session")
def python_run(tmp_path_factory):
    """The same experiment run by gelnet.run."""
    out = str(tmp_path_factory.mktemp("python") / "regression")
    gelnet.run(REGRESSION, out, REGRESSION_SET, log=None)
    return out


def pytest_report_header(config):
    return f"gelnet {gelnet.__version__} ({gelnet.commit}) from {os.path.dirname(gelnet.__file__)}; CLI {GELNET}"
