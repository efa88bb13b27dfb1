#!/usr/bin/python3
"""Writes test/data/wordpiece_reference.json from the reference tokenizer.
The code is wildos_explorfm.make_wordpiece_reference; --help lists the options."""
from wildos_explorfm.make_wordpiece_reference import main

if __name__ == "__main__":
    main()
