#!/usr/bin/python3
"""explorfm_lite.ExploRFMLite keeps its backbone frozen from the moment it is built: the
features train_explorfm.py caches before any train() call are the ones the exported model
computes, and computing them moves no BatchNorm statistic (until 2026-12-21 they were taken
with batch statistics). A small stand-in backbone with BatchNorms gives the taps, so the test
needs no EfficientNet weights. Under ctest it writes JUnit XML through rosunit
(--gtest_output=xml:FILE)."""
import unittest

import torch
import torch.nn as nn

from wildos_explorfm import explorfm_lite


class StandInBackbone(nn.Module):
    """Conv + BatchNorm stages to the Lite taps: 24 ch at stride 4, 40 at 8, 112 at 16."""

    def __init__(self):
        super().__init__()
        chans = (3, 24, 40, explorfm_lite.BACKBONE_CHANNELS)
        self.stages = nn.ModuleList(
            nn.Sequential(nn.Conv2d(c_in, c_out, 3, stride=4 if i == 0 else 2, padding=1), nn.BatchNorm2d(c_out))
            for i, (c_in, c_out) in enumerate(zip(chans[:-1], chans[1:])))
        # Running statistics unlike any batch's, as pretrained ones are for rendered frames.
        for s in self.stages:
            s[1].running_mean.fill_(0.3)
            s[1].running_var.fill_(4.0)

    def forward(self, x):
        taps = []
        for s in self.stages:
            x = s(x)
            taps.append(x)
        return tuple(taps)


def running_stats(model):
    return [t.clone() for m in model.modules() if isinstance(m, nn.BatchNorm2d)
            for t in (m.running_mean, m.running_var)]


class FrozenBackboneTest(unittest.TestCase):
    def setUp(self):
        torch.manual_seed(1)
        self.model = explorfm_lite.ExploRFMLite(StandInBackbone(), text_dim=8, lang_width=16)
        self.rgb = torch.rand(4, 3, 64, 96)

    def test_features_before_train_are_the_exported_models(self):
        before = running_stats(self.model)
        with torch.no_grad():
            cached = self.model.features(self.rgb)  # as train_explorfm.backbone_features, first
            self.model.train()
            in_training = self.model.features(self.rgb)
            self.model.eval()
            exported = self.model.features(self.rgb)
        for a, b, c in zip(cached, in_training, exported):
            self.assertTrue(torch.equal(a, c))
            self.assertTrue(torch.equal(b, c))
        for a, b in zip(before, running_stats(self.model)):
            self.assertTrue(torch.equal(a, b))

    def test_the_heads_on_cached_features_give_the_models_output(self):
        with torch.no_grad():
            cached = self.model.features(self.rgb)
            self.model.eval()
            whole = self.model(self.rgb)
            parts = self.model.heads(cached, tuple(self.rgb.shape[-2:]))
        for a, b in zip(whole, parts):
            self.assertTrue(torch.equal(a, b))


if __name__ == "__main__":
    import rosunit
    rosunit.unitrun("wildos_explorfm", "test_explorfm_lite", FrozenBackboneTest)
