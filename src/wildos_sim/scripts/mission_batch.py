#!/usr/bin/python3
"""Runs worlds x planners x queries x seeds through `wildos mission` and prints mean +- 95 % CI.
The code is wildos_sim.mission_batch; --help lists the options."""
from wildos_sim.mission_batch import main

if __name__ == "__main__":
    main()
