#!/usr/bin/python3
"""Summarises runs.csv of run.sh into results/benchmark.csv and results/benchmark.md.
Usage: summarise.py RUNS.csv RESULTS_DIR COMMIT DIRTY_FILES ; exit 2 if a target is missed."""
import csv, datetime, os, subprocess, sys

runs_csv, out_dir, commit, dirty = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
rows = list(csv.DictReader(open(runs_csv)))
# issue 18: loop cost against stock gran hertz/history (+ wall/gran)
TARGETS = {"idem": 1.5, "idemhist": 1.1}
WALL_TARGET = 1.2
WALL_CONTACTS = 1600  # walls.in: every grain rests on the floor, none touches a side wall


def cpu_model():
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return "unknown"


stamp = {
    "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
    "commit": commit + (" (+%d uncommitted files under liggghts-plugins/)" % dirty if dirty else ""),
    "uname": subprocess.run(["uname", "-a"], capture_output=True, text=True).stdout.strip(),
    "nproc": subprocess.run(["nproc"], capture_output=True, text=True).stdout.strip(),
    "cpu": cpu_model(),
}
best = {}
for r in rows:
    n = int(r["atoms"]) * int(r["steps"])
    loop, pair, rss = float(r["loop_s"]), float(r["pair_s"]), int(r["max_rss_kb"])
    b = best.setdefault(r["run"], {"loop": loop, "pair": pair, "rss": rss, "n": n, "atoms": int(r["atoms"]),
                                   "steps": int(r["steps"]), "reps": 0, "loads": []})
    b["loop"], b["pair"], b["rss"] = min(b["loop"], loop), min(b["pair"], pair), max(b["rss"], rss)
    b["reps"] += 1
    b["loads"].append(r["load1"])
steps = int(next(r for r in rows if r["run"] == "idem")["steps"])

label = {"idem": "liggghts-idem, pair hertz/mindlin + wall/hertz/mindlin",
         "idemhist": "liggghts-idem, pair hertz/mindlin tangential history + wall/hertz/mindlin tangential history",
         "stock": "liggghts-idem, pair gran model hertz tangential history + wall/gran",
         "plain": "/usr/bin/liggghts, pair gran model hertz tangential history + wall/gran"}
packing = [run for run in ("idem", "idemhist", "stock", "plain") if run in best]
ratio = {run: best[run]["loop"] / best["stock"]["loop"] for run in packing}
ratio_pair = {run: best[run]["pair"] / best["stock"]["pair"] for run in packing}
# the walls alone: loop with the five walls minus the same run without them
walls = {}
for model in ("idem", "idemhist", "stock"):
    w, nw = best.get("walls_" + model), best.get("nowalls_" + model)
    if w and nw:
        walls[model] = (w["loop"] - nw["loop"]) / (WALL_CONTACTS * w["steps"])
wall_ratio = {m: walls[m] / walls["stock"] for m in walls}
verdicts = []
for run, target in TARGETS.items():
    verdicts.append((f"{run} loop / stock", ratio[run], target))
for m in ("idem", "idemhist"):
    verdicts.append((f"walls of {m} / stock wall/gran", wall_ratio[m], WALL_TARGET))
met = all(value <= target for _, value, target in verdicts)

os.makedirs(out_dir, exist_ok=True)
with open(os.path.join(out_dir, "benchmark.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["# date", stamp["date"], "commit", stamp["commit"], "cpu", stamp["cpu"], "nproc", stamp["nproc"]])
    w.writerow(["# uname", stamp["uname"]])
    w.writerow(["run", "description", "atoms", "steps", "repeats", "min_loop_s", "min_pair_s",
                "loop_ns_per_particle_step", "pair_ns_per_particle_step", "max_rss_kb",
                "loop_ratio_to_stock", "pair_ratio_to_stock", "load1_at_start"])
    for run in packing:
        b = best[run]
        w.writerow([run, label[run], b["atoms"], steps, b["reps"], "%.4f" % b["loop"], "%.4f" % b["pair"],
                    "%.1f" % (1e9 * b["loop"] / b["n"]), "%.1f" % (1e9 * b["pair"] / b["n"]), b["rss"],
                    "%.3f" % ratio[run], "%.3f" % ratio_pair[run], " ".join(b["loads"])])
    w.writerow([])
    w.writerow(["walls_model", "walls_ns_per_wall_contact_step", "ratio_to_stock_wall_gran",
                "min_loop_with_walls_s", "min_loop_without_walls_s"])
    for m in walls:
        w.writerow([m, "%.2f" % (1e9 * walls[m]), "%.3f" % wall_ratio[m],
                    "%.4f" % best["walls_" + m]["loop"], "%.4f" % best["nowalls_" + m]["loop"]])
    w.writerow([])
    w.writerow(["run", "repeat", "loop_s", "pair_s", "max_rss_kb", "load1"])
    for r in rows:
        w.writerow([r["run"], r["repeat"], r["loop_s"], r["pair_s"], r["max_rss_kb"], r["load1"]])

md = ["# benchmark-spheres results\n\n"]
md.append("- date: %s\n- commit: `%s`\n- machine: `%s`, nproc %s, CPU %s\n" %
          (stamp["date"], stamp["commit"], stamp["uname"], stamp["nproc"], stamp["cpu"]))
md.append("- scene: %d settled spheres (radii 0.8-1.0 mm, E = 10 MPa, nu 0.3, e 0.5, mu 0.5), "
          "5 plane walls, gravity, %d steps of 1.4e-5 s, 1 MPI rank; minimum of %d repeats "
          "(1-min load averages at the start of each run: see benchmark.csv)\n" %
          (best["idem"]["atoms"], steps, best["idem"]["reps"]))
md.append("\n| run | what | loop [ns/particle-step] | pair [ns/particle-step] | loop vs stock | pair vs stock | max RSS [MB] |\n")
md.append("|---|---|---:|---:|---:|---:|---:|\n")
for run in packing:
    b = best[run]
    md.append("| %s | %s | %.1f | %.1f | %.3f | %.3f | %.1f |\n" % (
        run, label[run], 1e9 * b["loop"] / b["n"], 1e9 * b["pair"] / b["n"], ratio[run], ratio_pair[run],
        b["rss"] / 1024.0))
md.append("\nThe walls alone (walls.in: %d spheres resting apart on the floor, five walls, %d steps): "
          "loop with the walls minus the same run without them, per wall contact and step:\n\n" %
          (WALL_CONTACTS, best["walls_stock"]["steps"]))
md.append("| walls | ns per wall contact-step | vs stock wall/gran |\n|---|---:|---:|\n")
for m in walls:
    md.append("| %s | %.1f | %.3f |\n" % ({"idem": "wall/hertz/mindlin", "idemhist": "wall/hertz/mindlin tangential history",
                                           "stock": "wall/gran model hertz tangential history"}[m],
                                          1e9 * walls[m], wall_ratio[m]))
md.append("\nTargets (issue 18):\n\n")
for what, value, target in verdicts:
    md.append("- %s: **%.2fx** (target <= %.1fx): **%s**\n" % (what, value, target, "met" if value <= target else "MISSED"))
md.append("- liggghts-idem / liggghts with the same stock script: %.3fx (loop)\n" % ratio["plain"] if "plain" in ratio else "")
md.append("\nWall-clock figures on a shared 2-core machine: compare the load averages in benchmark.csv; "
          "README.md has the instruction counts (callgrind), which do not depend on the load.\n")
open(os.path.join(out_dir, "benchmark.md"), "w").write("".join(md))
print("".join(md))
sys.exit(0 if met else 2)
