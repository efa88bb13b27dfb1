"""Exports the MiniLM sentence encoder to TorchScript for the C++ MiniLMEncoder.

The file: forward(ids int64 [1,N], mask float [1,N]) -> unit embedding [1,384], traced
(plain attention, loads in libtorch 1.13), with _extra_files text_encoder.json
{text_space, D, max_len} and vocab.txt, so one file is the whole encoder.
--tiny writes a randomly initialised 2-layer model with the reduced vocabulary of the
tokenizer test, a few hundred kB, for the C++ round-trip test.
"""
import argparse
import json

import torch

from . import minilm


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", required=True)
    ap.add_argument("--tiny-vocab", help="wordpiece_reference.json: write the tiny test model")
    ap.add_argument("--reference", nargs="+", help="also write the embeddings of these phrases to OUT.json")
    a = ap.parse_args()
    if a.tiny_vocab:
        torch.manual_seed(0)
        ref = json.load(open(a.tiny_vocab, encoding="utf-8"))
        vocab_size = max(ref["vocab"].values()) + 1
        model = minilm.MiniLM(vocab=vocab_size, d=16, layers=2, max_pos=128)
        for layer in model.encoder.layer:
            layer.heads = 2
        # Only the rows of the kept tokens matter; vocab.txt lists the kept ones at their ids.
        lines = [""] * vocab_size
        for tok, i in ref["vocab"].items():
            lines[i] = tok
        # Ids without a token get a line of their own ([unused-N], as BERT's vocab names
        # such rows), so that line n of vocab.txt is still id n.
        vocab_text = "\n".join(t if t else f"[unused-{i}]" for i, t in enumerate(lines)) + "\n"
        space, dim = "tiny-minilm", 16
        tokenizer = minilm.WordPiece.__new__(minilm.WordPiece)
        tokenizer.vocab, tokenizer.max_chars = ref["vocab"], 100
    else:
        enc = minilm.SentenceEncoder()
        model, tokenizer = enc.model, enc.tokenizer
        vocab_text = (minilm.model_dir() / "vocab.txt").read_text(encoding="utf-8")
        space, dim = minilm.SPACE, minilm.DIM
    model.eval()
    ids = torch.tensor([tokenizer.ids("an example query")])
    with torch.no_grad():
        traced = torch.jit.trace(model, (ids, torch.ones(ids.shape, dtype=torch.float32)))
    meta = {"text_space": space, "D": dim, "max_len": 128}
    traced.save(a.out, _extra_files={"text_encoder.json": json.dumps(meta), "vocab.txt": vocab_text})
    if a.reference:
        phrases = a.reference
        out = {}
        with torch.no_grad():
            for p in phrases:
                i = torch.tensor([tokenizer.ids(p)])
                out[p] = model(i, torch.ones(i.shape))[0].tolist()
        json.dump(out, open(a.out + ".json", "w"))
    print(f"wrote {a.out} ({json.dumps(meta)})")


if __name__ == "__main__":
    main()
