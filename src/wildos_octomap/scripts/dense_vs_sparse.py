#!/usr/bin/python3
"""The dense-versus-sparse comparison: OctoMap frontier exploration beside WildOS, table and plots.
The code is wildos_octomap.dense_vs_sparse; --help lists the options."""
import sys

from wildos_octomap.dense_vs_sparse import main

if __name__ == "__main__":
    sys.exit(main())
