#!/usr/bin/env python3
"""Which goal estimates the triangulation's confirmation forgot in a batch of missions, and
whether each was the object: reads every mission folder's results.json (the object's true
position) and mission.log ("not confirmed" lines, and the source of the goal then published).

    src/wildos_sim/scripts/forgotten_goals.py output/q1_model_s7 [more batch folders]

Prints one line per forgotten goal (mission, source, error to the object) and a summary;
a goal within --near metres (default 3) of the object counts as the object."""
import argparse
import glob
import json
import os
import re

ANSI = re.compile(r'\x1b\[[0-9;]*m')
SOURCE = re.compile(r'goal estimate from (\w+): \(')
FORGOTTEN = re.compile(r'goal estimate at \(([-\d.]+), ([-\d.]+)\) not confirmed')


def forgotten(folder):
    """(mission, source, planar error [m]) per forgotten goal of one mission folder."""
    with open(os.path.join(folder, 'results.json')) as f:
        obj = json.load(f)['triangulation']['object']
    source, rows = None, []
    with open(os.path.join(folder, 'mission.log'), errors='replace') as f:
        for line in f:
            line = ANSI.sub('', line)
            m = SOURCE.search(line)
            if m:
                source = m.group(1)  # logged when it changes
            m = FORGOTTEN.search(line)
            if m:
                error = ((float(m.group(1)) - obj[0]) ** 2 + (float(m.group(2)) - obj[1]) ** 2) ** 0.5
                rows.append((os.path.basename(folder.rstrip('/')), source, error))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('batches', nargs='+', help='batch output folders')
    ap.add_argument('--near', type=float, default=3.0, help='[m] a goal this close is the object')
    args = ap.parse_args()
    rows = []
    for batch in args.batches:
        for folder in sorted(glob.glob(os.path.join(batch, '*', ''))):
            if os.path.exists(os.path.join(folder, 'results.json')):
                rows += forgotten(folder)
    for mission, source, error in rows:
        print(f'{mission}  {source}  {error:.1f} m')
    true = [r for r in rows if r[2] < args.near]
    lidar = [r for r in rows if r[1] == 'lidar']
    print(f'{len(rows)} goals forgotten: {len(rows) - len(true)} false, {len(true)} the object; '
          f'{len(lidar)} localised by LiDAR, {sum(r[2] < args.near for r in lidar)} of them the object')


if __name__ == '__main__':
    main()
