#!/usr/bin/python3
"""soak_report.py on a synthetic soak.csv with known slopes: RSS growth per km, graph bytes per
metre, each stage's last-10 % / first-10 % ratio (a stage that doubles fails the 1.3 target, a flat
one passes, one warm-up row does not decide it), a stage without messages, a CSV cut mid-row, and
the picture. Plain unittest; under ctest it writes JUnit XML through rosunit (--gtest_output=xml:FILE)."""
import io
import json
import os
import sys
import tempfile
import unittest
from contextlib import redirect_stdout

from wildos_sim import soak_report


def synthetic_csv(path, driven=2000.0, step=10.0, cut_last_row=False):
    """RSS 500 MB + 8 MB/km, graph 2,000 B/m, working buffers flat; navgraph flat at 2 ms with a
    warm-up row of 500 ms, planner from 1 ms to 2 ms, explorfm flat, no triangulation messages."""
    cols = soak_report.columns()
    lines = [",".join(cols)]
    n = int(driven / step)
    for i in range(n + 1):
        d = i * step
        row = {"driven_m": d, "sim_time_s": d / 0.9, "wall_time_s": d / 0.5,
               "manager_rss_kb": int((500.0 + 8.0 * d / 1e3) * 1024), "graph_bytes": int(2000 * d) + 5000,
               "graph_working_bytes": 1_000_000}
        for st in soak_report.STAGES:
            row[f"{st}_msgs"], row[f"{st}_wall_ms"], row[f"{st}_cpu_ms"] = 0, "nan", "nan"
        row["navgraph_msgs"] = 10
        row["navgraph_cpu_ms"] = 500.0 if i == 1 else 2.0
        row["navgraph_wall_ms"] = row["navgraph_cpu_ms"] * 1.1
        row["planner_msgs"] = 10
        row["planner_cpu_ms"] = row["planner_wall_ms"] = 1.0 + d / driven
        row["explorfm_msgs"] = 3
        row["explorfm_cpu_ms"], row["explorfm_wall_ms"] = 40.0, 90.0
        lines.append(",".join(str(row[c]) for c in cols))
    text = "\n".join(lines) + "\n"
    if cut_last_row:
        text = text[: text.rfind(",", 0, len(text) - 1)]  # stopped mid-write
    with open(path, "w") as f:
        f.write(text)


class SoakReportTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.addCleanup(self.tmp.cleanup)
        self.csv = os.path.join(self.tmp.name, "soak.csv")

    def summary(self, **kw):
        synthetic_csv(self.csv, **kw)
        return soak_report.summarise(soak_report.read_rows(self.csv))

    def test_memory_slopes(self):
        s = self.summary()
        self.assertAlmostEqual(s["rss_growth_mb_per_km"], 8.0, delta=0.05)
        self.assertAlmostEqual(s["rss_growth_mb_per_km_second_half"], 8.0, delta=0.05)
        self.assertAlmostEqual(s["graph_bytes_per_m"], 2000.0, delta=1.0)
        self.assertEqual(s["graph_working_bytes_end"], 1_000_000)
        self.assertAlmostEqual(s["rss_start_mb"], 500.0, delta=0.01)
        self.assertEqual(s["driven_m"], 2000.0)

    def test_stage_ratios_against_the_target(self):
        st = self.summary()["stages"]
        self.assertAlmostEqual(st["navgraph"]["ratio_cpu"], 1.0, delta=1e-6)  # the warm-up row is one of 20
        self.assertTrue(st["navgraph"]["within_target"])
        self.assertAlmostEqual(st["planner"]["first_10pct_cpu_ms"], 1.05, delta=0.01)
        self.assertAlmostEqual(st["planner"]["last_10pct_cpu_ms"], 1.95, delta=0.01)
        self.assertGreater(st["planner"]["ratio_cpu"], 1.8)
        self.assertFalse(st["planner"]["within_target"])
        self.assertAlmostEqual(st["explorfm"]["ratio_wall"], 1.0, delta=1e-6)
        self.assertEqual(st["explorfm"]["messages"], 3 * 201)
        self.assertIsNone(st["triangulation"]["ratio_cpu"])  # no messages: no verdict
        self.assertIsNone(st["triangulation"]["within_target"])

    def test_a_csv_cut_mid_row_is_read_to_its_last_whole_row(self):
        s = self.summary(cut_last_row=True)
        self.assertEqual(s["driven_m"], 1990.0)
        self.assertEqual(s["rows"], 200)

    def test_an_empty_csv_is_an_error_not_a_figure(self):
        with open(self.csv, "w") as f:
            f.write(",".join(soak_report.columns()) + "\n")
        with redirect_stdout(io.StringIO()):
            self.assertEqual(soak_report.main([self.csv]), 1)

    def test_main_prints_the_figures_and_draws_the_picture(self):
        synthetic_csv(self.csv)
        png = os.path.join(self.tmp.name, "soak.png")
        js = os.path.join(self.tmp.name, "summary.json")
        out = io.StringIO()
        with redirect_stdout(out):
            self.assertEqual(soak_report.main([self.csv, "--png", png, "--json", js]), 0)
        text = out.getvalue()
        self.assertIn("8.0 MB/km", text)
        self.assertIn("2000 B per metre", text)
        self.assertRegex(text, r"\| planner \| 2010 \| 1\.05 \| 1\.95 \| 1\.86 \|.*\*\*no\*\*")
        with open(js) as f:
            self.assertAlmostEqual(json.load(f)["graph_bytes_per_m"], 2000.0, delta=1.0)
        from PIL import Image
        img = Image.open(png)
        self.assertEqual(img.size, (1000, 1100))
        # The RSS line is drawn in its red across the top panel.
        reds = sum(1 for x in range(90, 970) for y in range(50, 320)
                   if img.getpixel((x, y)) == (200, 30, 30))
        self.assertGreater(reds, 500)


if __name__ == "__main__":
    if any(a.startswith("--gtest_output=xml:") for a in sys.argv):
        import rosunit
        rosunit.unitrun("wildos_sim", "test_soak_report", SoakReportTest)
    else:
        unittest.main()
