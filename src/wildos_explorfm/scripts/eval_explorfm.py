#!/usr/bin/python3
"""Evaluates an exported ExploRFM TorchScript file on render_dataset frames (JSON on stdout).
The code is wildos_explorfm.eval_explorfm; --help lists the options."""
from wildos_explorfm.eval_explorfm import main

if __name__ == "__main__":
    main()
