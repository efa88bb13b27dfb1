#!/usr/bin/python3
"""mission.launch as roslaunch reads it (no master, no nodes): ExploRFM starts only for the
planners that read its vision maps, the simulator is told which vision ran, a world given
as a file path is taken as a path, and the FindObject server and via_action client start when they should. Plain unittest; under ctest it writes JUnit XML through
rosunit (--gtest_output=xml:FILE)."""
import os
import sys
import unittest

import roslaunch.config

LAUNCH = os.path.join(os.path.dirname(os.path.dirname(os.path.realpath(__file__))), "launch", "mission.launch")


def load(*argv):
    """The nodes' names and the simulator's parameters of mission.launch with these args."""
    cfg = roslaunch.config.load_config_default([(LAUNCH, list(argv))], None, verbose=False)
    sim = {k.rsplit("/", 1)[1]: p.value for k, p in cfg.params.items() if k.startswith("/wildos_sim/")}
    return {n.name for n in cfg.nodes}, sim


class MissionLaunchTest(unittest.TestCase):
    def test_the_baselines_start_no_explorfm(self):
        for planner in ("vanilla_graphnav", "straight_to_goal", "octomap_frontier"):
            nodes, sim = load(f"planner:={planner}", "vision:=explorfm")
            self.assertNotIn("explorfm", nodes, planner)
            self.assertEqual(sim["vision"], "none", planner)
            self.assertEqual(sim["explorfm_model"], "", planner)
            self.assertEqual(sim["oracle_vision"], "off", planner)  # and the simulator waits for no vision maps

    def test_the_planners_that_read_vision_start_it(self):
        for planner in ("scored_graph", "lrn"):
            nodes, sim = load(f"planner:={planner}", "vision:=explorfm", "explorfm_model:=/m/x.pt")
            self.assertIn("explorfm", nodes, planner)
            self.assertEqual(sim["vision"], "explorfm", planner)
            self.assertEqual(sim["explorfm_model"], "/m/x.pt", planner)
        nodes, _ = load("planner:=vanilla_graphnav", "vision:=explorfm", "planner_params:={visual_layer: true}")
        self.assertIn("explorfm", nodes)  # the visual layer reads T_vis

    def test_the_oracle_is_recorded_with_its_level(self):
        nodes, sim = load("planner:=scored_graph", "vision:=oracle", "oracle_vision:=mild")
        self.assertNotIn("explorfm", nodes)
        self.assertEqual((sim["vision"], sim["oracle_vision"]), ("oracle", "mild"))

    def test_the_find_object_server_runs_with_a_planner_and_via_action_sends_the_goal(self):
        nodes, sim = load()
        self.assertIn("find_object_server", nodes)  # on by default, beside the planner
        self.assertNotIn("find_object_mission", nodes)
        self.assertTrue(sim["publish_query"])
        nodes, sim = load("via_action:=true")
        self.assertIn("find_object_mission", nodes)
        self.assertFalse(sim["publish_query"])  # the query comes only through the action
        nodes, _ = load("planner:=straight_to_goal")
        self.assertNotIn("find_object_server", nodes)  # no planner to hold

    def test_a_world_file_is_a_path_with_either_yaml_ending(self):
        for world in ("/tmp/w/my_world.yml", "/tmp/w/my_world.yaml", "/tmp/w/no_ending"):
            _, sim = load(f"world:={world}")
            self.assertEqual(sim["world"], world)
        _, sim = load("world:=fence_corridor")
        self.assertTrue(sim["world"].endswith("/worlds/fence_corridor.yaml"))

    def test_respawn_restarts_the_manager_and_loads_every_stage_again(self):
        def stack(*argv):
            cfg = roslaunch.config.load_config_default([(LAUNCH, list(argv))], None, verbose=False)
            nodes = {n.name: n for n in cfg.nodes if n.package == "nodelet"}
            return nodes.pop("wildos_manager"), nodes, cfg.params
        manager, loaders, _ = stack()
        self.assertTrue(manager.required)  # a dead manager ends the mission
        self.assertFalse(manager.respawn)
        for name, loader in loaders.items():
            self.assertIn("--no-bond", loader.args, name)
            self.assertFalse(loader.respawn, name)
        manager, loaders, params = stack("respawn:=true", "graph_file:=/data/g.txt", "load_graph:=true")
        self.assertFalse(manager.required)
        self.assertTrue(manager.respawn)
        self.assertGreaterEqual(len(loaders), 3)  # navgraph, scoring, triangulation, planner
        for name, loader in loaders.items():
            self.assertNotIn("--no-bond", loader.args, name)  # the bond tells a loader its manager died
            self.assertTrue(loader.respawn, name)
        self.assertEqual(params["/navgraph/graph_file"].value, "/data/g.txt")
        self.assertTrue(params["/navgraph/load_graph"].value)

    def test_the_vision_stage_loads_into_a_second_manager_on_another_machine(self):
        def stack(*argv):
            cfg = roslaunch.config.load_config_default([(LAUNCH, ["vision:=explorfm"] + list(argv))], None,
                                                       verbose=False)
            return {n.name: n for n in cfg.nodes if n.package == "nodelet"}, cfg.machines
        nodes, _ = stack()
        self.assertIn(" wildos_manager ", nodes["explorfm"].args)
        self.assertNotIn("wildos_vision", nodes)
        nodes, _ = stack("vision_manager:=wildos_vision")
        self.assertEqual(nodes["wildos_vision"].args, "manager")
        self.assertIn(" wildos_vision ", nodes["explorfm"].args)
        for stage in ("navgraph", "scoring", "triangulation", "planner"):
            self.assertIn(" wildos_manager ", nodes[stage].args, stage)
        wildos = os.path.join(os.path.dirname(LAUNCH), "wildos.launch")
        cfg = roslaunch.config.load_config_default(
            [(wildos, ["vision_manager:=gpu_manager", "scoring_with_vision:=true",
                       "vision_machine_address:=192.0.2.10", "vision_env_loader:=/opt/wildos/env.sh"])], None,
            verbose=False)
        nodes = {n.name: n for n in cfg.nodes}
        self.assertEqual(nodes["gpu_manager"].machine_name, "wildos_vision_machine")
        self.assertEqual(cfg.machines["wildos_vision_machine"].address, "192.0.2.10")
        self.assertEqual(cfg.machines["wildos_vision_machine"].env_loader, "/opt/wildos/env.sh")
        self.assertIn(" gpu_manager ", nodes["scoring"].args)
        self.assertIsNone(nodes["planner"].machine_name)


if __name__ == "__main__":
    if any(a.startswith("--gtest_output=xml:") for a in sys.argv):
        import rosunit
        rosunit.unitrun("wildos", "test_mission_launch", MissionLaunchTest)
    else:
        unittest.main()
