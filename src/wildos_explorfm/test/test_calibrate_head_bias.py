#!/usr/bin/python3
"""calibrate_head_bias on made-up heads. Frontiers: a head that marks only the core of the
frontier band above 0.6 and its rim at 0.08: the bias must move the best threshold to 0.6, the
biased sigmoid must select exactly what that threshold selected, and a head right at 0.6 keeps
its bias. Traversability: a head unsure of the ground (0.7 on it, 0.2 off it) is moved so that
T_vis > 0.9 selects the ground. Under ctest it writes JUnit XML through rosunit
(--gtest_output=xml:FILE)."""
import unittest

import torch

from wildos_explorfm import calibrate_head_bias


def band_scene():
    """One 1 x 20 image: columns 6-13 are the frontier band, 9-10 its core."""
    truth = torch.zeros(1, 1, 1, 20, dtype=torch.bool)
    truth[..., 6:14] = True
    front = torch.full((1, 1, 1, 20), 0.005)
    front[..., 6:14] = 0.08   # the rim: above 0.07, below 0.1
    front[..., 9:11] = 0.9    # the core
    front[..., 2] = 0.04      # clutter below the rim
    return front, truth


class BestBias(unittest.TestCase):
    def test_moves_the_best_threshold_to_tau_front(self):
        front, truth = band_scene()
        bias, t, score = calibrate_head_bias.front_bias(front, truth)
        self.assertEqual(t, 0.07)
        self.assertAlmostEqual(score, 1.0)
        self.assertLess(calibrate_head_bias.f1(front > 0.6, truth), 0.5)  # the core alone
        logits = torch.log(front / (1 - front))
        calibrated = torch.sigmoid(logits + bias)
        self.assertTrue(torch.equal(calibrated > 0.6, front > t))

    def test_a_head_already_right_at_tau_front_keeps_its_bias(self):
        front, truth = band_scene()
        front[..., 6:14] = 0.9
        bias, t, score = calibrate_head_bias.best_bias(front, truth, 0.6, calibrate_head_bias.f1, [0.05, 0.6, 0.95])
        self.assertEqual(t, 0.6)  # 0.05 selects the band as well; the nearer one wins
        self.assertAlmostEqual(bias, 0.0)
        self.assertAlmostEqual(score, 1.0)

    def test_an_unsure_head_is_moved_so_that_tau_trav_selects_the_ground(self):
        truth = torch.zeros(1, 1, 4, 10, dtype=torch.bool)
        truth[..., 2:, :] = True                      # the lower half is ground
        trav = torch.where(truth, torch.tensor(0.7), torch.tensor(0.2))
        trav[..., 3, 0] = 0.35                        # one unsure ground pixel
        self.assertEqual(calibrate_head_bias.iou(trav > 0.9, truth), 0.0)
        bias, t, score = calibrate_head_bias.trav_bias(trav, truth)
        self.assertEqual(t, 0.3)
        self.assertAlmostEqual(score, 1.0)
        calibrated = torch.sigmoid(torch.log(trav / (1 - trav)) + bias)
        self.assertTrue(torch.equal(calibrated > 0.9, truth))


if __name__ == "__main__":
    import rosunit
    rosunit.unitrun("wildos_explorfm", "test_calibrate_head_bias", BestBias)
