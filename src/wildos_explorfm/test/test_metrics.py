#!/usr/bin/python3
"""wildos_explorfm.metrics on masks counted by hand, and the one definition the evaluation and both
calibrations share (a threshold calibrated on one score must not be judged by another). Under
ctest it writes JUnit XML through rosunit (--gtest_output=xml:FILE)."""
import math
import sys
import unittest

import torch

from wildos_explorfm import calibrate_head_bias, calibrate_tau_sim, eval_explorfm, metrics


def mask(rows):
    return torch.tensor(rows, dtype=torch.bool)


# 3 true positives, 1 false positive, 2 false negatives, 2 true negatives.
PRED = mask([[1, 1, 1, 1], [0, 0, 0, 0]])
TRUTH = mask([[1, 1, 1, 0], [1, 1, 0, 0]])


class MaskMetrics(unittest.TestCase):
    def test_iou_is_intersection_over_union(self):
        self.assertAlmostEqual(metrics.iou(PRED, TRUTH), 3 / 6)

    def test_f1_is_twice_tp_over_twice_tp_plus_errors(self):
        self.assertAlmostEqual(metrics.f1(PRED, TRUTH), 6 / (6 + 1 + 2))

    def test_perfect_and_disjoint_masks(self):
        self.assertEqual(metrics.iou(TRUTH, TRUTH), 1.0)
        self.assertEqual(metrics.f1(TRUTH, TRUTH), 1.0)
        self.assertEqual(metrics.iou(~TRUTH, TRUTH), 0.0)
        self.assertEqual(metrics.f1(~TRUTH, TRUTH), 0.0)

    def test_nothing_to_score(self):
        # Both empty: IoU is undefined (NaN, so that a mean over frames shows it), F1 is 0.
        empty = torch.zeros(2, 4, dtype=torch.bool)
        self.assertTrue(math.isnan(metrics.iou(empty, empty)))
        self.assertEqual(metrics.f1(empty, empty), 0.0)

    def test_any_shape_and_python_floats(self):
        batch = torch.stack([PRED, PRED])[:, None]  # [N,1,H,W], as the heads' outputs
        truth = torch.stack([TRUTH, TRUTH])[:, None]
        self.assertAlmostEqual(metrics.iou(batch, truth), 6 / 12)
        self.assertIsInstance(metrics.f1(batch, truth), float)

    def test_one_definition_everywhere(self):
        for module in (eval_explorfm, calibrate_head_bias):
            self.assertIs(module.iou, metrics.iou)
            self.assertIs(module.f1, metrics.f1)
        self.assertIs(calibrate_tau_sim.metrics, metrics)


if __name__ == "__main__":
    if any(a.startswith("--gtest_output=xml:") for a in sys.argv):
        import rosunit
        rosunit.unitrun("wildos_explorfm", "test_metrics", MaskMetrics)
    else:
        unittest.main()
