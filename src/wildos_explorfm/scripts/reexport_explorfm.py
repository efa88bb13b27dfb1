#!/usr/bin/env python3
"""Re-exports an ExploRFM-Lite file traced from the training form (ConvTranspose2d heads, as
train_explorfm.py wrote before 2026-12-20) in the inference form of explorfm_lite.export, and
checks that both give the same outputs at two input sizes; optionally adds the trained names
that such files lack."""
import argparse
import json

import torch

import explorfm_lite


def max_difference(a, b, hw):
    x = torch.rand(3, 3, *hw, generator=torch.Generator().manual_seed(0))
    with torch.no_grad():
        return max((p - q).abs().max().item() for p, q in zip(a(x), b(x)))


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--model", required=True, help="the training-form file")
    ap.add_argument("--out", required=True)
    ap.add_argument("--tolerance", type=float, default=1e-4)
    ap.add_argument("--trained-names-from", help="a training set's index.json: its names go into the "
                    "metadata of a file that lacks them (C++: TrainedVocabulary)")
    a = ap.parse_args()
    extra = {"explorfm.json": ""}
    old = torch.jit.load(a.model, _extra_files=extra)
    meta = json.loads(extra["explorfm.json"])
    if a.trained_names_from and "trained_names" not in meta:
        with open(a.trained_names_from) as f:
            names = json.load(f)["names"]
        meta["trained_names"] = [names[k] for k in sorted(names, key=int)]
    state = old.state_dict()
    model = explorfm_lite.ExploRFMLite(explorfm_lite.load_backbone(), text_dim=meta["D"],
                                       lang_width=state["lang_head.out.weight"].shape[1])
    model.load_state_dict(state)
    new = explorfm_lite.export(model, a.out, meta)
    for hw in ((144, 256), (270, 480)):
        d = max_difference(old, new, hw)
        print(f"{hw[1]} x {hw[0]}: largest output difference {d:.2e}")
        if d > a.tolerance:
            raise SystemExit(f"the re-exported model differs by {d:.2e} > {a.tolerance}")
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
