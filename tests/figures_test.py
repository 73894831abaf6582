#!/usr/bin/python3
"""Tests of scripts/figures.py: the numbers it plots (exact values for
hand-computed inputs), the PNG files it writes for a reproduction directory
built by hand, the skipped-figure messages and the malformed-file error.

    /usr/bin/python3 tests/figures_test.py [-v]
"""
import io
import math
import re
import struct
import subprocess
import sys
import tempfile
import unittest
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path

import h5py
import numpy as np

REPOSITORY = Path(__file__).resolve().parent.parent
SCRIPT = REPOSITORY / "scripts" / "figures.py"
sys.path.insert(0, str(REPOSITORY / "scripts"))
import figures  # noqa: E402

PAPER_FIGURES = ["fig01_closeups.png", "fig02_bulk_detail.png", "fig03_width.png", "fig04_bulk.png",
                 "fig05_correlation.png", "fig06_hurst.png", "fig07_hurst_table.png",
                 "fig08a_synthetic.png", "fig08b_nojumps.png", "fig09_saturation.png",
                 "fig10_crossover.png", "layers_profile.png"]
DEFAULT_FIGURES = ["default_surfaces.png", "default_correlation.png", "default_hurst.png"]
QS = (0.5, 1.0, 2.0)


# --------------------------------------------------------------------------
# Hand-made result directories
# --------------------------------------------------------------------------
def write_csv(path, header, rows):
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    lines = [",".join(header)] + [",".join(repr(float(v)) if not isinstance(v, str) else v
                                           for v in row) for row in rows]
    path.write_text("\n".join(lines) + "\n")


def q_name(q):
    return f"{q:g}"


def write_ensemble(d, c):
    """c-dependent power laws: C_q(L) = (a L)^q with a = 1 + c, H_q = 1 - c."""
    lags = [2.0 ** k for k in range(-6, 4)]
    a = 1.0 + c
    write_csv(d / "correlation.csv",
              ["L"] + [f"C_{q_name(q)}" for q in QS] + [f"err_C_{q_name(q)}" for q in QS],
              [[L] + [(a * L) ** q for q in QS] + [0.1 * (a * L) ** q for q in QS] for L in lags])
    mids = [L * math.sqrt(2) for L in lags[:-1]]
    write_csv(d / "hurst.csv", ["L"] + [f"H_{q_name(q)}" for q in QS] + [f"err_H_{q_name(q)}" for q in QS],
              [[L] + [1.0 - c - 0.1 * q for q in QS] + [0.01] * len(QS) for L in mids])
    write_csv(d / "width.csv", ["L", "w", "w_err"], [[L, 0.5 * L ** 0.8, 0.05 * L ** 0.8] for L in lags])
    write_csv(d / "bulk.csv", ["L", "R", "R_err"], [[L, 0.1 * L, 0.01] for L in lags])


def write_network(path, lx=8, ly=6, c=0.0, seed=42):
    """A triangular lattice of lx x ly nodes, periodic in x, bottom row fixed."""
    index = lambda i, j: j * lx + i  # noqa: E731
    position = np.array([[i + 0.5 * (j % 2), j * math.sqrt(3) / 2] for j in range(ly) for i in range(lx)])
    ends, shift = [], []
    for j in range(ly):
        for i in range(lx):
            neighbours = [(i + 1, j)]
            if j + 1 < ly:
                neighbours += [(i + (j % 2), j + 1), (i - 1 + (j % 2), j + 1)]
            for ni, nj in neighbours:
                ends.append((index(i, j), index(ni % lx, nj)))
                shift.append(ni // lx)
    ends = np.array(ends)
    with h5py.File(path, "w") as f:
        f.attrs["lx"] = lx
        f.attrs["ly"] = ly
        f.attrs["seed"] = seed
        f.attrs["vacancy_concentration"] = c
        f["/nodes/position"] = position
        f["/nodes/fixed"] = (np.arange(len(position)) < lx).astype(np.uint8)
        f["/springs/nodes"] = ends
        f["/springs/image_shift"] = np.array(shift, dtype=np.int32)
        f["/springs/rest_length"] = np.full(len(ends), 1.1)


def write_run(d, cs=(0.0, 0.4), lx=8, ly=6, realizations=2, network=True, threshold=0.0,
              errors=True):
    d = Path(d)
    d.mkdir(parents=True, exist_ok=True)
    (d / "config.yaml").write_text(
        "name: test  # a comment\nseed: 1\nnetwork:\n"
        f"  lx: {lx}\n  ly: {ly}\n  vacancy_concentrations: [{', '.join(map(str, cs))}]\n"
        f"  realizations: {realizations}\nrelax:\n  minimizer: lbfgs\n"
        f"analysis:\n  q: [0.5, 1, 2]\n  remove_jumps_threshold: {threshold}\n"
        "  tips:\n    []\noutput:\n  network: true\n")  # tips: as the runner writes an empty list
    write_csv(d / "runs.csv", ["vacancy_concentration", "realization", "lx", "ly", "minimizer", "termination"],
              [[c, r, lx, ly, "lbfgs", "force_tolerance"] for c in cs for r in range(realizations)])
    hq = [f"H_{q_name(q)}" for q in QS]
    write_csv(d / "hurst_table.csv", ["vacancy_concentration", "realizations"] + hq + ["err_" + h for h in hq],
              [[c, realizations] + [1.0 - c - 0.1 * q for q in QS] + [0.02] * len(QS) for c in cs])
    sat = [f"Csat_{q_name(q)}" for q in QS]
    header = ["vacancy_concentration", "realizations", "w_sat"] + sat
    rows = [[c, realizations, 1.0 + c] + [2.0 + c + q for q in QS] for c in cs]
    if errors:
        header += ["err_w_sat"] + ["err_" + s for s in sat]
        rows = [row + [0.1] * (1 + len(QS)) for row in rows]
    write_csv(d / "saturation.csv", header, rows)
    write_csv(d / "crossover.csv", ["vacancy_concentration", "realizations"] + [f"lx_{q_name(q)}" for q in QS],
              [[c, realizations] + [5.0 / (1.0 - 2 * c) + q for q in QS] for c in cs])
    for c in cs:
        cd = d / f"c{c:.3f}"
        write_ensemble(cd / "ensemble", c)
        for r in range(realizations):
            rd = cd / f"r{r:03d}"
            rd.mkdir(parents=True, exist_ok=True)
            x = np.arange(0, lx, 0.25)
            write_csv(rd / "surface.csv", ["x", "h"], [[xi, 4.0 + math.sin(xi + c)] for xi in x])
            if network:
                write_network(rd / "network.h5", lx, ly, c, seed=100 + r)


def write_synthetic(d):
    for kind in ("self_affine", "with_jumps"):
        write_ensemble(d / kind, 0.0 if kind == "self_affine" else 0.2)
        write_csv(d / kind / "r000" / "surface.csv", ["x", "h"], [[x / 4, x / 8] for x in range(64)])


def write_reproduction(root):
    write_run(root / "table1", cs=(0.0, 0.3, 0.45))
    write_run(root / "sizes" / "16x12", cs=(0.0,), lx=16, ly=12, network=False)
    write_run(root / "sizes" / "8x6", cs=(0.0,), lx=8, ly=6, network=False)
    write_run(root / "bulk", cs=(0.0,), network=False)
    write_synthetic(root / "synthetic")
    write_run(root / "nojumps", cs=(0.0, 0.4), network=False, threshold=0.05)
    for protocol, ratio in (("paper", 1.0), ("converged", 0.8)):
        write_run(root / "layers" / protocol, cs=(0.0,), network=False)
        write_csv(root / "layers" / protocol / "c0.000" / "ensemble" / "profile.csv",
                  ["row", "y_reference", "y_mean"],
                  [[j, j * math.sqrt(3) / 2, ratio * j * math.sqrt(3) / 2] for j in range(6)])


def png_size(path):
    """(width, height) from the PNG signature and IHDR chunk; fails if not a PNG."""
    data = Path(path).read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: not a PNG signature"
    length, kind = struct.unpack(">I4s", data[8:16])
    assert kind == b"IHDR" and length == 13, f"{path}: first chunk is not IHDR"
    assert data[-12:-4] == b"\x00\x00\x00\x00IEND", f"{path}: does not end with IEND"
    return struct.unpack(">II", data[16:24])


def run_script(*args):
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args)], capture_output=True,
                          text=True, timeout=300)


# --------------------------------------------------------------------------
# The numbers
# --------------------------------------------------------------------------
class Numbers(unittest.TestCase):
    def test_root_q_and_its_propagated_error(self):
        value, err = figures.root_q([4.0, 9.0], [0.4, 0.9], 2.0)
        np.testing.assert_allclose(value, [2.0, 3.0], rtol=1e-15)
        # err(C^(1/2)) = C^(-1/2) err / 2: 0.4 / (2 * 2) and 0.9 / (2 * 3)
        np.testing.assert_allclose(err, [0.1, 0.15], rtol=1e-15)
        value, err = figures.root_q([0.25], None, 0.5)
        np.testing.assert_allclose(value, [0.0625], rtol=1e-15)
        self.assertIsNone(err)

    def test_epsilon_is_one_minus_c_over_one_half(self):
        np.testing.assert_allclose(figures.epsilon([0.0, 0.25, 0.4, 0.495]), [1.0, 0.5, 0.2, 0.01],
                                   rtol=1e-12)

    def test_reference_line_has_slope_minus_four_thirds_through_the_point(self):
        y = figures.reference_line([1.0, 8.0, 0.125], 1.0, 16.0)
        np.testing.assert_allclose(y, [16.0, 1.0, 256.0], rtol=1e-12)  # 8^(-4/3) = 1/16
        np.testing.assert_allclose(figures.reference_line([0.2], 0.2, 3.0), [3.0], rtol=1e-15)

    def test_anchor_is_the_smallest_positive_finite_x(self):
        self.assertEqual(figures.anchor_point([1.0, 0.5, 0.1, -1.0, 0.0], [1.0, 2.0, math.nan, 3.0, 4.0]),
                         (0.5, 2.0))
        self.assertIsNone(figures.anchor_point([0.0, -1.0], [1.0, 1.0]))

    def test_nearest_concentration_prefers_the_smaller_on_a_tie(self):
        self.assertEqual(figures.nearest_concentration([0.0, 0.3], 0.495), 0.3)
        self.assertEqual(figures.nearest_concentration([0.375, 0.125], 0.25), 0.125)  # exact in binary
        self.assertEqual(figures.nearest_concentration([0.0, 0.4, 0.49], 0.495), 0.49)
        self.assertEqual(figures.pick_concentrations([0.0, 0.3]), [0.0, 0.3])
        self.assertEqual(figures.pick_concentrations([0.45, 0.0, 0.3]), [0.0, 0.45])
        self.assertEqual(figures.pick_concentrations([0.0, 0.1, 0.4, 0.495]), [0.0, 0.4, 0.495])

    def test_offsets_stack_curves_with_a_gap(self):
        # spacing 2 (the largest range), gap 0.2: the second curve starts at 1.2 (offset -3.8),
        # ends at 3.2, the third starts at 3.4
        np.testing.assert_allclose(figures.offsets([(0.0, 1.0), (5.0, 7.0), (0.0, 0.5)]), [0.0, -3.8, 3.4],
                                   rtol=1e-15)

    def test_yaml_entries_nested_keys_and_comments(self):
        with tempfile.TemporaryDirectory() as tmp:
            write_run(Path(tmp), cs=(0.0,), network=False, threshold=0.05)
            entries = figures.read_yaml(Path(tmp) / "config.yaml")
            self.assertEqual(entries["name"], "test")  # the comment after it dropped
            self.assertEqual(entries["network.lx"], 8)
            self.assertEqual(entries["network.vacancy_concentrations"], [0.0])
            self.assertEqual(entries["analysis.q"], [0.5, 1, 2])
            self.assertEqual(entries["analysis.remove_jumps_threshold"], 0.05)
            self.assertEqual(entries["analysis.tips"], [])  # block-style "tips:\n    []"
            self.assertIs(entries["output.network"], True)
            self.assertNotIn("network", entries)  # only the leaves, by dotted keys
            run = figures.Run(tmp)
            self.assertEqual(run.size(), (8, 6))
            self.assertEqual(run.realizations(0.0), 2)
            self.assertEqual(run.jump_threshold(), 0.05)

    def test_yaml_deeper_nesting_lists_and_empty_maps(self):
        with tempfile.TemporaryDirectory() as tmp:
            file = Path(tmp) / "config.yaml"
            file.write_text("# a header comment\nrelax:\n  minimizer: [lbfgs, fused_lbfgs]\n"
                            "analysis:\n  tip:\n    shape: none  # no tip\n    file: \"\"\n"
                            "  image: {}\n  tips: [{shape: parabolic, radius: 2}]\n")
            entries = figures.read_yaml(file)
            self.assertEqual(entries, {"relax.minimizer": ["lbfgs", "fused_lbfgs"],
                                       "analysis.tip.shape": "none", "analysis.tip.file": "",
                                       "analysis.image": {},
                                       "analysis.tips": [{"shape": "parabolic", "radius": 2}]})
            self.assertEqual(figures.as_text(entries["relax.minimizer"]), "lbfgs, fused_lbfgs")
            file.write_text("")
            self.assertEqual(figures.read_yaml(file), {})

    def test_malformed_yaml_names_the_file_and_line(self):
        with tempfile.TemporaryDirectory() as tmp:
            file = Path(tmp) / "config.yaml"
            file.write_text("name: t\nnetwork:\n  lx: 8\n  ly: [6\nrelax:\n  minimizer: lbfgs\n")
            with self.assertRaises(figures.DataError) as caught:
                figures.read_yaml(file)
            self.assertRegex(str(caught.exception), rf"^{re.escape(str(file))}:5: not valid YAML: ")
            file.write_text("name: t\nnetwork:\n  lx: 8\n ly: 6\n")  # bad indentation
            with self.assertRaises(figures.DataError) as caught:
                figures.read_yaml(file)
            self.assertRegex(str(caught.exception), rf"^{re.escape(str(file))}:4: not valid YAML: ")
            file.write_text("- a\n- b\n")
            with self.assertRaises(figures.DataError) as caught:
                figures.read_yaml(file)
            self.assertIn(f"{file}: not a YAML mapping", str(caught.exception))


class Networks(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = Path(self.tmp.name)
        self.file = self.dir / "network.h5"
        write_network(self.file, lx=8, ly=6)

    def tearDown(self):
        self.tmp.cleanup()

    def test_unwrapped_springs_have_unit_length(self):
        # every spring of the undeformed lattice has length 1 once the
        # periodic image shift is applied; rest length 1.1 gives strain -1/11
        net = figures.load_network(self.file)
        length = np.hypot(*(net["segments"][:, 1] - net["segments"][:, 0]).T)
        np.testing.assert_allclose(length, 1.0, rtol=1e-12)
        np.testing.assert_allclose(net["strain"], -1.0 / 11.0, rtol=1e-12)
        self.assertEqual(len(net["strain"]), 8 * 6 + 2 * 8 * 5)

    def test_closeup_window_is_the_top_of_the_network(self):
        net = figures.load_network(self.file)
        top = 5 * math.sqrt(3) / 2
        np.testing.assert_allclose(figures.closeup_window(net), (0.0, 8.0, -1.0, top + 5.0), rtol=1e-12)
        net["position"][:, 1] *= 40.0  # a tall network: 60 units below top + 5
        np.testing.assert_allclose(figures.closeup_window(net), (0.0, 8.0, 40 * top - 55.0, 40 * top + 5.0),
                                   rtol=1e-12)

    def test_plot_network_still_draws_a_png(self):
        result = subprocess.run([sys.executable, str(REPOSITORY / "scripts" / "plot_network.py"),
                                 str(self.file), "-o", str(self.dir / "n.png")],
                                capture_output=True, text=True, timeout=120)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stdout.strip(), str(self.dir / "n.png"))
        png_size(self.dir / "n.png")

    def test_truncated_network_file_names_the_file(self):
        rd = self.dir / "run" / "c0.000" / "r000"
        write_run(self.dir / "run", cs=(0.0,), network=False)
        (rd / "network.h5").write_bytes(b"not hdf5")
        result = run_script(self.dir / "run")
        self.assertEqual(result.returncode, 1)
        self.assertIn(f"figures.py: error: {rd / 'network.h5'}:", result.stderr)


class Tables(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = Path(self.tmp.name)

    def tearDown(self):
        self.tmp.cleanup()

    def test_error_columns_used_when_present(self):
        write_run(self.dir / "with", cs=(0.0, 0.4), errors=True, network=False)
        table = figures.read_table(self.dir / "with" / "saturation.csv")
        self.assertEqual([q for _, q in figures.q_columns(table, "Csat")], [0.5, 1.0, 2.0])
        np.testing.assert_array_equal(figures.error_column(table, "w_sat"), [0.1, 0.1])
        np.testing.assert_array_equal(figures.error_column(table, "Csat_2"), [0.1, 0.1])
        np.testing.assert_array_equal(table["Csat_2"], [4.0, 4.4])

    def test_no_error_column_when_absent(self):
        write_run(self.dir / "without", cs=(0.0, 0.4), errors=False, network=False)
        table = figures.read_table(self.dir / "without" / "saturation.csv")
        self.assertIsNone(figures.error_column(table, "w_sat"))
        self.assertIsNone(figures.error_column(table, "Csat_0.5"))

    def test_width_and_hurst_error_names(self):
        write_ensemble(self.dir, 0.25)
        width = figures.read_table(self.dir / "width.csv")
        np.testing.assert_allclose(figures.error_column(width, "w"), 0.1 * width["w"], rtol=1e-12)
        hurst = figures.read_table(self.dir / "hurst.csv")
        self.assertEqual(figures.q_columns(hurst, "H"), [("H_0.5", 0.5), ("H_1", 1.0), ("H_2", 2.0)])
        np.testing.assert_allclose(hurst["H_1"], 0.65, rtol=1e-12)
        # C_q^(1/q) of C_q = ((1 + c) L)^q is (1 + c) L for every q
        correlation = figures.read_table(self.dir / "correlation.csv")
        for column, q in figures.q_columns(correlation, "C"):
            value, err = figures.root_q(correlation[column], figures.error_column(correlation, column), q)
            np.testing.assert_allclose(value, 1.25 * correlation["L"], rtol=1e-12)
            np.testing.assert_allclose(err, 0.1 / q * value, rtol=1e-12)

    def test_hurst_table_series_with_and_without_errors(self):
        write_run(self.dir / "run", cs=(0.0, 0.4), network=False)
        cs, series = figures.hurst_table_series(figures.read_table(self.dir / "run" / "hurst_table.csv"))
        np.testing.assert_array_equal(cs, [0.0, 0.4])
        self.assertEqual([q for q, _, _ in series], [0.5, 1.0, 2.0])
        np.testing.assert_allclose(series[2][1], [0.8, 0.4], rtol=1e-12)  # 1 - c - 0.1 q
        np.testing.assert_array_equal(series[2][2], [0.02, 0.02])
        cs, series = figures.hurst_table_series(figures.read_table(figures.DEFAULT_PAPER))
        self.assertTrue(all(err is None for _, _, err in series))
        self.assertEqual(series[0][1][0], 1.0008)

    def test_paper_table_as_printed(self):
        table = figures.read_table(figures.DEFAULT_PAPER)
        np.testing.assert_array_equal(table["vacancy_concentration"],
                                      [0, 0.1, 0.2, 0.3, 0.4, 0.45, 0.47, 0.49, 0.495])
        self.assertEqual(table["H_2.5"][2], 0.42577)
        self.assertEqual(table["H_0.5"][6], 1.158)
        self.assertEqual(list(table["H_2"][5:7]), [0.5105, 0.5105])

    def test_malformed_cells_name_the_file_and_line(self):
        bad = self.dir / "hurst_table.csv"
        bad.write_text("vacancy_concentration,H_1\n0,0.9\n0.4,abc\n")
        with self.assertRaisesRegex(figures.DataError, f"{bad}:3: column 'H_1': 'abc'"):
            figures.read_table(bad)
        bad.write_text("vacancy_concentration,H_1\n0,0.9,7\n")
        with self.assertRaisesRegex(figures.DataError, f"{bad}:2: 3 cells, header has 2"):
            figures.read_table(bad)
        bad.write_text("vacancy_concentration,H_1\n")
        with self.assertRaisesRegex(figures.DataError, f"{bad}: no data rows"):
            figures.read_table(bad)


# --------------------------------------------------------------------------
# The command
# --------------------------------------------------------------------------
class Command(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = Path(self.tmp.name)

    def tearDown(self):
        self.tmp.cleanup()

    def assert_pngs(self, out, names, stdout):
        self.assertEqual(stdout.split(), [str(out / n) for n in names])
        for name in names:
            width, height = png_size(out / name)
            self.assertTrue(300 <= width <= 5000 and 200 <= height <= 8000, (name, width, height))
            self.assertGreater((out / name).stat().st_size, 10000, name)

    def test_reproduction_directory_draws_every_figure(self):
        write_reproduction(self.dir / "repro")
        result = run_script(self.dir / "repro")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stderr, "")
        self.assert_pngs(self.dir / "repro" / "figures", PAPER_FIGURES, result.stdout)

    def test_default_subset_of_a_run_directory(self):
        write_run(self.dir / "run", cs=(0.0, 0.3))
        result = run_script(self.dir / "run", "--subset", "default", "--out", self.dir / "png")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assert_pngs(self.dir / "png", DEFAULT_FIGURES, result.stdout)

    def test_absent_data_is_skipped_with_a_reason(self):
        write_run(self.dir / "run", cs=(0.0, 0.4), network=False)
        (self.dir / "run" / "c0.000" / "ensemble" / "correlation.csv").unlink()
        (self.dir / "run" / "c0.400" / "ensemble" / "correlation.csv").unlink()
        (self.dir / "run" / "saturation.csv").unlink()
        result = run_script(self.dir / "run", "--paper", self.dir / "absent.csv")
        self.assertEqual(result.returncode, 0, result.stderr)
        skipped = [line for line in result.stderr.splitlines() if "skipped" in line]
        self.assertIn("figures.py: skipped fig05_correlation.png: no c*/ensemble/correlation.csv "
                      "in table1/ (or in the run directory)", skipped)
        self.assertIn("figures.py: skipped fig09_saturation.png: no saturation.csv in table1/ "
                      "(or in the run directory)", skipped)
        self.assertIn("figures.py: skipped fig01_closeups.png: no network.h5 in any run directory "
                      "(output.network: true writes them)", skipped)
        self.assertEqual(len(skipped), 7, result.stderr)  # also 02, 08a, 08b, layers
        self.assertIn("absent.csv not found", result.stderr)
        self.assert_pngs(self.dir / "run" / "figures",
                         ["fig03_width.png", "fig04_bulk.png", "fig06_hurst.png", "fig07_hurst_table.png",
                          "fig10_crossover.png"], result.stdout)

    def test_malformed_csv_fails_naming_the_file(self):
        write_run(self.dir / "run", cs=(0.0, 0.4), network=False)
        bad = self.dir / "run" / "c0.400" / "ensemble" / "hurst.csv"
        bad.write_text(bad.read_text().replace("0.01", "x", 1))
        result = run_script(self.dir / "run")
        self.assertEqual(result.returncode, 1)
        self.assertIn(f"figures.py: error: {bad}:", result.stderr)

    def test_malformed_config_yaml_fails_naming_the_file_and_line(self):
        write_run(self.dir / "run", cs=(0.0, 0.4), network=False)
        config = self.dir / "run" / "config.yaml"
        config.write_text(config.read_text().replace("  ly: 6", "  ly: [6", 1))
        result = run_script(self.dir / "run", "--subset", "default")
        self.assertEqual(result.returncode, 1)
        self.assertRegex(result.stderr, rf"figures.py: error: {re.escape(str(config))}:\d+: not valid YAML: ")

    def test_not_a_results_directory_fails(self):
        result = run_script(self.dir)
        self.assertEqual(result.returncode, 1)
        self.assertIn("not a run, synthetic, sizes or reproduction directory", result.stderr)

    def test_draw_returns_the_written_paths(self):
        write_synthetic(self.dir / "syn")
        stdout, stderr = io.StringIO(), io.StringIO()
        with redirect_stdout(stdout), redirect_stderr(stderr):
            written = figures.draw(self.dir / "syn", self.dir / "out")
        self.assertEqual(written, [self.dir / "out" / "fig08a_synthetic.png"])
        self.assertEqual(stdout.getvalue().split(), [str(p) for p in written])
        png_size(written[0])


if __name__ == "__main__":
    unittest.main()
