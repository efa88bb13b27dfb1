"""Trains ExploRFM-Lite's heads on render_dataset frames and exports the TorchScript model.

Losses and optimiser per the paper's table (Sec. V-B, Table I F): BCE for f_trav, weighted
BCE (positive weight 4) for f_front, Adam, batch 8; the learning rate is 1e-3 rather than the
paper's 5e-5, since these heads start from scratch on a few hundred frames; the language head
is fitted to the MiniLM embeddings of the patch's class or object name: a softmax over the
names, as CLIP-style heads are, which only separates the names, plus a cosine term that puts
each feature on its name's embedding, so that a paraphrase never trained on ("trash bin")
scores what MiniLM says it is similar to. The learning rate decays on a cosine schedule (a
constant one let the language loss jump late in training). The backbone is frozen, so its
features are computed once. tau_sim is calibrated on the validation frames
(calibrate_tau_sim.py) and written into the file; the traversability head's output bias is
calibrated there too, so that T_vis > tau_trav (0.9) is the best IoU, and with --front-bias the
frontier head's, so that F_vis > tau_front (0.6) is the best F1 (calibrate_head_bias.py).
"""
import argparse
import json
import time

import torch
import torch.nn.functional as F

from . import calibrate_head_bias
from . import calibrate_tau_sim
from . import explorfm_data
from . import explorfm_lite
from . import minilm

TEMPERATURE = 0.07
OBJECT_WEIGHT = 5.0  # object patches are rare and are what queries ask for


@torch.no_grad()
def backbone_features(model, rgb, batch=16):
    """The backbone's taps (stride 4, 8, 16) of every frame, computed once."""
    parts = [model.features(rgb[i:i + batch]) for i in range(0, rgb.shape[0], batch)]
    return tuple(torch.cat(level) for level in zip(*parts))


def losses(model, feats, trav, front, labels, name_emb, weights, size):
    t, f, lang = model.heads(feats, size)
    l_trav = F.binary_cross_entropy(t, trav)
    # Weighted BCE: frontier pixels count 4 times (paper: positive class weight 4).
    w = 1.0 + 3.0 * front
    l_front = F.binary_cross_entropy(f, front, weight=w)
    lang = F.normalize(lang, dim=1)
    logits = torch.einsum("bdhw,kd->bkhw", lang, name_emb) / TEMPERATURE
    l_lang = F.cross_entropy(logits, labels, weight=weights)
    # 1 - cos(feature, its name's embedding), with the same class weights as the softmax.
    cos = torch.einsum("bdhw,bdhw->bhw", lang, name_emb[labels].permute(0, 3, 1, 2))
    w = weights[labels]
    l_align = ((1.0 - cos) * w).sum() / w.sum()
    return l_trav, l_front, l_lang, l_align


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--train", required=True, help="render_dataset folder")
    ap.add_argument("--val", required=True, help="render_dataset folder for tau_sim and the report")
    ap.add_argument("--out", required=True, help="TorchScript file to write")
    ap.add_argument("--epochs", type=int, default=24)
    ap.add_argument("--batch", type=int, default=8)
    ap.add_argument("--lr", type=float, default=1e-3)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--lang-width", type=int, default=64, help="channels of the language head's blocks")
    ap.add_argument("--front-bias", action="store_true",
                    help="calibrate the frontier head's bias so that F_vis > 0.6 gives the best F1 on val")
    a = ap.parse_args()
    torch.manual_seed(a.seed)
    torch.set_num_threads(a.threads)

    t0 = time.time()
    train, val = explorfm_data.Frames(a.train), explorfm_data.Frames(a.val)
    names = dict(train.names)
    names.update(val.names)
    ids = sorted(names)
    encoder = minilm.SentenceEncoder()
    name_emb = encoder.encode([names[i] for i in ids])
    weights = torch.tensor([OBJECT_WEIGHT if i >= explorfm_data.FIRST_OBJECT_ID else 1.0 for i in ids])
    model = explorfm_lite.ExploRFMLite(explorfm_lite.load_backbone(), text_dim=minilm.DIM, lang_width=a.lang_width)
    feats = backbone_features(model, train.rgb)
    val_feats = backbone_features(model, val.rgb)
    labels = train.patch_labels(ids, explorfm_lite.SkipLanguageHead.LANG_STRIDE)
    size = tuple(train.rgb.shape[-2:])
    print(f"data: {len(train)} train / {len(val)} val frames {size}, {len(ids)} names, features "
          f"{[tuple(f.shape) for f in feats]} in {time.time() - t0:.0f} s", flush=True)

    params = [p for p in model.parameters() if p.requires_grad]
    opt = torch.optim.Adam(params, lr=a.lr)
    steps = a.epochs * -(-len(train) // a.batch)
    schedule = torch.optim.lr_scheduler.CosineAnnealingLR(opt, T_max=steps)
    model.train()
    for epoch in range(a.epochs):
        perm = torch.randperm(len(train))
        total = [0.0, 0.0, 0.0, 0.0]
        for s in range(0, len(train), a.batch):
            b = perm[s:s + a.batch]
            parts = losses(model, tuple(f[b] for f in feats), train.trav[b], train.front[b], labels[b],
                           name_emb, weights, size)
            opt.zero_grad()
            sum(parts).backward()
            opt.step()
            schedule.step()
            total = [x + p.item() * len(b) for x, p in zip(total, parts)]
        n = len(train)
        print(f"epoch {epoch + 1}/{a.epochs}: BCE trav {total[0] / n:.4f}, wBCE front {total[1] / n:.4f}, "
              f"lang {total[2] / n:.4f}, align {total[3] / n:.4f} ({time.time() - t0:.0f} s)", flush=True)

    model.eval()
    with torch.no_grad():
        val_trav, val_front, val_lang = model.heads(val_feats, size)
    tau_sim, score = calibrate_tau_sim.best_tau(val_lang, val, encoder)
    print(f"tau_sim {tau_sim:.2f} (mean object-mask IoU {score:.3f} on val)")
    bias, t, trav_iou = calibrate_head_bias.trav_bias(val_trav, val.trav > 0.5)
    with torch.no_grad():
        model.trav_head.out.bias += bias
    print(f"traversability bias {bias:+.2f}: T_vis > 0.9 now selects what > {t} did (IoU {trav_iou:.3f} on val)")
    if a.front_bias:
        bias, t, f1 = calibrate_head_bias.front_bias(val_front, val.front > 0.5)
        with torch.no_grad():
            model.front_head.out.bias += bias
        print(f"frontier bias {bias:+.2f}: F_vis > 0.6 now selects what > {t} did (F1 {f1:.3f} on val)")
    meta = explorfm_lite.metadata(minilm.SPACE, minilm.DIM, tau_sim, [names[i] for i in ids])
    explorfm_lite.export(model, a.out, meta, example_hw=size)
    print(f"wrote {a.out} ({json.dumps(meta)}) after {time.time() - t0:.0f} s")


if __name__ == "__main__":
    main()
