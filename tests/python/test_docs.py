"""docs/python.md's worked example, as written: its Python blocks, in
order, in a fresh interpreter and directory; the figure it saves."""

import os
import re
import subprocess
import sys

import numpy as np

from conftest import PYTHONPATH, SOURCE_DIR


def example_blocks():
    with open(os.path.join(SOURCE_DIR, "docs", "python.md"), encoding="utf-8") as f:
        text = f.read()
    section = text.split("\n## A worked example\n", 1)[1].split("\n## ", 1)[0]
    return re.findall(r"^```python\n(.*?)^```$", section, flags=re.S | re.M)


def test_the_worked_example_runs_as_written(tmp_path):
    blocks = example_blocks()
    assert len(blocks) == 3
    script = tmp_path / "example.py"
    script.write_text("\n".join(blocks))
    env = dict(os.environ, PYTHONPATH=PYTHONPATH, MPLBACKEND="Agg")
    result = subprocess.run([sys.executable, str(script)], cwd=tmp_path, env=env,
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "force_tolerance" in result.stdout
    assert re.search(r"c = 0\.3: H_2\(2\^-3\.5\) = 0\.\d+", result.stdout), result.stdout
    figure = tmp_path / "python_example.png"
    assert figure.exists()
    import matplotlib.image
    pixels = matplotlib.image.imread(str(figure))
    assert len(np.unique(pixels.reshape(-1, pixels.shape[-1]), axis=0)) > 10
