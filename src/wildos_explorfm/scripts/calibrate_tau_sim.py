#!/usr/bin/python3
"""Re-calibrates tau_sim of an ExploRFM model file in place on labelled frames.
The code is wildos_explorfm.calibrate_tau_sim; --help lists the options."""
from wildos_explorfm.calibrate_tau_sim import main

if __name__ == "__main__":
    main()
