#!/usr/bin/python3
"""calibrate_tau_sim.best_tau on made-up features: a goal object whose patches lie 0.9 from
its query beside a rock whose patches lie 0.62 from it. The threshold must keep the object and drop the
decoy, and be the lowest of the near-best ones. Under ctest it writes JUnit XML through
rosunit (--gtest_output=xml:FILE)."""
import sys
import unittest
from types import SimpleNamespace

import torch

from wildos_explorfm import calibrate_tau_sim

H, W = 8, 8
TARGET, DECOY = 64, 10  # a goal object's id, a rock's


def unit(*v):
    v = torch.tensor(v, dtype=torch.float32)
    return v / v.norm()


class Encoder:
    """The object names' embeddings, on the first axes."""
    def encode(self, texts):
        table = {"water tank": unit(1, 0, 0, 0)}
        return torch.stack([table[t] for t in texts])


def scene(decoy_similarity):
    """Two frames: left third the target, right third the decoy, the rest grass. The target's
    features are 0.9 from "water tank"; the decoy's are decoy_similarity from it."""
    sem = torch.zeros(2, H, W, dtype=torch.int64)
    sem[:, :, :3] = TARGET
    sem[:, :, 5:] = DECOY
    feats = unit(0, 0, 0, 1)[None, :, None, None].repeat(2, 1, H, W)  # grass: orthogonal to both
    target = 0.9 * unit(1, 0, 0, 0) + (1 - 0.81) ** 0.5 * unit(0, 0, 1, 0)
    s = decoy_similarity
    decoy = s * unit(1, 0, 0, 0) + (1 - s * s) ** 0.5 * unit(0, 1, 0, 0)
    feats[:, :, :, :3] = target[None, :, None, None]
    feats[:, :, :, 5:] = decoy[None, :, None, None]
    frames = SimpleNamespace(rgb=torch.zeros(2, 3, H, W), sem=sem,
                             names={0: "grass", TARGET: "water tank", DECOY: "rock"})
    return feats, frames


class BestTauTest(unittest.TestCase):
    def test_keeps_the_object_and_drops_a_decoy(self):
        feats, frames = scene(decoy_similarity=0.62)
        tau, score = calibrate_tau_sim.best_tau(feats, frames, Encoder())
        # From 0.65 to 0.85 the mask is exact; of those, the lowest on the grid.
        self.assertAlmostEqual(tau, 0.65)
        self.assertAlmostEqual(score, 1.0, places=5)

    def test_a_closer_decoy_raises_the_threshold(self):
        feats, frames = scene(decoy_similarity=0.77)
        tau, _ = calibrate_tau_sim.best_tau(feats, frames, Encoder())
        self.assertAlmostEqual(tau, 0.80)

    def test_frames_without_objects_are_refused(self):
        feats, frames = scene(decoy_similarity=0.62)
        frames.sem.zero_()
        with self.assertRaises(SystemExit):
            calibrate_tau_sim.best_tau(feats, frames, Encoder())


if __name__ == "__main__":
    if any(a.startswith("--gtest_output=xml:") for a in sys.argv):
        import rosunit
        rosunit.unitrun("wildos_explorfm", "test_calibrate_tau_sim", BestTauTest)
    else:
        unittest.main()
