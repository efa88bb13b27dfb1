#!/usr/bin/python3
"""reexport_explorfm.py never loses the original: --out == --model is refused, and a re-export
outside the tolerance leaves --out as it was (no half-written or temporary file). Stand-in models
(a traced pair of outputs) replace ExploRFM-Lite, whose backbone lives in the training venv. Plain
unittest on Debian's python3-torch; under ctest it writes JUnit XML through rosunit
(--gtest_output=xml:FILE)."""
import json
import os
import sys
import tempfile
import unittest

import torch
import torch.nn as nn

from wildos_explorfm import reexport_explorfm


class TwoMaps(nn.Module):
    def __init__(self, offset=0.0):
        super().__init__()
        self.conv = nn.Conv2d(3, 2, 1)
        self.offset = offset

    def forward(self, x):
        y = self.conv(x) + self.offset
        return y[:, :1], y[:, 1:]


def save(module, path, meta):
    traced = torch.jit.trace(module.eval(), torch.rand(1, 3, 8, 8))
    traced.save(path, _extra_files={"explorfm.json": json.dumps(meta)})
    return torch.jit.load(path)


def rebuild_with(offset):
    """A rebuild that gives the old weights plus an output offset (0: a faithful re-export)."""
    def rebuild(old, meta):
        m = TwoMaps(offset)
        m.load_state_dict(old.state_dict())
        return m
    return rebuild


class ReexportTest(unittest.TestCase):
    def setUp(self):
        torch.manual_seed(0)
        self.tmp = tempfile.TemporaryDirectory()
        self.addCleanup(self.tmp.cleanup)
        self.model = self.path("old.pt")
        save(TwoMaps(), self.model, {"D": 4})
        with open(self.model, "rb") as f:
            self.original = f.read()

    def path(self, name):
        return os.path.join(self.tmp.name, name)

    def run_reexport(self, out, offset):
        reexport_explorfm.reexport(self.model, out, 1e-4, rebuild=rebuild_with(offset), export=save)

    def test_out_equal_to_model_is_refused(self):
        for out in (self.model, os.path.join(self.tmp.name, ".", "old.pt")):
            with self.assertRaisesRegex(SystemExit, "--out is --model"):
                self.run_reexport(out, 0.0)
        os.symlink(self.model, self.path("link.pt"))
        with self.assertRaisesRegex(SystemExit, "--out is --model"):
            self.run_reexport(self.path("link.pt"), 0.0)
        with open(self.model, "rb") as f:
            self.assertEqual(f.read(), self.original)

    def test_a_model_outside_the_tolerance_writes_nothing(self):
        out = self.path("new.pt")
        with open(out, "wb") as f:
            f.write(b"the previous export")
        with self.assertRaisesRegex(SystemExit, "not written"):
            self.run_reexport(out, 0.5)
        with open(out, "rb") as f:
            self.assertEqual(f.read(), b"the previous export")
        self.assertEqual(sorted(os.listdir(self.tmp.name)), ["new.pt", "old.pt"])  # no temporary file left

    def test_a_faithful_model_is_written(self):
        out = self.path("new.pt")
        self.run_reexport(out, 0.0)
        x = torch.rand(1, 3, 16, 16)
        for a, b in zip(torch.jit.load(out)(x), torch.jit.load(self.model)(x)):
            self.assertLess((a - b).abs().max().item(), 1e-6)
        self.assertEqual(sorted(os.listdir(self.tmp.name)), ["new.pt", "old.pt"])


if __name__ == "__main__":
    if any(a.startswith("--gtest_output=xml:") for a in sys.argv):
        import rosunit
        rosunit.unitrun("wildos_explorfm", "test_reexport_explorfm", ReexportTest)
    else:
        unittest.main()
