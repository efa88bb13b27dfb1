#!/usr/bin/env python3
"""Explains a mission's planning decisions (RUN_DIR/decisions.jsonl, written by the
planner nodelet): prints the turning points — the first choice, every switch of frontier
or goal with its cause, every reversal — and draws them on RUN_DIR/explain.png, beside
mission.png (whose extent results.json gives)."""
import argparse
import json
import os
import sys


def load(run_dir):
    path = os.path.join(run_dir, "decisions.jsonl")
    if not os.path.isfile(path):
        sys.exit(f"explain: no {path} (missions write it since the decision trace)")
    records = []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                continue
            try:
                records.append(json.loads(line))
            except json.JSONDecodeError as e:
                print(f"explain: line {n} of {path} is not JSON ({e}); skipped", file=sys.stderr)
    return records


def xy(p):
    return "(—)" if p is None or None in p else f"({p[0]:.1f}, {p[1]:.1f})"


def frontier(c):
    if not c:
        return "none"
    return (f"#{c['id']} at {xy(c['position'])} bin {c['bin']} s {c['s']:.2f} z {c['z']:.1f} "
            f"d~ {c['d_safe']:.1f} m path {c['path_cost']:.1f} m cost {c['cost']:.0f}")


def describe(r):
    kinds = [k for k in ("first", "goal_switch", "frontier_switch", "reversal") if r.get(k)]
    head = (f"t {r['stamp']:8.1f} s  robot {xy(r['robot'])}  goal {xy(r['goal'])} ({r['goal_source']})"
            f"  [{', '.join(kinds)}]  {r.get('why', '')}")
    lines = [head, f"    chosen    {frontier(r.get('chosen'))}" + ("  (held)" if r.get("held_by_commitment") else "")]
    if r.get("runner_up"):
        lines.append(f"    runner-up {frontier(r['runner_up'])}")
    if r.get("blacklisted"):
        lines.append(f"    blacklisted {len(r['blacklisted'])} frontier nodes")
    for g in r.get("rejected_goals", []):
        lines.append(f"    goal given up at {xy(g)}")
    return "\n".join(lines)


def false_estimates(records, goal, radius=10.0):
    """Goal switches to an estimate farther than radius from the object (results.json's
    goal_position): the masks fired on something else."""
    if goal is None:
        return None
    n = 0
    for r in records:
        g = r.get("goal")
        if (r.get("goal_switch") and r.get("goal_source") not in ("g0", "g0_search") and g and
                None not in g and ((g[0] - goal[0]) ** 2 + (g[1] - goal[1]) ** 2) ** 0.5 > radius):
            n += 1
    return n


def summary(records, goal=None):
    count = lambda k: sum(1 for r in records if r.get(k))
    return {
        "decisions": len(records),
        "frontier_switches": count("frontier_switch"),
        "goal_switches": count("goal_switch"),
        "reversals": count("reversal"),
        "held_by_commitment": count("held_by_commitment"),
        "blacklisted_nodes": sum(len(r.get("blacklisted", [])) for r in records),
        "goals_given_up": sum(len(r.get("rejected_goals", [])) for r in records),
        "false_estimates": false_estimates(records, goal),
        "visual_layer_ignored": count("visual_layer_ignored"),
    }


def overlay_visual_layer(img, path, px, scale):
    """The planner's last visual cost layer (visual_layer.pgm): blocked cells red,
    evidence of untraversable ground pink, over the mission picture."""
    if not os.path.isfile(path):
        return
    from PIL import Image, ImageDraw
    with open(path, "rb") as f:
        data = f.read()
    lines = data.split(b"\n", 4)
    try:
        _, comment, size, _, pixels = lines
        words = comment.decode().split()
        x0, y0, cell = float(words[2]), float(words[3]), float(words[5])
        w, h = (int(v) for v in size.split())
    except (ValueError, IndexError):
        print(f"explain: {path} is not a visual layer snapshot; skipped", file=sys.stderr)
        return
    layer = Image.new("RGBA", img.size, (0, 0, 0, 0))
    d = ImageDraw.Draw(layer)
    half = max(1, int(round(0.5 * cell * scale)))
    for row in range(h):
        for col in range(w):
            v = pixels[row * w + col]
            if v == 128 or v < 110:  # unknown, or seen traversable
                continue
            cx, cy = px((x0 + (col + 0.5) * cell, y0 + (h - row - 0.5) * cell))
            colour = (220, 0, 0, 150) if v == 255 else (255, 120, 160, 90)
            d.rectangle([cx - half, cy - half, cx + half, cy + half], fill=colour)
    img.paste(Image.alpha_composite(img.convert("RGBA"), layer).convert("RGB"))


def draw(run_dir, records, turning):
    """Turning points on a copy of mission.png: reversals red, frontier switches yellow
    (a line from the robot to the new frontier), goal switches cyan, goals given up black."""
    try:
        from PIL import Image, ImageDraw
    except ImportError:
        print("explain: python3-pil missing; no picture", file=sys.stderr)
        return None
    picture = os.path.join(run_dir, "mission.png")
    results = os.path.join(run_dir, "results.json")
    if not (os.path.isfile(picture) and os.path.isfile(results)):
        print("explain: no mission.png/results.json beside the decisions; no picture", file=sys.stderr)
        return None
    with open(results) as f:
        res = json.load(f)
    if "world_min" not in res:
        print("explain: results.json has no world extent (an older mission); no picture", file=sys.stderr)
        return None
    img = Image.open(picture).convert("RGB")
    (x0, y0), (x1, y1) = res["world_min"], res["world_max"]
    # One scale on both axes (the picture's pixels are square): the legend's footer below
    # the map is not part of the world.
    sx = img.width / (x1 - x0)
    px = lambda p: ((p[0] - x0) * sx, (y1 - p[1]) * sx)
    overlay_visual_layer(img, os.path.join(run_dir, "visual_layer.pgm"), px, sx)
    d = ImageDraw.Draw(img)
    r = max(4, int(1.0 * sx))
    for k, rec in enumerate(turning, 1):
        robot = px(rec["robot"])
        if rec.get("frontier_switch") or rec.get("first"):
            c = rec.get("chosen")
            if c:
                d.line([robot, px(c["position"])], fill=(230, 200, 0), width=2)
                fx, fy = px(c["position"])
                d.ellipse([fx - r, fy - r, fx + r, fy + r], outline=(230, 200, 0), width=2)
        if rec.get("goal_switch") and None not in rec["goal"]:
            gx, gy = px(rec["goal"])
            d.polygon([(gx, gy - r), (gx + r, gy), (gx, gy + r), (gx - r, gy)], outline=(0, 200, 220))
        if rec.get("reversal"):
            x, y = robot
            d.line([(x - r, y - r), (x + r, y + r)], fill=(220, 0, 0), width=3)
            d.line([(x - r, y + r), (x + r, y - r)], fill=(220, 0, 0), width=3)
        d.text((robot[0] + r, robot[1] - 2 * r), str(k), fill=(0, 0, 0))
        for g in rec.get("rejected_goals", []):
            gx, gy = px(g)
            d.line([(gx - r, gy - r), (gx + r, gy + r)], fill=(0, 0, 0), width=3)
            d.line([(gx - r, gy + r), (gx + r, gy - r)], fill=(0, 0, 0), width=3)
    out = os.path.join(run_dir, "explain.png")
    img.save(out)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("run_dir", help="a mission folder (results.json, mission.png, decisions.jsonl)")
    ap.add_argument("--all", action="store_true", help="print every decision, not only the turning points")
    ap.add_argument("--json", action="store_true", help="print the summary as JSON only")
    args = ap.parse_args()
    records = load(args.run_dir)
    turning = [r for r in records if args.all or r.get("first") or r.get("goal_switch") or
               r.get("frontier_switch") or r.get("reversal") or r.get("rejected_goals")]
    goal = None
    results = os.path.join(args.run_dir, "results.json")
    if os.path.isfile(results):
        with open(results) as f:
            goal = json.load(f).get("goal_position")
    s = summary(records, goal)
    if args.json:
        print(json.dumps(s))
        return
    for k, r in enumerate(turning, 1):
        print(f"{k:3d}. {describe(r)}")
    print("summary: " + ", ".join(f"{v} {k.replace('_', ' ')}" for k, v in s.items()))
    out = draw(args.run_dir, records, turning)
    if out:
        print(f"picture: {out} (numbers: the turning points above; red x: reversals; yellow: new "
              f"frontier; cyan: new goal; black x: goal given up; red/pink cells: the visual layer blocked/"
              f"untraversable)")


if __name__ == "__main__":
    main()
