"""The figures and the picture of a soak (soak_recorder.py's soak.csv):

  soak_report.py DIR/soak.csv [--png DIR/soak.png] [--json DIR/soak_summary.json]

Prints the nodelet manager's RSS growth per km (least squares over the drive, and over its second
half: a leak keeps growing there, start-up costs do not), the graph's bytes per metre (least
squares; its working buffers apart, they follow the map's size), and per stage the time per
message in the last 10 % of the distance over the first 10 % (the median of the rows' means in
each window, so that a model's warm-up or a burst of machine load in one row does not decide it;
target <= 1.3). The verdict reads the CPU time of the handling thread, which other processes on the
machine do not inflate; wall time is printed beside it.
"""
import argparse
import csv
import json
import math
import statistics
import sys

STAGES = ("navgraph", "explorfm", "scoring", "triangulation", "planner")
COLOURS = {"navgraph": (230, 90, 40), "explorfm": (40, 120, 220), "scoring": (40, 170, 80),
           "triangulation": (170, 60, 190), "planner": (20, 20, 20)}
TARGET_RATIO = 1.3


def columns():
    """soak.csv's columns (soak_recorder.py writes them; manager_rss_kb is -1 while the PID is unknown)."""
    cols = ["driven_m", "sim_time_s", "wall_time_s", "manager_rss_kb", "graph_bytes", "graph_working_bytes"]
    for s in STAGES:
        cols += [f"{s}_msgs", f"{s}_wall_ms", f"{s}_cpu_ms"]
    return cols


def read_rows(path):
    """The CSV's complete rows as floats (a mission stopped mid-write leaves a short last line)."""
    rows = []
    with open(path) as f:
        reader = csv.DictReader(f)
        for row in reader:
            if None in row.values() or None in row:
                continue
            try:
                rows.append({k: float(v) for k, v in row.items()})
            except ValueError:
                continue
    return rows


def finite(v):
    return v is not None and not math.isnan(v) and not math.isinf(v)


def slope(xs, ys):
    """Least-squares slope of ys against xs; None with fewer than two distinct xs."""
    pts = [(x, y) for x, y in zip(xs, ys) if finite(x) and finite(y)]
    if len(pts) < 2:
        return None
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    if sxx == 0:
        return None
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx


def window_median(rows, stage, clock, lo, hi):
    """Median of a stage's per-row means over the rows with driven in [lo, hi] that had messages."""
    key = f"{stage}_{clock}_ms"
    vals = [r[key] for r in rows if lo <= r["driven_m"] <= hi and r[f"{stage}_msgs"] > 0 and finite(r[key])]
    return statistics.median(vals) if vals else None


def summarise(rows):
    if not rows:
        raise ValueError("no complete rows in the CSV")
    driven = rows[-1]["driven_m"]
    with_rss = [r for r in rows if r["manager_rss_kb"] > 0]
    km = [r["driven_m"] / 1e3 for r in with_rss]
    mb = [r["manager_rss_kb"] / 1024.0 for r in with_rss]
    second = [(k, m) for k, m in zip(km, mb) if k * 1e3 >= driven / 2]
    s = {
        "driven_m": driven,
        "rows": len(rows),
        "sim_time_s": rows[-1]["sim_time_s"],
        "wall_time_s": rows[-1]["wall_time_s"],
        "rss_start_mb": mb[0] if mb else None,
        "rss_end_mb": mb[-1] if mb else None,
        "rss_peak_mb": max(mb) if mb else None,
        "rss_growth_mb_per_km": slope(km, mb),
        "rss_growth_mb_per_km_second_half": slope([p[0] for p in second], [p[1] for p in second]),
        "graph_bytes_end": rows[-1]["graph_bytes"],
        "graph_working_bytes_end": rows[-1]["graph_working_bytes"],
        "graph_bytes_per_m": slope([r["driven_m"] for r in rows if r["graph_bytes"] > 0],
                                   [r["graph_bytes"] for r in rows if r["graph_bytes"] > 0]),
        "stages": {},
    }
    for st in STAGES:
        msgs = sum(r[f"{st}_msgs"] for r in rows)
        entry = {"messages": int(msgs)}
        for clock in ("cpu", "wall"):
            first = window_median(rows, st, clock, 0.0, 0.1 * driven)
            last = window_median(rows, st, clock, 0.9 * driven, driven)
            entry[f"first_10pct_{clock}_ms"] = first
            entry[f"last_10pct_{clock}_ms"] = last
            entry[f"ratio_{clock}"] = last / first if first and last is not None and first > 0 else None
        ratio = entry["ratio_cpu"]
        entry["within_target"] = None if ratio is None else ratio <= TARGET_RATIO
        s["stages"][st] = entry
    return s


def fmt(v, spec=".2f", unit=""):
    return "—" if v is None else f"{v:{spec}}{unit}"


def report_lines(s):
    lines = [f"soak: {s['driven_m']:.0f} m driven in {s['sim_time_s']:.0f} s simulated, "
             f"{s['wall_time_s']:.0f} s wall, {s['rows']} rows",
             f"nodelet manager RSS: {fmt(s['rss_start_mb'], '.0f')} MB at the start, "
             f"{fmt(s['rss_end_mb'], '.0f')} MB at the end (peak {fmt(s['rss_peak_mb'], '.0f')} MB); growth "
             f"{fmt(s['rss_growth_mb_per_km'], '.1f')} MB/km over the drive, "
             f"{fmt(s['rss_growth_mb_per_km_second_half'], '.1f')} MB/km over its second half",
             f"navigation graph: {fmt(s['graph_bytes_per_m'], '.0f')} B per metre driven, "
             f"{s['graph_bytes_end'] / 1e3:.1f} kB at the end, working buffers "
             f"{s['graph_working_bytes_end'] / 1e3:.1f} kB beside it",
             "| stage | messages | first 10 % CPU [ms] | last 10 % CPU [ms] | last / first (CPU) | "
             "first 10 % wall [ms] | last 10 % wall [ms] | last / first (wall) | <= 1.3 |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---|"]
    for st, e in s["stages"].items():
        verdict = {None: "—", True: "yes", False: "**no**"}[e["within_target"]]
        lines.append(f"| {st} | {e['messages']} | {fmt(e['first_10pct_cpu_ms'])} | {fmt(e['last_10pct_cpu_ms'])} | "
                     f"{fmt(e['ratio_cpu'])} | {fmt(e['first_10pct_wall_ms'])} | {fmt(e['last_10pct_wall_ms'])} | "
                     f"{fmt(e['ratio_wall'])} | {verdict} |")
    return lines


# ---------------------------------------------------------------- drawing (PIL)

def nice_step(span, ticks=5):
    raw = span / max(ticks, 1)
    mag = 10 ** math.floor(math.log10(raw)) if raw > 0 else 1.0
    for m in (1, 2, 5, 10):
        if raw <= m * mag:
            return m * mag
    return 10 * mag


def panel(draw, box, series, title, ylabel, xmax, log=False, from_zero=True):
    """Lines of (xs, ys, colour, label) in box = (x0, y0, x1, y1). The y axis starts at 0, at the
    data's lowest value (from_zero=False: a slow growth stays visible) or is logarithmic."""
    x0, y0, x1, y1 = box
    ys_all = [y for _, ys, _, _ in series for y in ys if finite(y) and (y > 0 or not log)]
    hi = max(ys_all) if ys_all else 1.0
    lo = min(ys_all) if ys_all else 0.0
    if log:
        lo = 10 ** math.floor(math.log10(lo)) if lo > 0 else 0.01
        hi = 10 ** math.ceil(math.log10(hi)) if hi > lo else lo * 10
        ty = lambda v: math.log10(v) if v > 0 else float("nan")  # noqa: E731
    else:
        lo = 0.0 if from_zero or hi <= 0 else lo - 0.1 * (hi - lo) - 1e-9
        hi = hi + 0.1 * (hi - lo) if hi > lo else lo + 1.0
        ty = lambda v: v  # noqa: E731
    draw.rectangle(box, outline=(0, 0, 0))
    draw.text((x0, y0 - 28), title, fill=(0, 0, 0))
    draw.text((x0 - 70, y0 - 14), ylabel, fill=(80, 80, 80))
    sx = (x1 - x0) / xmax if xmax > 0 else 1.0
    sy = (y1 - y0) / (ty(hi) - ty(lo))
    ticks = []
    if log:
        v = lo
        while v <= hi * 1.0001:
            ticks.append(v)
            v *= 10
    else:
        step = nice_step(hi - lo)
        v = math.ceil(lo / step) * step
        while v <= hi:
            ticks.append(v)
            v += step
    for v in ticks:
        py = y1 - (ty(v) - ty(lo)) * sy
        draw.line((x0, py, x1, py), fill=(225, 225, 225))
        draw.text((x0 - 60, py - 6), f"{v:g}", fill=(0, 0, 0))
    step = nice_step(xmax)
    v = 0.0
    while v <= xmax:
        px = x0 + v * sx
        draw.line((px, y1, px, y1 + 4), fill=(0, 0, 0))
        draw.text((px - 12, y1 + 6), f"{v:g}", fill=(0, 0, 0))
        v += step
    for i, (xs, ys, colour, label) in enumerate(series):
        pts = [(x0 + x * sx, y1 - (ty(y) - ty(lo)) * sy) for x, y in zip(xs, ys)
               if finite(x) and finite(y) and finite(ty(y))]
        if len(pts) > 1:
            draw.line(pts, fill=colour, width=2)
        elif pts:
            draw.ellipse((pts[0][0] - 2, pts[0][1] - 2, pts[0][0] + 2, pts[0][1] + 2), fill=colour)
        draw.line((x1 - 150, y0 + 12 + 16 * i, x1 - 130, y0 + 12 + 16 * i), fill=colour, width=3)
        draw.text((x1 - 125, y0 + 6 + 16 * i), label, fill=(0, 0, 0))


def draw_png(rows, path):
    from PIL import Image, ImageDraw
    width, height = 1000, 1100
    img = Image.new("RGB", (width, height), (255, 255, 255))
    d = ImageDraw.Draw(img)
    xs = [r["driven_m"] for r in rows]
    xmax = max(xs) if xs else 1.0
    left, right = 90, width - 30
    rss = [r["manager_rss_kb"] / 1024.0 if r["manager_rss_kb"] > 0 else float("nan") for r in rows]
    panel(d, (left, 50, right, 320), [(xs, rss, (200, 30, 30), "manager RSS")],
          "nodelet manager resident memory (VmRSS) against distance driven", "MB", xmax, from_zero=False)
    graph = [r["graph_bytes"] / 1e3 for r in rows]
    total = [(r["graph_bytes"] + r["graph_working_bytes"]) / 1e3 for r in rows]
    panel(d, (left, 400, right, 670), [(xs, total, (120, 120, 120), "graph + buffers"),
                                       (xs, graph, (230, 90, 40), "graph")],
          "navigation graph bytes (memoryBytes, + workingBytes)", "kB", xmax)
    stages = [(xs, [r[f"{st}_cpu_ms"] if r[f"{st}_msgs"] > 0 else float("nan") for r in rows], COLOURS[st], st)
              for st in STAGES if any(r[f"{st}_msgs"] > 0 for r in rows)]
    panel(d, (left, 750, right, 1040), stages, "CPU time per message of each stage (mean per row, log scale)", "ms",
          xmax, log=True)
    d.text((width // 2 - 60, height - 40), "distance driven [m]", fill=(0, 0, 0))
    img.save(path)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("csv")
    ap.add_argument("--png")
    ap.add_argument("--json")
    args = ap.parse_args(argv)
    rows = read_rows(args.csv)
    try:
        s = summarise(rows)
    except ValueError as e:
        print(f"soak_report: {args.csv}: {e}", file=sys.stderr)
        return 1
    print("\n".join(report_lines(s)))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(s, f, indent=2)
    if args.png:
        draw_png(rows, args.png)
        print(f"picture: {args.png}")
    return 0

