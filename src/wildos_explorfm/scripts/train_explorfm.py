#!/usr/bin/python3
"""Trains ExploRFM-Lite's heads on render_dataset frames and exports the TorchScript model.
The code is wildos_explorfm.train_explorfm; --help lists the options."""
from wildos_explorfm.train_explorfm import main

if __name__ == "__main__":
    main()
