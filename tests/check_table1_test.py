#!/usr/bin/python3
"""Tests of scripts/check_table1.py on hand-made tables: the z of a cell, the
known-differences rule (new and stale), the trend checks, bad input.

    /usr/bin/python3 tests/check_table1_test.py [-v]
"""
import csv
import subprocess
import tempfile
import unittest
from pathlib import Path

REPOSITORY = Path(__file__).resolve().parent.parent
SCRIPT = REPOSITORY / "scripts" / "check_table1.py"
QS = ["0.5", "1", "2"]
CS = [0.0, 0.4, 0.495]
# A paper table whose H_q fall with c for q > 1, rise for q < 1, H_1 = 0.96.
PAPER = {0.0: [1.00, 0.96, 0.70], 0.4: [1.09, 0.96, 0.52], 0.495: [1.15, 0.97, 0.50]}
ERROR = 0.01


def write(path, header, rows):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join([",".join(header)] + [",".join(map(str, r)) for r in rows]) + "\n")


class CheckTable1(unittest.TestCase):
    def make(self, root, hurst=None, csat=None, lx=None, known=()):
        """A run directory (lx 64, 10 realisations) and the paper and known
        files; `hurst` maps c to H values (default: the paper's)."""
        run = root / "run"
        hurst = hurst or PAPER
        write(run / "hurst_table.csv",
              ["vacancy_concentration", "realizations"] + [f"H_{q}" for q in QS] +
              [f"err_H_{q}" for q in QS],
              [[c, 10] + hurst[c] + [ERROR] * 3 for c in CS])
        csat = csat or {0.0: 1.0, 0.4: 4.0, 0.495: 8.0}
        write(run / "saturation.csv",
              ["vacancy_concentration", "realizations", "w_sat"] + [f"Csat_{q}" for q in QS] +
              ["err_w_sat"] + [f"err_Csat_{q}" for q in QS],
              [[c, 10, csat[c]] + [csat[c]] * 3 + [0.1] * 4 for c in CS])
        lx = lx or {0.0: 3.0, 0.4: 4.0, 0.495: 12.0}
        write(run / "crossover.csv",
              ["vacancy_concentration", "realizations"] + [f"lx_{q}" for q in QS] +
              [f"err_lx_{q}" for q in QS],
              [[c, 10] + [lx[c]] * 3 + [0.5] * 3 for c in CS])
        (run / "config.yaml").write_text("name: t  # a comment\nnetwork:\n  lx: 64\n  ly: 48\n"
                                         "analysis:\n  tips:\n    []\n")
        write(root / "paper.csv", ["vacancy_concentration"] + [f"H_{q}" for q in QS],
              [[c] + PAPER[c] for c in CS])
        write(root / "known.csv", ["vacancy_concentration", "q", "reason"],
              [[c, q, "a reason"] for c, q in known])
        return run

    def check(self, root, run):
        result = subprocess.run(
            ["/usr/bin/python3", str(SCRIPT), str(run), "--paper", str(root / "paper.csv"),
             "--known", str(root / "known.csv"), "--report", str(root / "report.csv")],
            capture_output=True, text=True)
        return result.returncode, result.stdout + result.stderr

    def test_agreement_passes_and_reports_z(self):
        with tempfile.TemporaryDirectory() as d:
            root = Path(d)
            hurst = {c: list(v) for c, v in PAPER.items()}
            hurst[0.4][2] += 0.02  # z = 0.02 / (0.01 sqrt(1 + 64/1024)) = 1.940
            code, out = self.check(root, self.make(root, hurst))
            self.assertEqual(code, 0, out)
            self.assertIn("all checks hold", out)
            with open(root / "report.csv", newline="") as f:
                row = [r for r in csv.DictReader(f)
                       if float(r["vacancy_concentration"]) == 0.4 and r["q"] == "2"][0]
            self.assertAlmostEqual(float(row["z"]), 0.02 / (0.01 * (1 + 64 / 1024) ** 0.5), 9)

    def test_a_new_disagreement_fails_naming_the_cell(self):
        with tempfile.TemporaryDirectory() as d:
            root = Path(d)
            hurst = {c: list(v) for c, v in PAPER.items()}
            hurst[0.495][1] -= 0.04  # z = -3.88
            code, out = self.check(root, self.make(root, hurst))
            self.assertEqual(code, 1)
            self.assertIn("H_1 at c = 0.495 disagrees with the paper", out)

    def test_a_known_disagreement_passes_and_a_stale_one_fails(self):
        with tempfile.TemporaryDirectory() as d:
            root = Path(d)
            hurst = {c: list(v) for c, v in PAPER.items()}
            hurst[0.495][1] -= 0.04
            code, out = self.check(root, self.make(root, hurst, known=[(0.495, 1)]))
            self.assertEqual(code, 0, out)
            self.assertIn("DIFFERS (known)", out)
            code, out = self.check(root, self.make(root, PAPER, known=[(0.495, 1)]))
            self.assertEqual(code, 1)
            self.assertIn("is listed as a known difference (a reason) but agrees now", out)

    def test_a_concentration_with_one_realisation_is_unchecked_not_failed(self):
        """A study still running: c = 0.495 has one realisation (nan errors) and
        an H_1 far from the paper's; it is listed as unchecked, the other rows
        are checked, and its known difference is not called stale."""
        with tempfile.TemporaryDirectory() as d:
            root = Path(d)
            hurst = {c: list(v) for c, v in PAPER.items()}
            hurst[0.495][1] -= 0.3
            run = self.make(root, hurst, known=[(0.495, 1)])
            for name in ("hurst_table.csv", "saturation.csv", "crossover.csv"):
                path = run / name
                lines = path.read_text().splitlines()
                header = lines[0].split(",")
                for i, line in enumerate(lines[1:], start=1):
                    cells = line.split(",")
                    if float(cells[0]) == 0.495:
                        cells[1] = "1"
                        cells = [("nan" if h.startswith("err_") else v)
                                 for h, v in zip(header, cells)]
                        lines[i] = ",".join(cells)
                path.write_text("\n".join(lines) + "\n")
            code, out = self.check(root, run)
            self.assertEqual(code, 0, out)
            self.assertIn("unchecked (fewer than 2 realisations): c = 0.495", out)
            self.assertIn(" 0.495: unchecked: too few realisations", out)
            self.assertNotIn("agrees now", out)
            # With every realisation required nothing is left to check.
            result = subprocess.run(
                ["/usr/bin/python3", str(SCRIPT), str(run), "--paper",
                 str(root / "paper.csv"), "--known", str(root / "known.csv"),
                 "--min-realizations", "11"], capture_output=True, text=True)
            self.assertEqual(result.returncode, 1)
            self.assertIn("no concentration has 11 realisations", result.stderr)
            # ... unless the study is allowed to be just begun.
            result = subprocess.run(
                ["/usr/bin/python3", str(SCRIPT), str(run), "--paper",
                 str(root / "paper.csv"), "--known", str(root / "known.csv"),
                 "--min-realizations", "11", "--allow-none-checked"],
                capture_output=True, text=True)
            self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
            self.assertIn("nothing checked", result.stdout)

    def test_a_contradicted_trend_fails_and_an_unresolved_one_does_not(self):
        with tempfile.TemporaryDirectory() as d:
            root = Path(d)
            # C_sat falling from 0.4 to 0.495 by 10 sigma: contradicted.
            code, out = self.check(root, self.make(root, csat={0.0: 1.0, 0.4: 4.0, 0.495: 2.6}))
            self.assertEqual(code, 1)
            self.assertIn("C_sat^(1/2) grows from c = 0.4 to 0.495: contradicted", out)
            # l_x rising by 1 sigma only: reported as not resolved, no failure.
            code, out = self.check(root, self.make(root, lx={0.0: 3.0, 0.4: 4.0, 0.495: 4.7}))
            self.assertEqual(code, 0, out)
            self.assertIn("l_x(q = 2) grows from c = 0.4 to 0.495: not resolved", out)

    def test_h_increasing_with_q_fails(self):
        with tempfile.TemporaryDirectory() as d:
            root = Path(d)
            hurst = {c: list(v) for c, v in PAPER.items()}
            hurst[0.0] = [0.90, 0.96, 0.99]  # H_1 < H_2 by 2.1 sigma
            code, out = self.check(root, self.make(root, hurst, known=[(0.0, 0.5), (0.0, 2)]))
            self.assertEqual(code, 1)
            self.assertIn("FAILS  H_1 >= H_2 at c = 0", out)

    def test_a_malformed_table_names_file_and_line(self):
        with tempfile.TemporaryDirectory() as d:
            root = Path(d)
            run = self.make(root)
            text = (run / "hurst_table.csv").read_text().replace("0.96,", "x,", 1)
            (run / "hurst_table.csv").write_text(text)
            code, out = self.check(root, run)
            self.assertNotEqual(code, 0)
            self.assertIn("hurst_table.csv:2: column H_1: not a number: 'x'", out)


    def test_a_malformed_config_names_file_and_line(self):
        with tempfile.TemporaryDirectory() as d:
            root = Path(d)
            run = self.make(root)
            (run / "config.yaml").write_text("name: t\nnetwork:\n  lx: [64\n  ly: 48\n")
            code, out = self.check(root, run)
            self.assertNotEqual(code, 0)
            self.assertRegex(out, r"config\.yaml:4: not valid YAML: ")
            (run / "config.yaml").write_text("name: t\nnetwork:\n  ly: 48\n")
            code, out = self.check(root, run)
            self.assertNotEqual(code, 0)
            self.assertIn("config.yaml has no numeric network.lx", out)


if __name__ == "__main__":
    unittest.main()
