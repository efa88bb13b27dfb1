#!/usr/bin/python3
"""The ./wildos script: WILDOS_JOBS is checked before it reaches a command line; the offline tools
read relative paths from the caller's folder; --world takes a path relative to the caller's folder,
either YAML ending, never makes nested or escaping output folders, and a mistyped name lists the
worlds; catkin_make is skipped when nothing changed; --tiny never writes the shipped model and
--work never deletes a folder the tool did not make. Its functions are called by sourcing it.
Plain unittest; under ctest it writes JUnit XML through rosunit (--gtest_output=xml:FILE)."""
import glob
import os
import re
import subprocess
import sys
import tempfile
import time
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
WILDOS = os.path.join(ROOT, "wildos")
BUILT = os.path.exists(os.path.join(ROOT, "catkin_ws", "devel", "setup.bash"))


def wildos(*args, cwd=None, env=None):
    """./wildos ARGS without building (the tests run inside a build); its exit code and output."""
    full = dict(os.environ, WILDOS_SKIP_BUILD="1", **(env or {}))
    p = subprocess.run([WILDOS] + list(args), cwd=cwd, env=full, capture_output=True, text=True, timeout=120)
    return p.returncode, p.stdout + p.stderr


def sourced(script, cwd=None, env=None):
    """A bash snippet run after sourcing ./wildos (its functions, not its main)."""
    full = dict(os.environ, **(env or {}))
    p = subprocess.run(["bash", "-c", f'source "{WILDOS}"; set +e; {script}'], cwd=cwd, env=full,
                       capture_output=True, text=True, timeout=60)
    return p.returncode, p.stdout.strip(), p.stderr


class WildosScriptTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.addCleanup(self.tmp.cleanup)
        self.dir = os.path.realpath(self.tmp.name)

    def path(self, *names):
        return os.path.join(self.dir, *names)

    def touch(self, *names):
        p = self.path(*names)
        os.makedirs(os.path.dirname(p), exist_ok=True)
        with open(p, "w") as f:
            f.write("x\n")
        return p

    def test_wildos_jobs_must_be_a_positive_integer(self):
        marker = self.path("pwned")
        for jobs in (f"2; touch {marker}", "0", "-1", "abc", "1e3"):
            code, out = wildos("help", env={"WILDOS_JOBS": jobs})
            self.assertEqual(code, 2, jobs)
            self.assertIn("WILDOS_JOBS must be a positive integer", out)
        self.assertFalse(os.path.exists(marker))
        self.assertEqual(wildos("help", env={"WILDOS_JOBS": "3"})[0], 0)

    @unittest.skipUnless(BUILT, "needs the built workspace")
    def test_the_offline_tools_read_paths_from_the_callers_folder(self):
        with open(self.path("views.json"), "w") as f:
            f.write('{"views": [{}]}')
        code, out = wildos("triangulate", "views.json", cwd=self.dir)
        self.assertNotEqual(code, 0)
        self.assertIn("views[0]: missing", out)  # it read the file
        self.assertNotIn("cannot open", out)
        self.touch("T.png")  # not a PNG: the tool opened it and says what it is not
        code, out = wildos("score-frame", "T.png", "F.png", "frame.json", cwd=self.dir)
        self.assertNotEqual(code, 0)
        self.assertIn("T.png", out)
        self.assertNotIn("cannot open", out)

    def test_a_world_file_is_resolved_against_the_callers_folder(self):
        self.touch("worlds", "my_world.yml")
        code, out, _ = sourced("resolve_world worlds/my_world.yml; resolve_world ./worlds/my_world.yml",
                               cwd=self.dir)
        self.assertEqual(code, 0)
        self.assertEqual(out.splitlines(), [self.path("worlds", "my_world.yml")] * 2)
        code, _, err = sourced("resolve_world worlds/missing.yaml || echo refused $?", cwd=self.dir)
        self.assertIn("no world file", err)

    def test_a_world_path_gives_a_flat_output_folder_name(self):
        for world in ("/abs/dir/my_world.yaml", "../up/my_world.yml", "my_world.yaml", "open_field"):
            _, out, _ = sourced(f"world_label '{world}'")
            self.assertEqual(out, "open_field" if world == "open_field" else "my_world", world)

    def test_a_mistyped_world_lists_the_worlds(self):
        code, out = wildos("mission", "--world", "opn_field", cwd=self.dir)
        self.assertEqual(code, 2)
        for name in ("open_field", "fence_corridor", "procedural_off_road", "procedural_urban"):
            self.assertIn(name, out)
        code, out = wildos("mission", "--batch", "--worlds", "open_field,fence_corrdor", cwd=self.dir)
        self.assertEqual(code, 2)
        self.assertIn("unknown world 'fence_corrdor'", out)

    def test_catkin_make_is_skipped_when_no_source_changed(self):
        root = self.path("repo")
        for d in ("src/pkg", "launch", "test", "rviz", "catkin_ws/devel"):
            os.makedirs(os.path.join(root, d))
        self.touch("repo", "src", "pkg", "a.cpp")
        stamp = os.path.join(root, "catkin_ws", "devel", ".wildos_build_stamp")
        check = f'ROOT="{root}" WS="{root}/catkin_ws" BUILD_STAMP="{stamp}"; changed_since_build'
        self.assertEqual(sourced(check)[1], "no build recorded")
        time.sleep(0.05)
        open(stamp, "w").close()
        self.touch("repo", "src", "pkg", "__pycache__", "a.pyc")  # running the scripts changes nothing
        self.assertEqual(sourced(check)[1], "")
        time.sleep(0.05)
        changed = self.touch("repo", "src", "pkg", "b.cpp")
        self.assertEqual(sourced(check)[1], changed)

    def test_a_tiny_model_never_goes_over_the_shipped_one(self):
        shipped = os.path.join(ROOT, "src", "wildos_explorfm", "models", "explorfm_lite.pt")
        _, out, _ = sourced('tiny=true model="" work="" own=""; '
                            'shipped="$(realpath -m "$ROOT/src/wildos_explorfm/models/explorfm_lite.pt")"; '
                            'train_model_paths; echo "$model"; echo "$work"')
        model, work = out.splitlines()
        self.assertNotEqual(os.path.realpath(model), os.path.realpath(shipped))
        self.assertTrue(model.startswith(work + "/"), (model, work))
        code, out = wildos("train-model", "--tiny", "--out", shipped)
        self.assertEqual(code, 2)
        self.assertIn("refusing to write a --tiny model over the shipped", out)

    def test_work_folders_that_the_tool_did_not_make_are_never_deleted(self):
        home = self.path("home")
        kept = self.touch("home", "precious.txt")
        mine = self.touch("data", "precious.txt")
        for cmd in ("train-model", "eval-model"):
            for work in ("", "/", home, ROOT, os.path.dirname(ROOT), os.path.dirname(mine)):
                code, out = wildos(cmd, "--work", work, env={"HOME": home})
                self.assertEqual(code, 2, (cmd, work, out))
                self.assertIn("refusing", out)
        self.assertTrue(os.path.exists(kept))
        self.assertTrue(os.path.exists(mine))
        # A folder the tool made (its marker) is emptied for the next run.
        self.touch("work", ".wildos-work-folder")
        self.touch("work", "old_frame.png")
        code, _, err = sourced(f'fresh_work_dir "{self.path("work")}"')
        self.assertEqual(code, 0, err)
        self.assertEqual(os.listdir(self.path("work")), [".wildos-work-folder"])

    def test_soak_is_listed_and_draws_a_soak_already_run(self):
        self.assertIn("soak [--distance 2000]", wildos("help")[1])
        self.assertEqual(wildos("soak", "--distance", "2km")[0], 2)
        from wildos_sim import soak_report  # PYTHONPATH from CMakeLists.txt
        rows = [",".join(soak_report.columns())]
        for d in range(0, 110, 10):  # RSS +50 MB/km, graph 1,000 B/m, navgraph 2 ms flat
            cells = {c: "0" for c in soak_report.columns()}
            cells.update(driven_m=str(d), manager_rss_kb=str(int((300 + 0.05 * d) * 1024)),
                         graph_bytes=str(1000 * d), navgraph_msgs="5", navgraph_cpu_ms="2", navgraph_wall_ms="2")
            rows.append(",".join(cells[c] for c in soak_report.columns()))
        with open(self.path("soak.csv"), "w") as f:
            f.write("\n".join(rows) + "\n")
        code, out = wildos("soak", "--report-only", "--out", self.dir)
        self.assertEqual(code, 0, out)
        self.assertIn("growth 50.0 MB/km", out)
        self.assertIn("1000 B per metre", out)
        self.assertTrue(os.path.getsize(self.path("soak.png")) > 0)
        self.assertTrue(os.path.exists(self.path("soak_summary.json")))

    def test_each_benchmark_runs_its_binary_with_its_json_file(self):
        # The commands cmd_bench ran when it was a case statement, one per benchmark.
        out_dir = self.path("out")
        model = os.path.join(ROOT, "src", "wildos_explorfm", "models", "explorfm_lite.pt")
        json_args = "--benchmark_format=json --benchmark_out={out}/bench/{name}.json --benchmark_out_format=json"
        expected = {
            "navgraph": "rosrun wildos_core navgraph_benchmark", "planner": "rosrun wildos_core planner_benchmark",
            "triangulation": "rosrun wildos_core triangulation_benchmark",
            "scoring": "rosrun wildos_core scoring_benchmark", "sim": "rosrun wildos_sim sim_benchmark",
            "octomap": "rosrun wildos_octomap octomap_benchmark",
            "explorfm": f"env EXPLORFM_MODEL={model} rosrun wildos_explorfm explorfm_benchmark",
            "memory": "rosrun wildos_core visual_memory_benchmark"}
        stubs = f'OUT="{out_dir}"; ensure_built() {{ :; }}; in_workspace() {{ echo "$*"; }}; '
        for name, command in expected.items():
            want = f"{command} {json_args.format(out=out_dir, name=name)} --benchmark_filter=x"
            code, out, err = sourced(stubs + f"cmd_bench {name} --benchmark_filter=x",
                                     env={"EXPLORFM_MODEL": ""})
            self.assertEqual((code, out), (0, want), err)
        _, out, _ = sourced(stubs + "cmd_bench", env={"EXPLORFM_MODEL": ""})
        self.assertTrue(out.startswith("rosrun wildos_core navgraph_benchmark "), out)  # the default
        code, out, _ = sourced(stubs + "EXPLORFM_MODEL=/m.pt cmd_bench explorfm")
        self.assertTrue(out.startswith("env EXPLORFM_MODEL=/m.pt rosrun wildos_explorfm "), out)
        code, out, err = sourced(stubs + "(cmd_bench nosuch)")
        self.assertEqual(code, 2)
        self.assertIn("unknown benchmark 'nosuch' (known: navgraph, planner, scoring, triangulation, sim, "
                      "octomap, explorfm, memory)", err)

    def test_help_lists_every_environment_variable_read(self):
        # What the script reads ($VAR / ${VAR...} not assigned in it), and what the tools it runs read.
        script = open(WILDOS).read()
        read = set(re.findall(r"\$\{?([A-Z][A-Z0-9_]+)", script))
        assigned = set(re.findall(r"^\s*(?:local\s+)?([A-Z][A-Z0-9_]+)=", script, flags=re.M))
        read -= assigned | {"BASH_SOURCE"}
        tools = glob.glob(os.path.join(ROOT, "src", "**", "*.*"), recursive=True)  # packages' own tests aside
        for path in [p for p in tools if "/test/" not in p] + glob.glob(os.path.join(ROOT, "test", "*.py")):
            if path.endswith((".py", ".cpp", ".h")):
                text = open(path, errors="replace").read()
                read |= set(re.findall(r"(?:getenv\(|environ\.get\(|environ\[)\"([A-Z][A-Z0-9_]+)\"", text))
        self.assertTrue({"WILDOS_JOBS", "DEMO_QUERY", "EXPLORFM_MODEL", "WILDOS_BUILD_DIR"} <= read, read)
        code, out = wildos("help")
        self.assertEqual(code, 0)
        environment = out[out.index("environment"):]
        self.assertEqual(sorted(v for v in read if not re.search(rf"\b{v}\b", environment)), [])


if __name__ == "__main__":
    if any(a.startswith("--gtest_output=xml:") for a in sys.argv):
        import rosunit
        rosunit.unitrun("wildos", "test_wildos_script", WildosScriptTest)
    else:
        unittest.main()
