#!/usr/bin/python3
"""Exports a tiny RADIO-shaped test model through export_radio, as the build does for the C++ test.
The code is wildos_explorfm.tiny_radio; --help lists the options."""
from wildos_explorfm.tiny_radio import main

if __name__ == "__main__":
    main()
