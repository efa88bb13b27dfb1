"""Runs worlds x planners x queries x seeds through `wildos mission` and prints mean +- 95 % CI.

Usage: mission_batch.py --wildos PATH --out DIR --worlds a,b --planners p,q --seeds 1,2,3
                        [--queries "orange flag,golf cart"] [--planner-params YAML --label NAME]
                        [--table-only]
A label names the rows of a planner variant (e.g. "vanilla_graphnav + commitment"). Queries
name objects of the world (each a row); without them each world's own goal object is searched.
When the missions triangulated a goal, the table adds the goal estimates' errors.
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys

# Two-sided 97.5 % Student t quantiles, 1..30 degrees of freedom.
T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
        2.201, 2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
        2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042]


def mean_ci(values):
    n = len(values)
    if n == 0:
        return float('nan'), 0.0
    mean = sum(values) / n
    if n < 2:
        return mean, 0.0
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))
    t = T975[n - 2] if n - 1 <= len(T975) else 1.96
    return mean, t * sd / math.sqrt(n)


def fmt(values, digits=1):
    mean, half = mean_ci(values)
    return f"{mean:.{digits}f} ± {half:.{digits}f}" if values else "—"


def slug(text):
    return re.sub(r'[^a-z0-9]', '_', text.lower())


def tri(result, key):
    """A field of results.json's "triangulation" object, or None."""
    return (result.get('triangulation') or {}).get(key)


def fmt_some(values, digits=1):
    """mean ± CI of the values that exist, with how many of the runs had one."""
    have = [v for v in values if v is not None]
    if not have:
        return "—"
    text = fmt(have, digits)
    return text if len(have) == len(values) else f"{text} ({len(have)}/{len(values)})"


def run_mission(args, world, planner, seed, query, out):
    print(f"== {world} / {planner} / {query or 'the world goal'} / seed {seed}", flush=True)
    subprocess.run([args.wildos, 'mission', '--world', world, '--planner', planner,
                    '--seed', str(seed), '--out', out,
                    '--planner-params', args.planner_params,
                    '--vision', args.vision, '--query', query], check=False,
                   env=dict(os.environ, WILDOS_SKIP_BUILD='1'))


def load_run(out):
    """results.json of a mission folder, or None when the mission left none (it crashed or was stopped)."""
    path = os.path.join(out, 'results.json')
    if not os.path.exists(path):
        print(f"   no results.json in {out}: counted as a failed run", file=sys.stderr)
        return None
    with open(path) as f:
        return json.load(f)


def counted(run):
    """A run whose record stands: it wrote results.json and says it is valid (the vision it claims ran)."""
    return run is not None and run.get('valid', True)


def runs_cell(runs):
    """How many runs, and how many of them count as failed for want of a record that stands."""
    missing = sum(r is None for r in runs)
    invalid = sum(r is not None and not counted(r) for r in runs)
    notes = [f"{missing} without results.json"] * bool(missing) + [f"{invalid} invalid"] * bool(invalid)
    return f"{len(runs)} ({', '.join(notes)}: failed)" if notes else f"{len(runs)}"


def spl(run):
    """A run's SPL: 0 for a failed run (no record, or an invalid one), None when undefined."""
    return run['spl'] if counted(run) else 0.0


def table(rows, with_queries):
    """The Markdown table of (world, planner, query, runs) rows; a run is a results.json dict or None.
    Every run attempted is in the denominator: a mission without results.json, or with an invalid
    one, is a failed run (success 0, SPL 0)."""
    runs_all = [r for _, _, _, runs in rows for r in runs]
    # The goal estimates' columns, when any mission triangulated a goal.
    triangulated = any((tri(r, 'estimates') or 0) > 0 for r in runs_all if r)
    head = "| world | planner | " + ("query | " if with_queries else "") + \
        "runs | success | path length [m] | time [s] | SPL | stops | reversals |"
    rule = "|---|---|" + ("---|" if with_queries else "") + "---:|---:|---:|---:|---:|---:|---:|"
    if triangulated:
        head += " first estimate: error [m] | at range [m] | error at 50 m [m] | final error [m] | goal switch [s] |"
        rule += "---:|---:|---:|---:|---:|"
    lines = [head, rule]
    for world, planner, query, runs in rows:
        ok = [r for r in runs if counted(r) and r.get('success')]
        line = f"| {world} | {planner} | " + (f"{query} | " if with_queries else "") + \
            f"{runs_cell(runs)} | {len(ok)}/{len(runs)} | " \
            f"{fmt([r['path_length_m'] for r in ok])} | {fmt([r['time_s'] for r in ok])} | " \
            f"{fmt_some([spl(r) for r in runs], 2)} | {fmt_some([r and r['stops'] for r in runs])} | " \
            f"{fmt_some([r and r.get('reversals', 0) for r in runs])} |"
        if triangulated:
            line += " " + " | ".join(fmt_some([r and tri(r, k) for r in runs]) for k in (
                'first_error_m', 'first_range_m', 'error_at_50m_m', 'final_error_m',
                'goal_switch_time_s')) + " |"
        lines.append(line)
    if any(not counted(r) for r in runs_all):
        lines.append("")
        lines.append("Runs without results.json (crashed or stopped) and invalid runs (results.json's "
                     "invalid_reasons, e.g. a vision model that never answered) count as failed: success 0, SPL 0.")
    return lines


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--wildos', required=True)
    ap.add_argument('--out', required=True)
    ap.add_argument('--worlds', required=True)
    ap.add_argument('--planners', required=True)
    ap.add_argument('--seeds', required=True)
    ap.add_argument('--planner-params', default='{}')
    ap.add_argument('--label', default='')
    ap.add_argument('--vision', default='none')
    ap.add_argument('--queries', default='', help='comma-separated object names; empty: the world\'s goal')
    ap.add_argument('--table-only', action='store_true', help='re-read the missions in --out, run none')
    args = ap.parse_args()
    worlds = args.worlds.split(',')
    planners = args.planners.split(',')
    queries = [q.strip() for q in args.queries.split(',') if q.strip()] or ['']
    seeds = [int(s) for s in args.seeds.split(',')]
    rows = []
    for world in worlds:
        for planner in planners:
            for query in queries:
                runs = []
                for seed in seeds:
                    # A world file's base name, so that a path makes no nested or escaping folders.
                    label = re.sub(r'\.ya?ml$', '', os.path.basename(world))
                    tag = f"{label}_{planner}_{slug(query)}_{seed}" if query else f"{label}_{planner}_{seed}"
                    out = os.path.join(args.out, tag)
                    if not args.table_only:
                        run_mission(args, world, planner, seed, query, out)
                    runs.append(load_run(out))
                name = args.label or planner
                if args.vision != 'none':
                    name += f" (vision {args.vision})"
                rows.append((world, name, query, runs))
    print()
    print("\n".join(table(rows, queries != [''])))


if __name__ == '__main__':
    main()
