#!/usr/bin/python3
"""Writes tiny TorchScript models of the ExploRFM contract (and broken ones) for the tests.
The code is wildos_explorfm.make_test_models; --help lists the options."""
from wildos_explorfm.make_test_models import main

if __name__ == "__main__":
    main()
