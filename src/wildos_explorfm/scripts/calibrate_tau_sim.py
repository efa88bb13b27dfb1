#!/usr/bin/python3
"""tau_sim of an ExploRFM model: the threshold of S_vis = cos(text_feats, query) > tau_sim
with the best mean object-mask IoU over the goal objects seen within 30 m in validation
frames, the masks the triangulation acts on.

A patch F1 over all depths (the first criterion) chose 0.75 for a model whose features sit
on their names' embeddings: above MiniLM's similarity of any paraphrase to its name (0.73
for "trash bin" and "garbage container"), so that only the exact names were found.

train_explorfm.py calls best_tau(); on its own this script re-calibrates a model file in
place, e.g. the real model on a user's own labelled frames:
  calibrate_tau_sim.py --model explorfm.pt --data render_dataset_folder
"""
import argparse
import json

import torch

import eval_explorfm
import explorfm_data
import minilm

TAUS = [i / 100 for i in range(30, 95, 5)]
MAX_DEPTH = 30.0  # [m]


@torch.no_grad()
def best_tau(feats, frames, encoder, taus=TAUS, max_depth=MAX_DEPTH):
    """(tau, mean IoU) maximising the mean over objects of the object-mask IoU within max_depth."""
    size = tuple(frames.rgb.shape[-2:])
    near = {obj: sel for obj, sel in eval_explorfm.near_object_frames(frames, max_depth).items() if sel}
    if not near:
        raise SystemExit("calibrate_tau_sim: no goal object within %.0f m in the frames" % max_depth)
    queries = {obj: encoder.encode([obj])[0] for obj in near}
    best = (taus[0], -1.0)
    for tau in taus:
        ious = [eval_explorfm.iou(eval_explorfm.s_vis(feats[sel], queries[obj], tau, size), frames.obj[sel])
                for obj, sel in near.items()]
        score = sum(ious) / len(ious)
        if score > best[1]:
            best = (tau, score)
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--model", required=True, help="TorchScript file; its metadata is rewritten")
    ap.add_argument("--data", required=True, help="render_dataset folder")
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()
    torch.set_num_threads(a.threads)
    extra = {"explorfm.json": ""}
    model = torch.jit.load(a.model, _extra_files=extra)
    meta = json.loads(extra["explorfm.json"])
    if meta["text_space"] != minilm.SPACE:
        raise SystemExit(f"calibrate_tau_sim: text space {meta['text_space']}, only {minilm.SPACE} runs here")
    frames = explorfm_data.Frames(a.data)
    _, _, feats = eval_explorfm.run(model, frames.rgb)
    tau, score = best_tau(feats, frames, minilm.SentenceEncoder())
    print(f"tau_sim {meta['tau_sim']:.2f} -> {tau:.2f} (mean object IoU within {MAX_DEPTH:.0f} m: {score:.2f})")
    meta["tau_sim"] = tau
    model.save(a.model, _extra_files={"explorfm.json": json.dumps(meta)})


if __name__ == "__main__":
    main()
