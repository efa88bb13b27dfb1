"""The dense-versus-sparse comparison from one command: missions of WildOS's graph
planner and of OctoMap frontier exploration on the same worlds, one at a time,
each in its own ROS master, then a Markdown table and a memory-vs-distance plot.

Usage: dense_vs_sparse.py --wildos ROOT/wildos --out DIR
         [--runs fence_corridor,dead_end,procedural_off_road] [--planners vanilla_graphnav,octomap_frontier]
         [--seed 1] [--procedural-size 500] [--procedural-goal-distance 450]
         [--procedural-time-limit 2400] [--wall-limit 3600]
Writes DIR/<world>_<planner>/{results.json,memory.csv,mission.png}, DIR/table.md,
DIR/memory_vs_distance.png and DIR/step_time_vs_distance.png (the memory_plot tool of
wildos_octomap).
"""
import argparse
import csv
import json
import math
import os
import signal
import socket
import subprocess
import sys


def in_workspace(root, argv):
    """argv run with the workspace's environment: a list passed to bash as arguments, never spliced
    into its script, so that no world or folder name is read as shell."""
    setup = os.path.join(root, "catkin_ws", "devel", "setup.bash")
    return ["bash", "-c", 'source "$1" && shift && exec "$@"', "bash", setup] + [str(a) for a in argv]


def free_port():
    """A TCP port no process listens on, from the kernel (as ./wildos's free_port): random ports once
    collided, and the second mission's nodes joined the first one's master."""
    with socket.socket() as s:
        s.bind(("", 0))
        return s.getsockname()[1]


# What a mission writes; an old copy would pass for the result of a mission that wrote none.
OUTPUTS = ("results.json", "memory.csv", "mission.png", "decisions.jsonl", "visual_layer.pgm")


def clear_outputs(out):
    for name in OUTPUTS:
        path = os.path.join(out, name)
        if os.path.exists(path):
            os.remove(path)


def load_results(out):
    path = os.path.join(out, "results.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def run_mission(root, world, planner, seed, out, size, goal_distance, time_limit, wall_limit):
    os.makedirs(out, exist_ok=True)
    out = os.path.abspath(out)  # the nodes run in ROS_HOME: a relative folder would land there
    clear_outputs(out)
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI=f"http://localhost:{port}", ROS_HOME=os.path.join(out, "ros"),
               ROSCONSOLE_STDOUT_LINE_BUFFERED="1", PATH="/usr/bin:/bin:" + os.environ.get("PATH", ""))
    argv = ["roslaunch", "-p", port, "wildos_octomap", "comparison_mission.launch", f"world:={world}",
            f"planner:={planner}", f"seed:={seed}", f"out_dir:={out}", f"procedural_size:={size}",
            f"procedural_goal_distance:={goal_distance}", f"procedural_time_limit:={time_limit}"]
    print(f"== {world} / {planner} -> {out}", flush=True)
    with open(os.path.join(out, "mission.log"), "w") as log:
        proc = subprocess.Popen(in_workspace(root, argv), env=env, stdout=log, stderr=subprocess.STDOUT,
                                start_new_session=True)
        try:
            proc.wait(timeout=wall_limit)
        except subprocess.TimeoutExpired:
            print(f"   wall-clock limit of {wall_limit} s: stopped (memory.csv keeps what was driven)", flush=True)
            os.killpg(proc.pid, signal.SIGINT)
            try:
                proc.wait(timeout=60)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
    return load_results(out)


def read_memory(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def mean(values):
    values = [v for v in values if not math.isnan(v)]
    return sum(values) / len(values) if values else float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--wildos", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--runs", default="fence_corridor,dead_end,procedural_off_road")
    ap.add_argument("--planners", default="vanilla_graphnav,octomap_frontier")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--procedural-size", type=float, default=500.0)
    ap.add_argument("--procedural-goal-distance", type=float, default=450.0)
    ap.add_argument("--procedural-time-limit", type=float, default=2400.0,
                    help="[s] simulated; the graph needed ~1,600 s for a 1 km drive")
    ap.add_argument("--wall-limit", type=float, default=3600.0, help="[s] per mission")
    ap.add_argument("--table-only", action="store_true", help="re-read DIR, run nothing")
    args = ap.parse_args()
    root = os.path.dirname(os.path.abspath(args.wildos))
    rows = []
    for world in args.runs.split(","):
        for planner in args.planners.split(","):
            out = os.path.join(args.out, f"{world}_{planner}")
            if args.table_only:
                result = load_results(out)
            else:
                result = run_mission(root, world, planner, args.seed, out, args.procedural_size,
                                     args.procedural_goal_distance, args.procedural_time_limit, args.wall_limit)
            rows.append((world, planner, result, read_memory(os.path.join(out, "memory.csv"))))

    lines = ["| world | planner | outcome | path length [m] | time [s] | driven (recorded) [m] | "
             "update per step [ms] | graph memory at end [kB] | OcTree memory at end [MB] |",
             "|---|---|---|---:|---:|---:|---:|---:|---:|"]
    for world, planner, r, mem in rows:
        driven = mem[-1]["driven_m"] if mem else float("nan")
        if planner == "octomap_frontier":  # insertion + frontier extraction + plan, per step
            step = (mean([m["octomap_insert_ms"] for m in mem]) + mean([m["octomap_frontier_ms"] for m in mem])
                    + mean([m["octomap_plan_ms"] for m in mem]))
        else:  # graph update + graph planning, per step
            step = mean([m["navgraph_update_ms"] for m in mem]) + mean([m["planner_ms"] for m in mem])
        graph_kb = mem[-1]["graph_bytes"] / 1e3 if mem else float("nan")
        octree_mb = f'{mem[-1]["octree_bytes"] / 1e6:.2f}' if mem and mem[-1]["octree_bytes"] > 0 else "—"
        outcome = r["outcome"] if r else "no results.json (crashed or stopped)"
        if r and not r.get("valid", True):
            outcome += " (invalid: " + "; ".join(r.get("invalid_reasons", [])) + ")"
        length = f"{r['path_length_m']:.1f}" if r else "—"
        time_s = f"{r['time_s']:.1f}" if r else "—"
        lines.append(f"| {world} | {planner} | {outcome} | {length} | {time_s} | {driven:.0f} | {step:.1f} | "
                     f"{graph_kb:.1f} | {octree_mb} |")
    table = "\n".join(lines)
    print(table)
    with open(os.path.join(args.out, "table.md"), "w") as f:
        f.write(table + "\n")
    series = []
    for world, planner, _, _ in rows:
        csv_path = os.path.join(args.out, f"{world}_{planner}", "memory.csv")
        if os.path.exists(csv_path):
            series.append(f"{world}/{planner}={csv_path}")
    for flag, name in (("", "memory_vs_distance.png"), ("--step-time", "step_time_vs_distance.png")):
        if not series:
            break
        png = os.path.join(args.out, name)
        argv = ["rosrun", "wildos_octomap", "memory_plot"] + ([flag, png] if flag else [png]) + series
        subprocess.run(in_workspace(root, argv), check=False)
        print(f"plot: {png}")


if __name__ == "__main__":
    sys.exit(main())
