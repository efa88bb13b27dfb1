"""Evaluates an exported ExploRFM TorchScript file on render_dataset frames, as the C++ side
loads it (torch.jit.load + the explorfm.json metadata).

Prints JSON: traversability IoU (T_vis > tau_trav against the safe label), frontier F1
(F_vis > tau_front against the widened frontier truth), and the object-mask IoU of S_vis
for each goal object within --max-depth metres, for its own name and for paraphrases
that were never trained on, as given and as read through the model's trained names
(ExploRFMNodelet's ~read_as_trained_names); the classes each object's mask marks most in
all frames (its false positives: a ring fence read as the water tank sends the robot there);
and "lawn" against grass.
"""
import argparse
import json

import torch
import torch.nn.functional as F

from . import explorfm_data
from . import minilm
from .metrics import f1, iou

# The untrained paraphrases.
PARAPHRASES = {"garbage container": "trash bin", "orange flag": "flag"}
TERRAIN_PARAPHRASES = {"grass": "lawn"}


def load_model(path):
    """The TorchScript model and its metadata, as the C++ side reads them."""
    extra = {"explorfm.json": ""}
    model = torch.jit.load(path, _extra_files=extra)
    return model, json.loads(extra["explorfm.json"])


def near_object_frames(d, max_depth):
    """For each goal object of the frames, the frames that show it within max_depth metres."""
    return {obj: [i for i, m in enumerate(d.meta) if m["object"] == obj and d.obj[i].any()
                  and d.depth[i][d.obj[i]].median().item() <= max_depth]
            for obj in sorted({m["object"] for m in d.meta})}


def marked_elsewhere(pred, sem, names, own_id, top=3):
    """{class name: fraction of that class's pixels the mask marks} for the `top` classes it
    marks most, other than the object itself, above 0.5 %."""
    rates = {}
    for i, name in names.items():
        pixels = sem == i
        if i != own_id and pixels.any():
            rates[name] = (pred & pixels).sum().item() / pixels.sum().item()
    worst = sorted(rates.items(), key=lambda kv: -kv[1])[:top]
    return {name: round(rate, 4) for name, rate in worst if rate > 0.005}


@torch.no_grad()
def run(model, rgb, batch=6):
    outs = [model(rgb[i:i + batch]) for i in range(0, rgb.shape[0], batch)]
    return (torch.cat([o[0] for o in outs]), torch.cat([o[1] for o in outs]), torch.cat([o[2] for o in outs]))


def s_vis(feats, q, tau, size):
    cos = torch.einsum("bdhw,d->bhw", F.normalize(feats, dim=1), F.normalize(q, dim=0))
    return F.interpolate((cos > tau).float()[:, None], size=size, mode="nearest")[:, 0] > 0.5


class TrainedNames:
    """Reads a query as its nearest trained name n when it lies nearer to n than any other
    trained name does and passes the ratio test against the second-nearest name (C++:
    TrainedVocabulary); fewer than two names, no reading."""

    READ_RATIO = 0.8

    def __init__(self, encoder, names):
        self.encoder, self.names = encoder, list(names)
        self.unit = F.normalize(encoder.encode(self.names), dim=1) if len(self.names) >= 2 else None
        if self.unit is not None:
            cos = self.unit @ self.unit.T
            self.neighbourhood = cos.fill_diagonal_(-1.0).max(1).values

    def read(self, text):
        """(embedding, the trained name read or None)."""
        q = F.normalize(self.encoder.encode([text])[0], dim=0)
        if self.unit is None:
            return q, None
        (first, second), (best, _) = (self.unit @ q).topk(2)
        in_neighbourhood = first.item() > self.neighbourhood[best].item()
        unambiguous = 1.0 - first.item() < self.READ_RATIO * (1.0 - second.item())
        return (self.unit[best], self.names[best]) if in_neighbourhood and unambiguous else (q, None)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--model", required=True)
    ap.add_argument("--data", required=True, nargs="+", help="render_dataset folders")
    ap.add_argument("--tau-trav", type=float, default=0.9)   # paper Table I, B
    ap.add_argument("--tau-front", type=float, default=0.6)  # paper Table I, B
    ap.add_argument("--max-depth", type=float, default=30.0)
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()
    torch.set_num_threads(a.threads)
    model, meta = load_model(a.model)
    encoder = minilm.SentenceEncoder() if meta["text_space"] == minilm.SPACE else None
    report = {"model": a.model, "metadata": meta, "sets": {}}
    trained = TrainedNames(encoder, meta.get("trained_names", ())) if encoder is not None else None

    def read_iou(feats, text, truth):
        """S_vis's IoU for a query read through the trained names, as the nodelet reads it."""
        q, name = trained.read(text)
        return {"text": text, "read_as": name, "iou": iou(s_vis(feats, q, meta["tau_sim"], size), truth)}

    for folder in a.data:
        d = explorfm_data.Frames(folder)
        t, f, feats = run(model, d.rgb)
        size = tuple(d.rgb.shape[-2:])
        r = {"frames": len(d), "traversability_iou": iou(t > a.tau_trav, d.trav > 0.5),
             "frontier_f1": f1(f > a.tau_front, d.front > 0.5), "objects": {}}
        if encoder is not None:
            for obj, sel in near_object_frames(d, a.max_depth).items():
                if not sel:
                    continue
                own_id = next(i for i, n in d.names.items() if n == obj)
                everywhere = s_vis(feats, encoder.encode([obj])[0], meta["tau_sim"], size)
                res = {"frames": len(sel), "marked_elsewhere": marked_elsewhere(everywhere, d.sem, d.names, own_id)}
                for label, q in [("query", obj), ("paraphrase", PARAPHRASES.get(obj))]:
                    if q is None:
                        continue
                    pred = s_vis(feats[sel], encoder.encode([q])[0], meta["tau_sim"], size)
                    res[label] = {"text": q, "iou": iou(pred, d.obj[sel])}
                    if label == "paraphrase" and trained.names:
                        res["paraphrase_read"] = read_iou(feats[sel], q, d.obj[sel])
                r["objects"][obj] = res
            grass_id = [i for i, n in d.names.items() if n == "grass"]
            if grass_id:
                truth = d.sem == grass_id[0]
                for name, para in TERRAIN_PARAPHRASES.items():
                    pred = s_vis(feats, encoder.encode([para])[0], meta["tau_sim"], size)
                    r.setdefault("terrain", {})[para] = {"truth": name, "iou": iou(pred, truth)}
                    if trained.names:
                        r["terrain"][para + "_read"] = read_iou(feats, para, truth)
        report["sets"][folder] = r
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
