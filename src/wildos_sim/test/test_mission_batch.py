#!/usr/bin/python3
"""mission_batch.py's table: every mission attempted is in the denominator. A mission that left no
results.json, or an invalid one (the vision model never answered), is a failed run, and the table
says so; an undefined SPL (null) is not averaged. Plain unittest; under ctest it writes JUnit XML
through rosunit (--gtest_output=xml:FILE)."""
import json
import os
import sys
import tempfile
import unittest

from wildos_sim import mission_batch


def result(success, spl, valid=True):
    return {"success": success, "spl": spl, "path_length_m": 30.0, "time_s": 40.0, "stops": 1, "reversals": 0,
            "valid": valid, "invalid_reasons": [] if valid else ["the vision model never published vision maps"]}


class MissionBatchTableTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.addCleanup(self.tmp.cleanup)

    def folder(self, name, record=None):
        out = os.path.join(self.tmp.name, name)
        os.makedirs(out)
        if record is not None:
            with open(os.path.join(out, "results.json"), "w") as f:
                json.dump(record, f)
        return out

    def row(self, runs):
        lines = mission_batch.table([("open_field", "scored_graph", "", runs)], False)
        return lines[2], "\n".join(lines)

    def test_a_mission_without_results_is_a_failed_run(self):
        runs = [mission_batch.load_run(self.folder("a", result(True, 0.9))),
                mission_batch.load_run(self.folder("b"))]  # crashed: no results.json
        row, text = self.row(runs)
        cells = [c.strip() for c in row.strip("|").split("|")]
        self.assertEqual(cells[2], "2 (1 without results.json: failed)")
        self.assertEqual(cells[3], "1/2")
        self.assertTrue(cells[6].startswith("0.45 ± "), cells[6])  # SPL 0.9 and 0
        self.assertIn("count as failed", text)

    def test_an_invalid_run_is_a_failed_run(self):
        row, _ = self.row([result(True, 0.8), result(True, 0.8, valid=False)])
        cells = [c.strip() for c in row.strip("|").split("|")]
        self.assertEqual(cells[2], "2 (1 invalid: failed)")
        self.assertEqual(cells[3], "1/2")

    def test_an_undefined_spl_is_not_averaged(self):
        row, _ = self.row([result(True, None), result(True, 0.5)])
        cells = [c.strip() for c in row.strip("|").split("|")]
        self.assertEqual(cells[6], "0.50 ± 0.00 (1/2)")

    def test_a_whole_batch_has_no_note(self):
        _, text = self.row([result(True, 0.5), result(False, 0.0)])
        self.assertNotIn("count as failed", text)


if __name__ == "__main__":
    if any(a.startswith("--gtest_output=xml:") for a in sys.argv):
        import rosunit
        rosunit.unitrun("wildos_sim", "test_mission_batch", MissionBatchTableTest)
    else:
        unittest.main()
