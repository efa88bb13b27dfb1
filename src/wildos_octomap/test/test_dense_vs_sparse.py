#!/usr/bin/python3
"""dense_vs_sparse.py's mission runner, with a stand-in workspace whose setup.bash puts a fake
roslaunch first on PATH: arguments reach the command as a list (no shell reads them), an old
results.json is deleted before a mission, and the port is the kernel's free one. Plain unittest;
under ctest it writes JUnit XML through rosunit (--gtest_output=xml:FILE)."""
import json
import os
import socket
import subprocess
import sys
import tempfile
import unittest
from unittest import mock

from wildos_octomap import dense_vs_sparse

FAKE_ROSLAUNCH = """#!/bin/sh
# Records its arguments, one a line, and writes no results (a mission that crashed).
for a in "$@"; do printf '%s\\n' "$a"; done > "$FAKE_ARGS"
"""


class DenseVsSparseRunnerTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.addCleanup(self.tmp.cleanup)
        self.root = os.path.join(self.tmp.name, "root")
        bin_dir = os.path.join(self.root, "fake_bin")
        os.makedirs(bin_dir)
        os.makedirs(os.path.join(self.root, "catkin_ws", "devel"))
        with open(os.path.join(self.root, "catkin_ws", "devel", "setup.bash"), "w") as f:
            f.write(f'export PATH="{bin_dir}:$PATH"\n')
        with open(os.path.join(bin_dir, "roslaunch"), "w") as f:
            f.write(FAKE_ROSLAUNCH)
        os.chmod(os.path.join(bin_dir, "roslaunch"), 0o755)
        self.args_file = os.path.join(self.tmp.name, "args.txt")
        os.environ["FAKE_ARGS"] = self.args_file

    def path(self, *names):
        return os.path.join(self.tmp.name, *names)

    def test_arguments_are_never_read_as_shell(self):
        marker = self.path("pwned")
        odd = [f"a b; touch {marker}", f"$(touch {marker})", "`id`", "it's"]
        out = subprocess.run(dense_vs_sparse.in_workspace(self.root, ["printf", "%s\\n"] + odd),
                             capture_output=True, text=True, check=True).stdout
        self.assertEqual(out.splitlines(), odd)
        self.assertFalse(os.path.exists(marker))

    def test_a_mission_that_writes_nothing_leaves_no_old_result(self):
        out = self.path("run")
        os.makedirs(out)
        for name in ("results.json", "memory.csv", "mission.png"):
            with open(os.path.join(out, name), "w") as f:
                f.write(json.dumps({"success": True}) if name.endswith(".json") else "old")
        with mock.patch.object(dense_vs_sparse, "free_port", lambda: 12345):
            result = dense_vs_sparse.run_mission(self.root, "my world; rm -rf x", "octomap_frontier", 1, out,
                                                 500.0, 300.0, 100.0, 60)
        self.assertIsNone(result)
        for name in ("results.json", "memory.csv", "mission.png"):
            self.assertFalse(os.path.exists(os.path.join(out, name)), name)
        with open(self.args_file) as f:
            args = f.read().splitlines()
        self.assertEqual(args[:2], ["-p", "12345"])  # the port asked of free_port
        self.assertIn("world:=my world; rm -rf x", args)

    def test_the_free_port_is_free(self):
        port = dense_vs_sparse.free_port()
        with socket.socket() as s:
            s.bind(("", port))  # raises if something listens there


if __name__ == "__main__":
    if any(a.startswith("--gtest_output=xml:") for a in sys.argv):
        import rosunit
        rosunit.unitrun("wildos_octomap", "test_dense_vs_sparse", DenseVsSparseRunnerTest)
    else:
        unittest.main()
