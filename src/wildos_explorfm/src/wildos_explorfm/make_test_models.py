"""Writes tiny TorchScript models with the ExploRFM contract (and broken ones) for the tests.

The good model needs no training: T_vis is high on green pixels, F_vis on blue ones, and its
text features are the patch mean colour around grey, in a 3-d space "tiny-rgb" whose
embedding table (also written) maps "red" to (1, -1, -1) and so on. Tests can then say
exactly which pixels S_vis must mark.
"""
import argparse
import json
import os

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

STRIDE = 16


class TinyExploRFM(nn.Module):
    def __init__(self, trav_channels=1, scale=1.0, sigmoid=True, nan_patch=False):
        super().__init__()
        self.trav_channels = trav_channels
        self.scale = scale
        self.sigmoid = sigmoid
        self.nan_patch = nan_patch  # one channel of one patch NaN: text_feats not finite

    def forward(self, x):
        r, g, b = x[:, 0:1], x[:, 1:2], x[:, 2:3]
        t = 8.0 * (g - 0.5 * (r + b)) * self.scale
        f = 8.0 * (b - 0.5 * (r + g)) * self.scale
        if self.sigmoid:
            t, f = torch.sigmoid(t), torch.sigmoid(f)
        t = t.repeat(1, self.trav_channels, 1, 1)
        feats = F.avg_pool2d(x - 0.5, STRIDE, STRIDE)
        if self.nan_patch:
            hole = torch.zeros_like(feats)
            hole[:, 1, -1, -1] = float("nan")
            feats = feats + hole
        return t, f, feats


def meta(**over):
    m = {"contract": "explorfm-v1", "backbone": "tiny-colour", "stride": STRIDE, "D": 3,
         "text_space": "tiny-rgb", "tau_sim": 0.5}
    m.update(over)
    return json.dumps(m)


def reference_input():
    # A fixed input both sides can make without files: values from pixel indices.
    h, w = 32, 48
    c, y, x = np.meshgrid(np.arange(3), np.arange(h), np.arange(w), indexing="ij")
    img = ((x * 7 + y * 13 + c * 29) % 256).astype(np.uint8)  # [3,H,W]
    return torch.from_numpy(img.astype(np.float32) / 255.0).unsqueeze(0)


def save(module, path, extra):
    example = torch.rand(3, 3, 64, 96)
    traced = torch.jit.trace(module.eval(), example)
    traced.save(path, _extra_files=extra)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    out = ap.parse_args().out
    os.makedirs(out, exist_ok=True)
    good = TinyExploRFM()
    save(good, os.path.join(out, "tiny_explorfm.pt"), {"explorfm.json": meta()})
    save(TinyExploRFM(trav_channels=2), os.path.join(out, "wrong_shape.pt"), {"explorfm.json": meta()})
    save(TinyExploRFM(scale=4.0, sigmoid=False), os.path.join(out, "out_of_range.pt"),
         {"explorfm.json": meta()})
    save(TinyExploRFM(nan_patch=True), os.path.join(out, "nan_feats.pt"), {"explorfm.json": meta()})
    save(good, os.path.join(out, "wrong_dim.pt"), {"explorfm.json": meta(D=8)})
    save(good, os.path.join(out, "no_metadata.pt"), {})
    with open(os.path.join(out, "corrupt.pt"), "wb") as f:
        f.write(b"PK\x03\x04 this is not a TorchScript archive" * 20)
    # Round trip: the outputs Python gives on the fixed input, as float32 little endian.
    with torch.no_grad():
        t, f, feats = good(reference_input())
    np.concatenate([t.numpy().ravel(), f.numpy().ravel(), feats.numpy().ravel()]).astype("<f4").tofile(
        os.path.join(out, "tiny_reference.f32"))
    table = {"text_space": "tiny-rgb", "D": 3,
             "phrases": {"red": [1, -1, -1], "green": [-1, 1, -1], "blue": [-1, -1, 1],
                         "red thing": [1, -1, -1]}}
    with open(os.path.join(out, "tiny_table.json"), "w") as f:
        json.dump(table, f)
    with open(os.path.join(out, "other_table.json"), "w") as f:
        json.dump({"text_space": "another-space", "D": 3, "phrases": {"red": [1, 0, 0]}}, f)


if __name__ == "__main__":
    main()
