"""Writes test/data/wordpiece_reference.json: token ids of a set of phrases from the reference
tokenizer (Hugging Face `tokenizers` on all-MiniLM-L6-v2's tokenizer.json), plus the part of
the vocabulary that WordPiece can reach on them, so the C++ test needs no 230 kB vocab.

The part kept is every piece the greedy longest-match tries for each word (all substrings,
## for non-initial ones) that is in the vocabulary: on these phrases the result is the same
as with the whole vocabulary. Run in the training venv (pip install --no-deps tokenizers).
"""
import argparse
import json

from tokenizers import Tokenizer

from . import minilm

PHRASES = [
    "water tank", "orange flag", "garbage container", "golf cart", "sign", "trash bin", "lawn",
    "Orange  FLAG", "the red car, parked near the fence!", "a tree-lined dirt road", "rock-bed",
    "concrete pavement & asphalt", "mulch", "café sign", "naïve résumé", "xylophonist's unbelievably",
    "water-tank #3", "golf_cart", "  leading and trailing spaces  ", "sandbags", "bushes?", "",
]


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    d = minilm.model_dir()
    ref = Tokenizer.from_file(str(d / "tokenizer.json"))
    ref.no_padding()
    ref.no_truncation()
    ours = minilm.WordPiece(d / "vocab.txt")
    cases, keep = [], {"[CLS]", "[SEP]", "[UNK]", "[PAD]"}
    for p in PHRASES:
        ids = ref.encode(p).ids
        if ids != ours.ids(p):
            raise SystemExit(f"the Python WordPiece differs from the reference on {p!r}")
        cases.append({"text": p, "ids": ids})
        for word in ours.basic(p):
            for s in range(len(word)):
                for e in range(s + 1, len(word) + 1):
                    piece = ("##" if s else "") + word[s:e]
                    if piece in ours.vocab:
                        keep.add(piece)
    vocab = {t: ours.vocab[t] for t in sorted(keep)}
    with open(a.out, "w", encoding="utf-8") as f:
        json.dump({"source": "all-MiniLM-L6-v2 tokenizer.json via tokenizers", "vocab": vocab, "cases": cases},
                  f, ensure_ascii=False, indent=0)
    print(f"wrote {len(cases)} cases and {len(vocab)} vocabulary entries to {a.out}")


if __name__ == "__main__":
    main()
