#!/usr/bin/python3
"""Summarise the benchmark runs of run.sh: cost per particle-step and per contact, ratios,
peak memory, share of neighbour pairs that reach the narrow phase."""
import csv, os, re, sys
import numpy as np
from scipy.spatial import cKDTree

work, res = sys.argv[1], sys.argv[2]
strict = "--strict" in sys.argv
loads = dict(l.split() for l in open(os.path.join(work, "loads.txt")))


def runs(name):
    text = open(os.path.join(work, name + ".screen")).read()
    rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)",
                        open(os.path.join(work, name + ".time")).read()).group(1))
    # the LIGGGHTS runs: [settle, run 0 (snapshot), fast, (exact)]
    loops = re.findall(r"Loop time of (\S+) on \d+ procs for (\d+) steps with (\d+) atoms", text)
    pairs = [float(x) for x in re.findall(r"Pair  time \(%\) = (\S+)", text)]
    neigh = [int(x) for x in re.findall(r"Total # of neighbors = (\d+)", text)]
    ke = [float(x) for x in re.findall(r"BENCH end ke (\S+)", text)]
    kes = float(re.search(r"BENCH settled n \d+ ke (\S+)", text).group(1))
    # bounding-sphere overlaps in the settled snapshot = pairs that reach the narrow phase
    lines = open(os.path.join(work, name + ".snap")).read().split("\n")
    i = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    a = np.array(" ".join(lines[i + 1:]).split(), float).reshape(-1, 5)
    tree = cKDTree(a[:, 1:4])
    rmax = a[:, 4].max()
    cand = tree.query_pairs(2 * rmax + 0.001, output_type="ndarray")
    d = np.linalg.norm(a[cand[:, 0], 1:4] - a[cand[:, 1], 1:4], axis=1)
    rs = a[cand[:, 0], 4] + a[cand[:, 1], 4]
    overl = int((d < rs).sum())
    within_skin = int((d < rs + 0.001).sum())
    out = []
    for k, label in ((2, "fast"), (3, "exact")):
        if k >= len(loops):
            break
        t, steps, n = float(loops[k][0]), int(loops[k][1]), int(loops[k][2])
        out.append(dict(run=name, method=label, n=n, steps=steps, loop=t, pair=pairs[k],
                        us_per_ps=1e6 * t / (n * steps), pair_us_per_ps=1e6 * pairs[k] / (n * steps),
                        neigh=neigh[k], overlaps=overl, within_skin=within_skin,
                        narrow_share=overl / max(neigh[k], 1),
                        us_per_contact=1e6 * pairs[k] / (steps * max(overl, 1)),
                        rss_mb=rss / 1024.0, ke_settled=kes, ke_end=ke[k - 2] if len(ke) > k - 2 else float("nan"),
                        load=loads.get(name, "")))
    return out


rows = []
for name in ("sphere", "ar1", "ar2", "ar1half"):
    if os.path.exists(os.path.join(work, name + ".screen")):
        rows += runs(name)
sph = next(r for r in rows if r["run"] == "sphere")
for r in rows:
    r["ratio_loop"] = r["us_per_ps"] / sph["us_per_ps"]
    r["ratio_pair"] = r["pair_us_per_ps"] / sph["pair_us_per_ps"]
keys = ["run", "method", "n", "steps", "loop", "pair", "us_per_ps", "pair_us_per_ps", "ratio_loop",
        "ratio_pair", "neigh", "within_skin", "overlaps", "narrow_share", "us_per_contact", "rss_mb",
        "ke_settled", "ke_end", "load"]
with open(os.path.join(res, "benchmark.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(keys)
    for r in rows:
        w.writerow([r[k] for k in keys])
stamp = open(os.path.join(res, "stamp.txt")).read()
md = ["# perf-polyhedra results", "", "```", stamp.strip(), "```", "",
      "| scene | method | grains | loop us/particle-step | pair us/particle-step | loop ratio vs spheres | pair ratio | neighbour pairs | bounding overlaps (reach narrow phase) | share | pair us per overlap-pair-step | peak RSS MB | load |",
      "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
for r in rows:
    md.append(f"| {r['run']} | {r['method'] if r['run'] != 'sphere' else 'hertz/mindlin'} | {r['n']} | {r['us_per_ps']:.3f} | {r['pair_us_per_ps']:.3f} | "
              f"{r['ratio_loop']:.1f} | {r['ratio_pair']:.1f} | {r['neigh']} | {r['overlaps']} | {r['narrow_share']:.2f} | "
              f"{r['us_per_contact']:.3f} | {r['rss_mb']:.0f} | {r['load']} |")
open(os.path.join(res, "benchmark.md"), "w").write("\n".join(md) + "\n")
print("\n".join(md))
fast = [r for r in rows if r["method"] == "fast" and r["run"] in ("ar1", "ar2")]
ok = all(r["ratio_loop"] <= 5.0 for r in fast)
for r in fast:
    print(f"target: {r['run']} fast / spheres = {r['ratio_loop']:.1f}x (target <= 5x): {'met' if r['ratio_loop'] <= 5 else 'MISSED'}")
half = [r for r in rows if r["run"] == "ar1half"]
for h in half:
    full = next(r for r in rows if r["run"] == "ar1" and r["method"] == h["method"])
    print(f"scaling {h['method']}: {h['n']} grains {h['us_per_ps']:.3f} us/particle-step, {full['n']} grains {full['us_per_ps']:.3f}")
sys.exit(1 if (strict and not ok) else 0)
