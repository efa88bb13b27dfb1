#!/usr/bin/python3
"""Writes a MiniLM embedding table for EmbeddingTableEncoder (C++).
The code is wildos_explorfm.write_embedding_table; --help lists the options."""
from wildos_explorfm.write_embedding_table import main

if __name__ == "__main__":
    main()
