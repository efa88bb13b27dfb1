"""Frames written by render_dataset (rgb, safe label, frontier truth, semantics, depth)."""
import json
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F
from PIL import Image

STRIDE = 16
# The oracle widens the truth's 2-3 px frontier band by a disc of 3 % of the image width
# (a model's stride-16 output is a blob, and the scorer opens F_vis); train on the same.
FRONTIER_RADIUS = 0.03
FIRST_OBJECT_ID = 64  # render_dataset's kFirstObjectId: goal objects' semantic ids
OBJECT_PATCH_FRACTION = 0.25  # a patch this much covered by the object is labelled the object


def widen(mask, radius_px):
    """Binary dilation by a disc, [N,1,H,W] float."""
    r = max(1, int(round(radius_px)))
    y, x = torch.meshgrid(torch.arange(-r, r + 1), torch.arange(-r, r + 1), indexing="ij")
    disc = ((x * x + y * y) <= r * r).float()[None, None]
    return (F.conv2d(mask, disc, padding=r) > 0).float()


def load_png(path):
    return np.array(Image.open(path))


class Frames:
    """All frames of a folder as tensors: rgb [N,3,H,W] in [0,1], trav/front [N,1,H,W] in {0,1},
    sem [N,H,W] semantic ids, obj [N,H,W] bool, depth [N,H,W] metres (inf = sky)."""

    def __init__(self, folder):
        folder = Path(folder)
        index = json.loads((folder / "index.json").read_text())
        self.names = {int(k): v for k, v in index["names"].items()}
        self.meta = index["frames"]
        if not self.meta:
            raise SystemExit(f"{folder}: no frames in index.json")
        rgb, trav, front, sem, obj, depth = [], [], [], [], [], []
        for f in self.meta:
            s = folder / f["stem"]
            rgb.append(load_png(f"{s}_rgb.png"))
            trav.append(load_png(f"{s}_trav.png") > 127)
            front.append(load_png(f"{s}_frontier.png") > 127)
            sem.append(load_png(f"{s}_sem.png"))
            obj.append(load_png(f"{s}_object.png") > 127)
            d = load_png(f"{s}_depth.png").astype(np.float32) / 100.0
            depth.append(np.where(d > 0, d, np.inf))
        self.rgb = torch.from_numpy(np.stack(rgb)).permute(0, 3, 1, 2).float() / 255.0
        self.trav = torch.from_numpy(np.stack(trav)).float()[:, None]
        raw = torch.from_numpy(np.stack(front)).float()[:, None]
        self.front = widen(raw, FRONTIER_RADIUS * raw.shape[-1])
        self.sem = torch.from_numpy(np.stack(sem).astype(np.int64))
        self.obj = torch.from_numpy(np.stack(obj))
        self.depth = torch.from_numpy(np.stack(depth))

    def __len__(self):
        return self.rgb.shape[0]

    def patch_labels(self, ids, stride=STRIDE):
        """Per cell of `stride` px, the index into `ids` of its semantic class: the object where
        it covers OBJECT_PATCH_FRACTION of the cell, else the most frequent class. The image is
        padded to a multiple of 16 first, as the backbone does. [N,h,w]."""
        n, h, w = self.sem.shape
        ph, pw = -(-h // STRIDE) * STRIDE, -(-w // STRIDE) * STRIDE
        pad = (0, pw - w, 0, ph - h)
        counts = []
        for i in ids:
            m = (self.sem == i).float()[:, None]
            counts.append(F.avg_pool2d(F.pad(m, pad), stride, stride)[:, 0])
        counts = torch.stack(counts, 1)  # [N,K,h,w]
        labels = counts.argmax(1)
        for k, i in enumerate(ids):
            if i >= FIRST_OBJECT_ID:
                labels = torch.where(counts[:, k] >= OBJECT_PATCH_FRACTION, torch.full_like(labels, k), labels)
        return labels
