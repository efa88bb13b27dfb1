"""A test fixture for export_radio: a small randomly initialised ViT of C-RADIO-v3-B's shape (patch 16,
class and register tokens, timm's Attention layout, an adaptor with summary and feature MLPs into
D = 1152 and a text tower) behind the part of RADIO's public API that export_radio.py calls, and a
fake RADIO checkout whose hubconf.py serves it to torch.hub.load(source="local").

Written from the API's names only (no RADIO code). Run as a script it exports the fixture through
export_radio.main, as the build does for the C++ test:

    tiny_radio.py --out tiny_radio.pt --table-out tiny_radio_table.json
"""
import argparse
import collections
import os
import tempfile

import torch
import torch.nn as nn
import torch.nn.functional as F

ADAPTOR = "siglip2-tiny"
ARGS = {"embed": 32, "depth": 2, "heads": 2, "registers": 2, "dim": 1152, "pos_grid": 8, "adaptors": [ADAPTOR]}
HEAD_WIDTHS = (8, 8, 8, 8)
QUERIES = "orange flag,water tank,Garbage Container"
CLIP_MEAN, CLIP_STD = (0.48145466, 0.4578275, 0.40821073), (0.26862954, 0.26130258, 0.27577711)

RadioOutput = collections.namedtuple("RadioOutput", ["summary", "features"])


class Attention(nn.Module):
    """timm's layout (qkv, q_norm, k_norm, attn_drop, proj, proj_drop); SDPA where torch has it, as timm."""

    def __init__(self, dim, heads):
        super().__init__()
        self.num_heads, self.head_dim = heads, dim // heads
        self.scale = self.head_dim ** -0.5
        self.qkv = nn.Linear(dim, 3 * dim)
        self.q_norm, self.k_norm = nn.Identity(), nn.Identity()
        self.attn_drop, self.proj, self.proj_drop = nn.Dropout(0.0), nn.Linear(dim, dim), nn.Dropout(0.0)

    def forward(self, x, attn_mask=None):
        b, n, c = x.shape
        q, k, v = self.qkv(x).reshape(b, n, 3, self.num_heads, self.head_dim).permute(2, 0, 3, 1, 4).unbind(0)
        q, k = self.q_norm(q), self.k_norm(k)
        if hasattr(F, "scaled_dot_product_attention"):  # torch >= 2.0: the op libtorch 1.13 cannot load
            y = F.scaled_dot_product_attention(q, k, v, attn_mask=attn_mask)
        else:  # torch 1.13: written differently from explicit_attention, so the patch's check compares something
            y = torch.einsum("bhnm,bhmd->bhnd", torch.einsum("bhnd,bhmd->bhnm", q * self.scale, k).softmax(-1), v)
        return self.proj_drop(self.proj(y.transpose(1, 2).reshape(b, n, c)))


class Block(nn.Module):
    def __init__(self, dim, heads):
        super().__init__()
        self.norm1, self.attn = nn.LayerNorm(dim), Attention(dim, heads)
        self.norm2 = nn.LayerNorm(dim)
        self.mlp = nn.Sequential(nn.Linear(dim, 2 * dim), nn.GELU(), nn.Linear(2 * dim, dim))

    def forward(self, x):
        x = x + self.attn(self.norm1(x))
        return x + self.mlp(self.norm2(x))


class Conditioner(nn.Module):
    def __init__(self):
        super().__init__()
        self.register_buffer("norm_mean", torch.tensor(CLIP_MEAN).view(3, 1, 1))
        self.register_buffer("norm_std", torch.tensor(CLIP_STD).view(3, 1, 1))

    def forward(self, x):
        return (x - self.norm_mean) / self.norm_std


class TextTower(nn.Module):
    def __init__(self, dim):
        super().__init__()
        self.embed, self.out = nn.Embedding(256, 32), nn.Linear(32, dim)

    def forward(self, input_ids):
        mask = (input_ids > 0).float().unsqueeze(-1)
        return self.out((self.embed(input_ids) * mask).sum(1) / mask.sum(1).clamp_min(1.0))


def tokenizer(phrases, length=32):
    """Bytes of the lower-cased phrase, padded with 0 (a stand-in for SigLIP-2's tokenizer)."""
    ids = torch.zeros(len(phrases), length, dtype=torch.long)
    for i, p in enumerate(phrases):
        b = list(p.lower().encode()[:length])
        ids[i, : len(b)] = torch.tensor(b)
    return {"input_ids": ids}


class Adaptor(nn.Module):
    def __init__(self, embed, dim):
        super().__init__()
        self.head_mlp = nn.Sequential(nn.Linear(embed, 64), nn.GELU(), nn.Linear(64, dim))  # summary space
        self.feat_mlp = nn.Sequential(nn.Linear(embed, 64), nn.GELU(), nn.Linear(64, dim))
        self.text_model = TextTower(dim)
        self.tokenizer = tokenizer

    def encode_text(self, text, normalize=False):
        t = self.text_model(text["input_ids"])
        return F.normalize(t, dim=-1) if normalize else t


class TinyRadio(nn.Module):
    def __init__(self, args, adaptor_names=()):
        super().__init__()
        e = args["embed"]
        self.patch_size, self.num_prefix = 16, 1 + args["registers"]
        self.input_conditioner = Conditioner()
        self.patch_embed = nn.Conv2d(3, e, 16, 16)
        self.pos_embed = nn.Parameter(0.02 * torch.randn(1, e, args["pos_grid"], args["pos_grid"]))
        self.prefix = nn.Parameter(0.02 * torch.randn(1, self.num_prefix, e))  # class token + registers
        self.blocks = nn.ModuleList(Block(e, args["heads"]) for _ in range(args["depth"]))
        self.norm = nn.LayerNorm(e)
        self.adaptors = nn.ModuleDict({n: Adaptor(e, args["dim"]) for n in adaptor_names})

    def make_preprocessor_external(self):
        cond, self.input_conditioner = self.input_conditioner, nn.Identity()
        return cond

    def forward(self, x):
        x = self.patch_embed(self.input_conditioner(x))
        x = x + F.interpolate(self.pos_embed, size=x.shape[2:], mode="bilinear", align_corners=False)
        x = torch.cat([self.prefix.expand(x.shape[0], -1, -1), x.flatten(2).transpose(1, 2)], dim=1)
        for blk in self.blocks:
            x = blk(x)
        x = self.norm(x)
        out = RadioOutput(x[:, 0], x[:, self.num_prefix:])
        if self.adaptors is None:
            return out
        res = {"backbone": out}
        for n, a in self.adaptors.items():
            res[n] = RadioOutput(a.head_mlp(out.summary), a.feat_mlp(out.features))
        return res


def radio_model(version="", progress=True, adaptor_names=None, **kwargs):
    """The hub entry: version is the checkpoint file, as RADIO's accepts one."""
    chk = torch.load(version, map_location="cpu")
    names = [adaptor_names] if isinstance(adaptor_names, str) else list(adaptor_names or [])
    for n in names:
        if n not in chk["args"]["adaptors"]:
            raise ValueError(f"Unable to find the specified adaptor name. Known names: {chk['args']['adaptors']}")
    model = TinyRadio(chk["args"], chk["args"]["adaptors"])
    model.load_state_dict(chk["state_dict"])
    model.adaptors = nn.ModuleDict({n: model.adaptors[n] for n in names})
    return model


def make_fixture(directory, seed=0):
    """Writes a fake RADIO checkout, a checkpoint and two head state dicts; returns their paths."""
    torch.manual_seed(seed)
    repo = os.path.join(directory, "RADIO")
    os.makedirs(repo, exist_ok=True)
    with open(os.path.join(repo, "hubconf.py"), "w") as f:
        # torch.hub imports it in this process, where the package is already importable.
        f.write("from wildos_explorfm.tiny_radio import radio_model  # noqa\n")
    paths = {"repo": repo, "checkpoint": os.path.join(directory, "tiny-radio.pth.tar"),
             "trav": os.path.join(directory, "trav_head.pth"), "front": os.path.join(directory, "front_head.pth")}
    torch.save({"args": ARGS, "state_dict": TinyRadio(ARGS, ARGS["adaptors"]).state_dict()}, paths["checkpoint"])
    from .explorfm_lite import Head
    torch.save(Head(ARGS["embed"], HEAD_WIDTHS).state_dict(), paths["trav"])
    torch.save({"state_dict": {"module." + k: v for k, v in Head(ARGS["embed"], HEAD_WIDTHS).state_dict().items()}},
               paths["front"])  # wrapped and prefixed, as training scripts often save
    return paths


def export_argv(paths, out, table_out, height=64, width=96):
    return ["--radio-repo", paths["repo"], "--radio-checkpoint", paths["checkpoint"], "--adaptor", ADAPTOR,
            "--trav-head", paths["trav"], "--front-head", paths["front"], "--queries", QUERIES,
            "--height", str(height), "--width", str(width), "--out", out, "--table-out", table_out,
            "--backbone", "tiny-radio-vit", "--text-space", ADAPTOR]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True)
    ap.add_argument("--table-out", required=True)
    a = ap.parse_args()
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    torch.set_num_threads(1)
    from . import export_radio
    with tempfile.TemporaryDirectory() as d:
        export_radio.main(export_argv(make_fixture(d), a.out, a.table_out))


if __name__ == "__main__":
    main()
