#!/usr/bin/python3
"""Exports the real ExploRFM (C-RADIO-v3-B and the authors' heads) to the explorfm-v1 contract.
The code is wildos_explorfm.export_radio; --help lists the options."""
from wildos_explorfm.export_radio import main

if __name__ == "__main__":
    main()
