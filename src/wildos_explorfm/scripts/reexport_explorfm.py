#!/usr/bin/python3
"""Re-exports an ExploRFM-Lite file from the training form in the inference form, checked.
The code is wildos_explorfm.reexport_explorfm; --help lists the options."""
from wildos_explorfm.reexport_explorfm import main

if __name__ == "__main__":
    main()
