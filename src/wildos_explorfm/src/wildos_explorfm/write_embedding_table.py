"""Writes an embedding table {text_space, D, phrases} for EmbeddingTableEncoder (C++): the
MiniLM embeddings of the given phrases, or of the simulator's class and object names and
their paraphrases when none are given. A table for another space (SigLIP-2) is written
by the export script of the real model with that model's text encoder."""
import argparse
import json

from . import minilm

DEFAULT_PHRASES = [
    "grass", "dirt", "gravel", "asphalt", "concrete", "sand", "mulch", "water", "bush", "tree", "rock",
    "building", "wall", "fence", "car", "object", "sky", "water tank", "orange flag", "garbage container", "golf cart",
    "sign", "red sign with a logo", "trash bin", "flag", "lawn", "water tower", "small electric car", "signboard",
    "road", "trail",
]


def write_table(path, text_space, phrases, embeddings):
    """The JSON that EmbeddingTableEncoder (text_encoder.cpp) reads; embeddings [n, D], one row per phrase."""
    table = {"text_space": text_space, "D": int(embeddings.shape[1]),
             "phrases": {p: [round(v, 6) for v in e.tolist()] for p, e in zip(phrases, embeddings)}}
    with open(path, "w") as f:
        json.dump(table, f)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", required=True)
    ap.add_argument("phrases", nargs="*")
    a = ap.parse_args()
    phrases = a.phrases or DEFAULT_PHRASES
    write_table(a.out, minilm.SPACE, phrases, minilm.SentenceEncoder().encode(phrases))
    print(f"wrote {len(phrases)} phrases of {minilm.SPACE} to {a.out}")


if __name__ == "__main__":
    main()
