#!/usr/bin/python3
"""The figures and the picture of a soak (soak_recorder.py's soak.csv). The code is
wildos_sim.soak_report; --help lists the options."""
import sys

from wildos_sim.soak_report import main

if __name__ == "__main__":
    sys.exit(main())
