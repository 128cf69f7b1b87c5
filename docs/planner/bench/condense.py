#!/usr/bin/env python3
"""Condense `romie bench-plan` Markdown tables into one gap/time table per objective.

usage: condense.py TABLE.md [TABLE.md ...]   (later tables override earlier rows)"""
import sys

rows = {}
order = []
datasets = []
for path in sys.argv[1:]:
    for line in open(path):
        cells = [c.strip() for c in line.strip().strip('|').split('|')]
        if len(cells) < 15 or cells[0] in ('dataset', '---') or cells[0].startswith('-'):
            continue
        ds, n, obj, metric, solver = cells[:5]
        key = (ds, obj, solver)
        if key not in rows:
            order.append(key)
        rows[key] = dict(mean=cells[6], std=cells[7], gap_ref=cells[9], gap_lb=cells[11], time=cells[12], runs=cells[5])
        if ds not in datasets:
            datasets.append(ds)

solvers = []
for (_, _, s) in order:
    if s not in solvers:
        solvers.append(s)
for obj in ('closed', 'open'):
    print(f'\n### {obj}: gap to the best known length, % (mean over runs) / wall time, s\n')
    print('| solver | ' + ' | '.join(datasets) + ' |')
    print('|---|' + '---:|' * len(datasets))
    for s in solvers:
        cells = []
        for ds in datasets:
            r = rows.get((ds, obj, s))
            cells.append(f"{r['gap_ref']} / {r['time']}" if r else '—')
        if any(c != '—' for c in cells):
            print(f'| {s} | ' + ' | '.join(cells) + ' |')
