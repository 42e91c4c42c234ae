#!/usr/bin/python3
"""Summarises runs.csv of run.sh into results/benchmark.csv and results/benchmark.md.
Usage: summarise.py RUNS.csv RESULTS_DIR COMMIT DIRTY_FILES ; exit 2 if the target is missed."""
import csv, datetime, os, platform, subprocess, sys

runs_csv, out_dir, commit, dirty = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
rows = list(csv.DictReader(open(runs_csv)))
TARGET = 1.2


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
    run = r["run"]
    n = int(r["atoms"]) * int(r["steps"])
    loop, pair, rss = float(r["loop_s"]), float(r["pair_s"]), int(r["max_rss_kb"])
    b = best.setdefault(run, {"loop": loop, "pair": pair, "rss": rss, "n": n, "exe": r["executable"],
                              "model": r["model"], "reps": 0, "loads": []})
    b["loop"], b["pair"], b["rss"] = min(b["loop"], loop), min(b["pair"], pair), max(b["rss"], rss)
    b["reps"] += 1
    b["loads"].append(r["load1"])

label = {"idem": "liggghts-idem, pair hertz/mindlin + wall/hertz/mindlin",
         "stock": "liggghts-idem, pair gran model hertz tangential history + wall/gran",
         "plain": "/usr/bin/liggghts, pair gran model hertz tangential history + wall/gran"}
ratio_loop = best["idem"]["loop"] / best["stock"]["loop"]
ratio_pair = best["idem"]["pair"] / best["stock"]["pair"]
ratio_exe = best["stock"]["loop"] / best["plain"]["loop"]
met = ratio_loop <= TARGET

os.makedirs(out_dir, exist_ok=True)
with open(os.path.join(out_dir, "benchmark.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["# date", stamp["date"], "commit", stamp["commit"], "cpu", stamp["cpu"], "nproc", stamp["nproc"]])
    w.writerow(["# uname", stamp["uname"]])
    w.writerow(["run", "description", "atoms", "steps", "repeats", "min_loop_s", "min_pair_s",
                "loop_ns_per_particle_step", "pair_ns_per_particle_step", "max_rss_kb",
                "loop_ratio_to_stock", "pair_ratio_to_stock", "load1_at_start"])
    for run in ("idem", "stock", "plain"):
        b = best[run]
        w.writerow([run, label[run], b["n"] // int(rows[0]["steps"]), rows[0]["steps"], b["reps"],
                    "%.4f" % b["loop"], "%.4f" % b["pair"], "%.1f" % (1e9 * b["loop"] / b["n"]),
                    "%.1f" % (1e9 * b["pair"] / b["n"]), b["rss"],
                    "%.3f" % (b["loop"] / best["stock"]["loop"]), "%.3f" % (b["pair"] / best["stock"]["pair"]),
                    " ".join(b["loads"])])
    w.writerow([])
    w.writerow(["run", "repeat", "loop_s", "pair_s", "max_rss_kb", "load1"])
    for r in rows:
        w.writerow([r["run"], r["repeat"], r["loop_s"], r["pair_s"], r["max_rss_kb"], r["load1"]])

md = []
md.append("# benchmark-spheres results\n")
md.append("- date: %s\n- commit: `%s`\n- machine: `%s`, nproc %s, CPU %s\n" %
          (stamp["date"], stamp["commit"], stamp["uname"], stamp["nproc"], stamp["cpu"]))
md.append("- scene: %d settled spheres (radii 0.8-1.0 mm, E = 10 MPa, nu 0.3, e 0.5, mu 0.5), "
          "5 plane walls, gravity, %s steps of 1.4e-5 s, 1 MPI rank; minimum of %d repeats "
          "(1-min load averages at the start of each run: see benchmark.csv)\n" %
          (best["idem"]["n"] // int(rows[0]["steps"]), rows[0]["steps"], best["idem"]["reps"]))
md.append("\n| run | what | loop [ns/particle-step] | pair [ns/particle-step] | loop vs stock | pair vs stock | max RSS [MB] |\n")
md.append("|---|---|---:|---:|---:|---:|---:|\n")
for run in ("idem", "stock", "plain"):
    b = best[run]
    md.append("| %s | %s | %.1f | %.1f | %.3f | %.3f | %.1f |\n" % (
        run, label[run], 1e9 * b["loop"] / b["n"], 1e9 * b["pair"] / b["n"],
        b["loop"] / best["stock"]["loop"], b["pair"] / best["stock"]["pair"], b["rss"] / 1024.0))
md.append("\nhertz/mindlin / stock: **%.2fx** (loop), %.2fx (pair). Target <= %.1fx: **%s**. "
          "liggghts-idem / liggghts with the same stock pair: %.3fx (loop).\n" %
          (ratio_loop, ratio_pair, TARGET, "met" if met else "MISSED", ratio_exe))
md.append("\nWall-clock figures on a shared 2-core machine: compare the load averages in benchmark.csv; "
          "README.md has the instruction counts (callgrind), which do not depend on the load.\n")
open(os.path.join(out_dir, "benchmark.md"), "w").write("".join(md))
print("".join(md))
print("hertz/mindlin cost ratio (loop) %.3f, (pair) %.3f; executable ratio %.3f; target %s" %
      (ratio_loop, ratio_pair, ratio_exe, "met" if met else "MISSED"))
sys.exit(0 if met else 2)
