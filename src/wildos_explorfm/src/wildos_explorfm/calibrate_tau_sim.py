"""tau_sim of an ExploRFM model: the threshold of S_vis = cos(text_feats, query) > tau_sim
with the best mean object-mask IoU over the validation frames, each object's mask against
its query in every frame, so that a mask on something else counts wherever it appears (a
false mask far away sends the robot astray as surely as one nearby). Of thresholds within
2 % of the best, the lowest: an untrained paraphrase scores below the name it means.

Two criteria were tried first. A patch F1 over the objects' own frames chose 0.75 for a model
whose features sit on their names' embeddings: above MiniLM's similarity of any paraphrase
to its name (0.73 for "trash bin" and "garbage container"), so only exact names were found.
The IoU within 30 m in the frames that show the object chose 0.55, blind to masks in other
frames: in missions the garbage container's mask then fired on the golf cart.

train_explorfm.py calls best_tau(); on its own this script re-calibrates a model file in
place, e.g. the real model on a user's own labelled frames:
  calibrate_tau_sim.py --model explorfm.pt --data render_dataset_folder
"""
import argparse
import json

import torch

from . import eval_explorfm
from . import explorfm_data
from . import metrics
from . import minilm

TAUS = [i / 100 for i in range(30, 95, 5)]
NEAR_BEST = 0.98  # of the best mean IoU


@torch.no_grad()
def best_tau(feats, frames, encoder, taus=TAUS):
    """(tau, mean IoU): the lowest tau whose mean over the goal objects of the object-mask
    IoU over all frames is within NEAR_BEST of the best."""
    size = tuple(frames.rgb.shape[-2:])
    objects = {name: i for i, name in frames.names.items()
               if i >= explorfm_data.FIRST_OBJECT_ID and (frames.sem == i).any()}
    if not objects:
        raise SystemExit("calibrate_tau_sim: no goal object is seen in the frames")
    queries = {name: encoder.encode([name])[0] for name in objects}
    scores = []
    for tau in taus:
        ious = [metrics.iou(eval_explorfm.s_vis(feats, queries[name], tau, size), frames.sem == i)
                for name, i in objects.items()]
        scores.append(sum(ious) / len(ious))
    best = max(scores)
    k = next(k for k, score in enumerate(scores) if score >= NEAR_BEST * best)
    return taus[k], scores[k]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--model", required=True, help="TorchScript file; its metadata is rewritten")
    ap.add_argument("--data", required=True, help="render_dataset folder")
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()
    torch.set_num_threads(a.threads)
    model, meta = eval_explorfm.load_model(a.model)
    if meta["text_space"] != minilm.SPACE:
        raise SystemExit(f"calibrate_tau_sim: text space {meta['text_space']}, only {minilm.SPACE} runs here")
    frames = explorfm_data.Frames(a.data)
    _, _, feats = eval_explorfm.run(model, frames.rgb)
    tau, score = best_tau(feats, frames, minilm.SentenceEncoder())
    print(f"tau_sim {meta['tau_sim']:.2f} -> {tau:.2f} (mean object-mask IoU {score:.3f})")
    meta["tau_sim"] = tau
    model.save(a.model, _extra_files={"explorfm.json": json.dumps(meta)})


if __name__ == "__main__":
    main()
