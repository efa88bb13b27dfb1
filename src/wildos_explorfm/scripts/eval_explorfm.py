#!/usr/bin/python3
"""Evaluates an exported ExploRFM TorchScript file on render_dataset frames, as the C++ side
loads it (torch.jit.load + the explorfm.json metadata).

Prints JSON: traversability IoU (T_vis > tau_trav against the safe label), frontier F1
(F_vis > tau_front against the widened frontier truth), and the object-mask IoU of S_vis
for each goal object within --max-depth metres, for its own name and for paraphrases
that were never trained on; and "lawn" against grass.
"""
import argparse
import json

import torch
import torch.nn.functional as F

import explorfm_data
import minilm

# The untrained paraphrases.
PARAPHRASES = {"garbage container": "trash bin", "orange flag": "flag"}
TERRAIN_PARAPHRASES = {"grass": "lawn"}


def iou(pred, truth):
    inter = (pred & truth).sum().item()
    union = (pred | truth).sum().item()
    return inter / union if union else float("nan")


def f1(pred, truth):
    tp = (pred & truth).sum().item()
    return 2 * tp / max(1, 2 * tp + (pred & ~truth).sum().item() + (~pred & truth).sum().item())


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


@torch.no_grad()
def run(model, rgb, batch=6):
    outs = [model(rgb[i:i + batch]) for i in range(0, rgb.shape[0], batch)]
    return (torch.cat([o[0] for o in outs]), torch.cat([o[1] for o in outs]), torch.cat([o[2] for o in outs]))


def s_vis(feats, q, tau, size):
    cos = torch.einsum("bdhw,d->bhw", F.normalize(feats, dim=1), F.normalize(q, dim=0))
    return F.interpolate((cos > tau).float()[:, None], size=size, mode="nearest")[:, 0] > 0.5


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
                res = {"frames": len(sel)}
                for label, q in [("query", obj), ("paraphrase", PARAPHRASES.get(obj))]:
                    if q is None:
                        continue
                    pred = s_vis(feats[sel], encoder.encode([q])[0], meta["tau_sim"], size)
                    res[label] = {"text": q, "iou": iou(pred, d.obj[sel])}
                r["objects"][obj] = res
            grass_id = [i for i, n in d.names.items() if n == "grass"]
            if grass_id:
                truth = d.sem == grass_id[0]
                for name, para in TERRAIN_PARAPHRASES.items():
                    pred = s_vis(feats, encoder.encode([para])[0], meta["tau_sim"], size)
                    r.setdefault("terrain", {})[para] = {"truth": name, "iou": iou(pred, truth)}
        report["sets"][folder] = r
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
