"""Exports the real ExploRFM (paper Sec. IV-C, V-B) to the explorfm-v1 contract, for users who have its weights.

C-RADIO-v3-B from the user's RADIO checkout (torch.hub, source="local") and checkpoint, the authors'
f_trav and f_front heads (state dicts of explorfm_lite.Head), and RADIO's SigLIP-2 adaptor: its
summary MLP maps the patch tokens into the text space (phi_align, as RayFronts), its text tower
embeds the queries into an embedding table for EmbeddingTableEncoder. The attention is rewritten
as explicit softmax(QK^T / sqrt(d)) V before tracing, because libtorch 1.13 cannot load
scaled_dot_product_attention; the traced file is reloaded and checked before it is kept.

RADIO is called only through its public API (torch.hub entry "radio_model", .adaptors,
make_preprocessor_external(), .features, the adaptor's head_mlp / feat_mlp, tokenizer and
encode_text); none of its code is in this project (NVIDIA's non-commercial licence).

    export_radio.py --radio-repo RADIO/ --radio-checkpoint c-radio_v3-b.pth.tar --adaptor siglip2-g \\
        --trav-head trav.pth --front-head front.pth --queries "orange flag,water tank" \\
        --height 544 --width 960 --out explorfm_radio.pt --table-out explorfm_radio_table.json
"""
import argparse
import json
import os
import pickle
import re
import subprocess
import sys
import types

import torch
import torch.nn as nn
import torch.nn.functional as F

from .explorfm_lite import Head, metadata
from .write_embedding_table import DEFAULT_PHRASES, write_table

PAPER_DIM = 1152      # D_l, paper Table I
PAPER_TAU_SIM = 0.09  # tau_sim, paper Table I
# Ops that torch >= 2.0 writes and libtorch 1.13 cannot load (SDPA and its fused kernels).
UNSUPPORTED_OPS = re.compile(r"aten::(_?scaled_dot_product\w*)")


class ExportError(RuntimeError):
    pass


# --- RADIO's public API: the only RADIO-specific part --------------------------------------------------------

def load_radio(repo_dir, checkpoint, adaptor_name):
    """C-RADIO from the user's checkout and checkpoint (no download), split by split_radio."""
    radio = torch.hub.load(repo_dir, "radio_model", source="local", version=checkpoint, progress=False,
                           adaptor_names=[adaptor_name])
    return split_radio(radio, adaptor_name)


def split_radio(radio, adaptor_name):
    """(backbone, adaptor, conditioner): the adaptor taken out so radio(x) gives the backbone's
    (summary, features) only, and the input normalisation taken out so the wrapper can hold it."""
    if radio.adaptors is None or adaptor_name not in radio.adaptors:
        raise ExportError(f"the model has no adaptor '{adaptor_name}'")
    adaptor = radio.adaptors[adaptor_name]
    radio.adaptors = None
    conditioner = radio.make_preprocessor_external()
    return radio.float().eval(), adaptor.float().eval(), conditioner  # checkpoints may be half precision


def encode_phrases(adaptor, phrases, chunk=64):
    """The adaptor's SigLIP-2 text tower, L2-normalised: q_goal for each phrase, [n, D]."""
    out = []
    with torch.no_grad():
        for i in range(0, len(phrases), chunk):
            out.append(adaptor.encode_text(adaptor.tokenizer(list(phrases[i:i + chunk]))).float())
    return F.normalize(torch.cat(out), dim=-1)


def align_mlp(adaptor, which):
    """phi_align: the summary MLP (text-aligned; the paper and RayFronts) or the adaptor's feature MLP."""
    return adaptor.head_mlp if which == "summary" else adaptor.feat_mlp


# --- attention without scaled_dot_product_attention -------------------------------------------------------

def explicit_attention(self, x, attn_mask=None, **kwargs):
    """timm's Attention (qkv, q_norm, k_norm, proj) written out: softmax(Q K^T / sqrt(d)) V."""
    if any(v is not None for v in kwargs.values()):
        raise ExportError(f"attention called with {sorted(kwargs)}: explicit_attention does not implement them")
    b, n, _ = x.shape
    heads = self.num_heads
    inner = self.qkv.out_features // 3
    q, k, v = self.qkv(x).reshape(b, n, 3, heads, inner // heads).permute(2, 0, 3, 1, 4).unbind(0)
    q, k = _optional(self, "q_norm")(q), _optional(self, "k_norm")(k)
    logits = (q @ k.transpose(-2, -1)) * getattr(self, "scale", (inner // heads) ** -0.5)
    if attn_mask is not None:
        logits = logits.masked_fill(~attn_mask, float("-inf")) if attn_mask.dtype == torch.bool else logits + attn_mask
    y = _optional(self, "attn_drop")(logits.softmax(dim=-1)) @ v
    y = _optional(self, "norm")(y.transpose(1, 2).reshape(b, n, inner))  # timm's optional scale_norm
    return _optional(self, "proj_drop")(self.proj(y))


def _optional(module, name):
    m = getattr(module, name, None)
    return m if m is not None else nn.Identity()


def patch_attention(model):
    """Gives every attention module of timm's layout (qkv, proj, num_heads) explicit_attention as forward."""
    patched = 0
    for name, m in model.named_modules():
        if not all(hasattr(m, a) for a in ("qkv", "proj", "num_heads")):
            continue
        own = [p for p, _ in m.named_parameters(recurse=False)]
        if own:  # e.g. separate q/v biases: explicit_attention would silently drop them
            raise ExportError(f"attention '{name}' has its own parameters {own} that explicit_attention ignores")
        m.forward = types.MethodType(explicit_attention, m)
        patched += 1
    return patched


def refuse_unsupported_ops(graph_text):
    found = sorted(set(UNSUPPORTED_OPS.findall(graph_text)))
    if found:
        raise ExportError(f"the traced graph uses {found}, which libtorch 1.13 cannot load; "
                          "an attention module was not patched (see patch_attention)")


# --- the authors' heads --------------------------------------------------------------------------------------

def load_head(path, c_in):
    """f_trav / f_front from a state dict of explorfm_lite.Head; widths read from its ConvTranspose weights."""
    try:  # weights only: a pickle from a user could run any code when unpickled in full
        sd = torch.load(path, map_location="cpu", weights_only=True)
    except pickle.UnpicklingError as e:
        raise ExportError(f"{path}: not a plain state dict (tensors, dicts, lists, numbers); refused: {e}")
    for key in ("state_dict", "model"):  # common checkpoint wrappers
        if isinstance(sd, dict) and isinstance(sd.get(key), dict):
            sd = sd[key]
    if not isinstance(sd, dict) or not all(torch.is_tensor(v) for v in sd.values()):
        raise ExportError(f"{path}: not a state dict of tensors")
    sd = {k[len("module."):] if k.startswith("module.") else k: v for k, v in sd.items()}
    widths = []
    while f"blocks.{3 * len(widths)}.weight" in sd and sd[f"blocks.{3 * len(widths)}.weight"].dim() == 4:
        widths.append(sd[f"blocks.{3 * len(widths)}.weight"].shape[1])  # ConvTranspose2d: [in, out, k, k]
    head = Head(c_in, tuple(widths)) if widths else Head(c_in)
    want = head.state_dict()
    missing = sorted(set(want) - set(sd))
    unexpected = sorted(set(sd) - set(want))
    shapes = [f"{k} {tuple(sd[k].shape)}, wanted {tuple(v.shape)}" for k, v in want.items()
              if k in sd and sd[k].shape != v.shape]
    if missing or unexpected or shapes:
        raise ExportError(
            f"{path}: not a head of the paper's shape on {c_in} backbone channels (explorfm_lite.Head: "
            f"{len(widths) or 4} x [ConvTranspose k2 s2, Conv 3x3, ReLU], 1x1 'out'); rename its keys to Head's\n"
            f"  missing keys: {_few(missing)}\n  unexpected keys: {_few(unexpected)}\n  wrong shapes: {_few(shapes)}")
    head.load_state_dict(sd)
    return head.eval()


def _few(items, n=12):
    return ", ".join(items[:n]) + (f", ... ({len(items)} in all)" if len(items) > n else "") if items else "none"


# --- the contract ---------------------------------------------------------------------------------------------

class RadioExploRFM(nn.Module):
    """explorfm-v1 around RADIO: RGB [0, 1] NCHW -> (T_vis, F_vis [B,1,H,W], F_lang [B,D,h/16,w/16])."""

    def __init__(self, radio, align, trav_head, front_head, mean, std, size, patch):
        super().__init__()
        self.radio, self.align = radio, align
        self.trav_head, self.front_head = trav_head, front_head
        self.register_buffer("mean", mean.detach().float().reshape(1, 3, 1, 1).clone())
        self.register_buffer("std", std.detach().float().reshape(1, 3, 1, 1).clone())
        self.size, self.grid = tuple(size), (size[0] // patch, size[1] // patch)

    def forward(self, x):
        hw = (x.shape[2], x.shape[3])
        # The ViT runs at the traced size (its position embeddings are cut for it); other sizes are
        # resized to it, and the maps back to the input (identity at the traced size).
        x = F.interpolate(x, size=self.size, mode="bilinear", align_corners=False)
        tokens = self.radio((x - self.mean) / self.std).features  # [B, h*w, D_b], patch tokens only
        f = tokens.transpose(1, 2).reshape(-1, tokens.shape[2], self.grid[0], self.grid[1])
        lang = self.align(tokens)
        lang = lang.transpose(1, 2).reshape(-1, lang.shape[2], self.grid[0], self.grid[1])
        return self.trav_head(f, hw), self.front_head(f, hw), lang


def reference_input(batch, height, width):
    """A fixed image batch (no randomness), of many colours."""
    i = torch.arange(batch * 3 * height * width, dtype=torch.float32).reshape(batch, 3, height, width)
    return (i * 37.0 + torch.arange(3.0).reshape(1, 3, 1, 1) * 101.0).remainder(256.0) / 255.0


def check_contract(outs, batch, height, width, dim, grid):
    if not isinstance(outs, tuple) or len(outs) != 3:
        raise ExportError("the model does not return (traversability, frontiers, text_feats)")
    for name, m in zip(("traversability", "frontiers"), outs[:2]):
        if tuple(m.shape) != (batch, 1, height, width):
            raise ExportError(f"{name} has shape {tuple(m.shape)}, the contract wants {(batch, 1, height, width)}")
        if not (m.min() >= 0 and m.max() <= 1):
            raise ExportError(f"{name} has values outside [0, 1]")
    if tuple(outs[2].shape) != (batch, dim, *grid) or not torch.isfinite(outs[2]).all():
        raise ExportError(f"text_feats has shape {tuple(outs[2].shape)}, the contract wants {(batch, dim, *grid)}")


def check_close(name, got, want, rtol=1e-4, atol=1e-5):
    for g, w, what in zip(got, want, ("traversability", "frontiers", "text_feats")):
        err = (g - w).abs().max().item()
        if err > atol + rtol * w.abs().max().item():
            raise ExportError(f"{name}: {what} differs by {err:.3g}")


def verify_in(python, path, height, width):
    """Loads the file in another interpreter (e.g. Debian's /usr/bin/python3, torch 1.13) and runs it."""
    code = ("import json, sys, torch; torch.set_grad_enabled(False); m = torch.jit.load(sys.argv[1]); "
            "o = m(torch.rand(1, 3, int(sys.argv[2]), int(sys.argv[3]))); "
            "print(json.dumps({'torch': torch.__version__, 'shapes': [list(t.shape) for t in o]}))")
    r = subprocess.run([python, "-c", code, path, str(height), str(width)], capture_output=True, text=True)
    if r.returncode != 0:
        raise ExportError(f"{python} cannot run {path}:\n{r.stderr.strip()[-2000:]}")
    return json.loads(r.stdout.strip().splitlines()[-1])


def export(radio, adaptor, conditioner, trav_head, front_head, phrases, height, width, out, table_out,
           text_space, backbone="c-radio-v3-b", adaptor_mlp="summary", expect_dim=PAPER_DIM,
           tau_sim=PAPER_TAU_SIM, verify_python=None, batch=3):
    """Everything after loading: heads, wrapper, patch, trace, checks, model file and table.
    Returns the eager wrapper that was traced (attention patched) and the metadata."""
    patch = int(getattr(radio, "patch_size", 16) or 16)
    if height % patch or width % patch:
        raise ExportError(f"--height {height} and --width {width} must be multiples of the patch size {patch}")
    grid = (height // patch, width // patch)
    q_goal = encode_phrases(adaptor, phrases)  # the text tower stays here; it is not traced
    example = reference_input(batch, height, width)
    mean, std = conditioner.norm_mean.reshape(1, 3, 1, 1), conditioner.norm_std.reshape(1, 3, 1, 1)
    with torch.no_grad():
        c_in = radio((example[:1] - mean) / std).features.shape[-1]
    model = RadioExploRFM(radio, align_mlp(adaptor, adaptor_mlp), load_head(trav_head, c_in),
                          load_head(front_head, c_in), mean, std, (height, width), patch).float().eval()
    with torch.no_grad():
        reference = model(example)  # with the model's own attention
        dim = reference[2].shape[1]
        if dim != expect_dim or q_goal.shape[1] != dim:
            raise ExportError(f"the adaptor gives D = {dim} (text tower {q_goal.shape[1]}), expected {expect_dim} "
                              "(paper Table I); pass --expect-dim to export another adaptor")
        patched = patch_attention(model)
        eager = model(example)
        check_close("explicit attention vs the model's own", eager, reference, rtol=1e-3, atol=1e-4)
        traced = torch.jit.trace(model, example, check_trace=False)
    refuse_unsupported_ops(str(traced.inlined_graph))
    meta = metadata(text_space, dim, tau_sim, backbone=backbone)
    meta["stride"] = patch
    part = out + ".part"
    traced.save(part, _extra_files={"explorfm.json": json.dumps(meta)})
    try:
        extra = {"explorfm.json": ""}
        loaded = torch.jit.load(part, _extra_files=extra)
        if json.loads(extra["explorfm.json"]) != meta:
            raise ExportError("the metadata did not survive the round trip")
        refuse_unsupported_ops(str(loaded.inlined_graph))
        with torch.no_grad():
            got = loaded(example)
            check_contract(got, batch, height, width, dim, grid)
            check_close("reloaded TorchScript vs eager", got, eager)
            check_contract(loaded(example[:1]), 1, height, width, dim, grid)  # batch not baked in
            check_contract(loaded(reference_input(1, 4 * patch, 4 * patch)), 1, 4 * patch, 4 * patch, dim, grid)
        other = verify_in(verify_python, part, height, width) if verify_python else None
    except Exception:
        os.remove(part)
        raise
    os.replace(part, out)
    write_table(table_out, text_space, phrases, q_goal)
    print(f"{out}: {patched} attention modules made explicit, traced at {height} x {width}, D = {dim}, "
          f"text space {text_space}" + (f"; runs in {verify_python} (torch {other['torch']})" if other else ""))
    print(f"{table_out}: {len(phrases)} phrases")
    return model, meta


def read_queries(queries, queries_file):
    phrases = [q.strip() for q in (queries or "").split(",")]
    if queries_file:
        with open(queries_file) as f:
            phrases += [line.strip() for line in f if not line.lstrip().startswith("#")]
    phrases = list(dict.fromkeys(p for p in phrases if p))  # unique, in order
    return phrases or list(DEFAULT_PHRASES)


def parse_args(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--radio-repo", required=True, help="the RADIO repository checkout (holds hubconf.py)")
    ap.add_argument("--radio-checkpoint", required=True, help="the C-RADIO-v3-B checkpoint file")
    ap.add_argument("--adaptor", default="siglip2-g", help="RADIO's SigLIP-2 adaptor name (RADIO lists the known ones)")
    ap.add_argument("--adaptor-mlp", choices=("summary", "feature"), default="summary",
                    help="phi_align on the patch tokens: the summary MLP (paper, RayFronts) or the feature MLP")
    ap.add_argument("--trav-head", required=True, help="state dict of f_trav (explorfm_lite.Head's keys)")
    ap.add_argument("--front-head", required=True, help="state dict of f_front")
    ap.add_argument("--queries", default="", help='comma-separated phrases, e.g. "orange flag,water tank"')
    ap.add_argument("--queries-file", help="one phrase a line (# comments); neither: the simulator's names")
    ap.add_argument("--height", type=int, default=544, help="trace height, a multiple of 16 (paper 540 -> 544)")
    ap.add_argument("--width", type=int, default=960, help="trace width, a multiple of 16")
    ap.add_argument("--out", required=True, help="the TorchScript model file")
    ap.add_argument("--table-out", required=True, help="the embedding table (JSON) of the queries")
    ap.add_argument("--text-space", help="name of the text space in both files (default: the adaptor name)")
    ap.add_argument("--backbone", default="c-radio-v3-b")
    ap.add_argument("--expect-dim", type=int, default=PAPER_DIM, help="D the adaptor must give")
    ap.add_argument("--tau-sim", type=float, default=PAPER_TAU_SIM)
    ap.add_argument("--verify-python", help="also load and run the file in this interpreter (e.g. /usr/bin/python3)")
    return ap.parse_args(argv)


def main(argv=None):
    a = parse_args(argv)
    radio, adaptor, conditioner = load_radio(a.radio_repo, a.radio_checkpoint, a.adaptor)
    try:
        export(radio, adaptor, conditioner, a.trav_head, a.front_head, read_queries(a.queries, a.queries_file),
               a.height, a.width, a.out, a.table_out, a.text_space or a.adaptor, backbone=a.backbone,
               adaptor_mlp=a.adaptor_mlp, expect_dim=a.expect_dim, tau_sim=a.tau_sim, verify_python=a.verify_python)
    except ExportError as e:
        sys.exit(f"export_radio: {e}")


if __name__ == "__main__":
    main()
