#!/usr/bin/python3
"""The workspace installs into a bare prefix and runs from there: the build's install rules copy every
package.xml, launch, config, world, model and plugin file, and a ROS environment that sees only that
prefix (no source tree, no devel space) resolves the launch files' parameters, finds every nodelet and
planner plugin, loads each plugin library with all its symbols, and imports the Python packages
(wildos_explorfm, wildos_sim, wildos_octomap) that the installed scripts run on. Plain unittest; under ctest it
writes JUnit XML through rosunit (--gtest_output=xml:FILE). The build folder comes from WILDOS_BUILD_DIR
(set by CMake), so that the test installs what was just built."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

BUILD = os.environ.get("WILDOS_BUILD_DIR", "")
NODELETS = ["wildos_navgraph", "wildos_explorfm", "wildos_scoring", "wildos_triangulation", "wildos_planner"]
PLANNER_PLUGINS = ["wildos_planner", "wildos_octomap"]


class InstallSpaceTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        if not os.path.isfile(os.path.join(BUILD, "cmake_install.cmake")):
            raise RuntimeError(f"WILDOS_BUILD_DIR={BUILD!r} holds no cmake_install.cmake")
        # Staged with DESTDIR under the configured prefix: catkin's Python install (setup.py, run by
        # catkin_python_setup's install script) writes to the prefix of the configure step and honours
        # only DESTDIR, so a CMAKE_INSTALL_PREFIX given here would leave the packages outside the prefix.
        with open(os.path.join(BUILD, "CMakeCache.txt")) as f:
            configured = next(line.split("=", 1)[1].strip() for line in f if line.startswith("CMAKE_INSTALL_PREFIX:"))
        cls.root = tempfile.mkdtemp(prefix="wildos_install_")
        cls.prefix = cls.root + os.path.abspath(configured)
        run = subprocess.run(["cmake", "-P", os.path.join(BUILD, "cmake_install.cmake")],
                             env=dict(os.environ, DESTDIR=cls.root), capture_output=True, text=True)
        if run.returncode != 0:
            raise RuntimeError("install failed:\n" + run.stdout[-3000:] + run.stderr[-3000:])
        # Only the prefix and the system's ROS packages: nothing of the source tree or devel space.
        cls.env = {"HOME": os.environ.get("HOME", "/tmp"), "PATH": "/usr/bin:/bin", "LANG": "C.UTF-8",
                   "ROS_PACKAGE_PATH": os.path.join(cls.prefix, "share"), "CMAKE_PREFIX_PATH": cls.prefix,
                   "LD_LIBRARY_PATH": os.path.join(cls.prefix, "lib"),
                   "PYTHONPATH": os.path.join(cls.prefix, "lib", "python3", "dist-packages"),
                   "ROS_HOME": os.path.join(cls.prefix, "ros_home")}

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.root, ignore_errors=True)

    def ros(self, *args):
        run = subprocess.run(list(args), env=self.env, capture_output=True, text=True, cwd=self.prefix)
        self.assertEqual(run.returncode, 0, f"{' '.join(args)} failed:\n{run.stdout[-2000:]}{run.stderr[-2000:]}")
        return run.stdout

    def assertInPrefix(self, path):
        real = os.path.realpath(path)
        self.assertTrue(real.startswith(os.path.realpath(self.prefix) + os.sep), f"{path} is outside the install")
        self.assertTrue(os.path.exists(real), f"{path} does not exist")

    def test_every_package_is_found_in_the_install(self):
        for package in ["wildos", "wildos_msgs", "wildos_core", "wildos_sim", "wildos_octomap"] + NODELETS:
            self.assertInPrefix(self.ros("rospack", "find", package).strip())

    def test_launch_files_resolve_every_file_and_parameter(self):
        for launch, args in [("wildos.launch", []), ("mission.launch", ["vision:=explorfm"]), ("demo.launch", [])]:
            files = self.ros("roslaunch", "--files", "wildos", launch, *args).split()
            self.assertTrue(files)
            for f in files:
                self.assertInPrefix(f)
            # --dump-params reads every rosparam YAML the launch loads: a missing config fails here.
            params = self.ros("roslaunch", "--dump-params", "wildos", launch, *args)
            self.assertIn("/navgraph/", params)
        model = self.ros("roslaunch", "--dump-params", "wildos", "wildos.launch")
        model_path = next(line.split(":", 1)[1].strip() for line in model.splitlines()
                          if line.strip().startswith("/explorfm/model_path:"))
        self.assertInPrefix(model_path)

    def test_plugins_are_exported_and_their_libraries_load(self):
        for base, packages in [("nodelet", NODELETS), ("wildos_planner", PLANNER_PLUGINS)]:
            exported = dict(line.split(" ", 1) for line in
                            self.ros("rospack", "plugins", "--attrib=plugin", base).splitlines())
            for package in packages:
                self.assertIn(package, exported, f"{package} exports no {base} plugin")
                xml_file = exported[package].strip()
                self.assertInPrefix(xml_file)
                for library in ET.parse(xml_file).getroot().iter("library"):
                    path = os.path.join(self.prefix, library.get("path") + ".so")
                    self.assertInPrefix(path)
                    self.assertLoads(path)

    def test_the_python_packages_and_their_scripts_run_from_the_install(self):
        # The installed modules (the prefix's PYTHONPATH only, run in the prefix), never the source tree's.
        modules = ["wildos_explorfm.eval_explorfm", "wildos_explorfm.train_explorfm", "wildos_explorfm.export_radio",
                   "wildos_explorfm.metrics", "wildos_sim.mission_batch", "wildos_octomap.dense_vs_sparse"]
        code = "import importlib, sys; print('\\n'.join(importlib.import_module(m).__file__ for m in sys.argv[1:]))"
        for f in self.ros(sys.executable, "-c", code, *modules).split():
            self.assertInPrefix(f)
        for package, script in [("wildos_explorfm", "train_explorfm.py"), ("wildos_explorfm", "eval_explorfm.py"),
                                ("wildos_explorfm", "export_radio.py"), ("wildos_explorfm", "calibrate_tau_sim.py"),
                                ("wildos_sim", "mission_batch.py"), ("wildos_octomap", "dense_vs_sparse.py")]:
            path = os.path.join(self.prefix, "lib", package, script)
            self.assertInPrefix(path)
            self.assertIn("usage:", self.ros(path, "--help"))

    def assertLoads(self, path):
        # In a child with the install's library path: every symbol resolved now (RTLD_NOW).
        code = f"import ctypes, os; ctypes.CDLL({path!r}, mode=os.RTLD_NOW)"
        run = subprocess.run([sys.executable, "-c", code], env=self.env, capture_output=True, text=True)
        self.assertEqual(run.returncode, 0, f"{path} does not load: {run.stderr[-1500:]}")


if __name__ == "__main__":
    if any(a.startswith("--gtest_output=xml:") for a in sys.argv):
        import rosunit
        rosunit.unitrun("wildos", "test_install_space", InstallSpaceTest)
    else:
        unittest.main()
