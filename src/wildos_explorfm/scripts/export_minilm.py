#!/usr/bin/python3
"""Exports the MiniLM sentence encoder to TorchScript for the C++ MiniLMEncoder.
The code is wildos_explorfm.export_minilm; --help lists the options."""
from wildos_explorfm.export_minilm import main

if __name__ == "__main__":
    main()
