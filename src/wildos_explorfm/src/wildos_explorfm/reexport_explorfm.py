"""Re-exports an ExploRFM-Lite file traced from the training form (ConvTranspose2d heads, as
train_explorfm.py wrote before 2026-12-20) in the inference form of explorfm_lite.export, and
checks that both give the same outputs at two input sizes; optionally adds the trained names
that such files lack. --out is written only once the check passed (through a temporary file
renamed over it), and never over --model."""
import argparse
import json
import os
import tempfile

import torch

from . import explorfm_lite

SIZES = ((144, 256), (270, 480))


def max_difference(a, b, hw):
    x = torch.rand(3, 3, *hw, generator=torch.Generator().manual_seed(0))
    with torch.no_grad():
        return max((p - q).abs().max().item() for p, q in zip(a(x), b(x)))


def rebuild(old, meta):
    """The inference-form model with the training-form file's weights."""
    state = old.state_dict()
    model = explorfm_lite.ExploRFMLite(explorfm_lite.load_backbone(), text_dim=meta["D"],
                                       lang_width=state["lang_head.out.weight"].shape[1])
    model.load_state_dict(state)
    return model


def same_file(a, b):
    return os.path.realpath(a) == os.path.realpath(b) or (
        os.path.exists(a) and os.path.exists(b) and os.path.samefile(a, b))


def reexport(model_path, out, tolerance, trained_names_from=None, rebuild=rebuild, export=explorfm_lite.export):
    """Writes the re-exported model to out if it agrees with model_path within tolerance; raises
    SystemExit, leaving out as it was, if not."""
    if same_file(model_path, out):
        raise SystemExit(f"--out is --model ({model_path}): the original is the only copy; write elsewhere")
    extra = {"explorfm.json": ""}
    old = torch.jit.load(model_path, _extra_files=extra)
    meta = json.loads(extra["explorfm.json"])
    if trained_names_from and "trained_names" not in meta:
        with open(trained_names_from) as f:
            names = json.load(f)["names"]
        meta["trained_names"] = [names[k] for k in sorted(names, key=int)]
    # Beside out, so that the rename is atomic (same file system).
    fd, tmp = tempfile.mkstemp(prefix=".reexport_", suffix=".pt", dir=os.path.dirname(os.path.abspath(out)))
    os.close(fd)
    try:
        new = export(rebuild(old, meta), tmp, meta)
        for hw in SIZES:
            d = max_difference(old, new, hw)
            print(f"{hw[1]} x {hw[0]}: largest output difference {d:.2e}")
            if d > tolerance:
                raise SystemExit(f"the re-exported model differs by {d:.2e} > {tolerance}; {out} not written")
        os.replace(tmp, out)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    print(f"wrote {out}")


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--model", required=True, help="the training-form file")
    ap.add_argument("--out", required=True, help="the inference-form file (not --model)")
    ap.add_argument("--tolerance", type=float, default=1e-4)
    ap.add_argument("--trained-names-from", help="a training set's index.json: its names go into the "
                    "metadata of a file that lacks them (C++: TrainedVocabulary)")
    a = ap.parse_args()
    reexport(a.model, a.out, a.tolerance, a.trained_names_from)


if __name__ == "__main__":
    main()
