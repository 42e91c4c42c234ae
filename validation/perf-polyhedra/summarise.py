#!/usr/bin/python3
"""Summarise the benchmark runs of run.sh: cost per particle-step and per contact, ratios,
peak memory, share of neighbour pairs that reach the narrow phase."""
import csv, os, re, sys
import numpy as np
from scipy.spatial import cKDTree

work, res = sys.argv[1], sys.argv[2]
strict = "--strict" in sys.argv
loads = dict(l.split() for l in open(os.path.join(work, "loads.txt")))


def peak_rss_kb(name):  # /usr/bin/time -v "Maximum resident set size" of NAME's process
    return int(re.search(r"Maximum resident set size \(kbytes\): (\d+)",
                         open(os.path.join(work, name + ".time")).read()).group(1))


def snapshot_overlaps(path, skin=0.001):
    """A dump `id x y z radius` -> (bounding-sphere overlaps, pairs within the skin): the pairs
    that reach the narrow phase; for spheres the true contacts."""
    lines = open(path).read().split("\n")
    i = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    a = np.array(" ".join(lines[i + 1:]).split(), float).reshape(-1, 5)
    tree = cKDTree(a[:, 1:4])
    cand = tree.query_pairs(2 * a[:, 4].max() + skin, output_type="ndarray")
    if len(cand) == 0:
        return 0, 0
    d = np.linalg.norm(a[cand[:, 0], 1:4] - a[cand[:, 1], 1:4], axis=1)
    rs = a[cand[:, 0], 4] + a[cand[:, 1], 4]
    return int((d < rs).sum()), int((d < rs + skin).sum())


def local_entries(path):  # rows of a `dump local` file (compute pair/idem/local: true contacts)
    cl = open(path).read().split("\n")
    j = next(k for k, l in enumerate(cl) if l.startswith("ITEM: ENTRIES"))
    return sum(1 for l in cl[j + 1:] if len(l.split()) >= 3)


def cpu_share(name):  # share of a core the whole process got (the machine is shared)
    m = re.search(r"Percent of CPU this job got: (\d+)%", open(os.path.join(work, name + ".time")).read())
    return int(m.group(1)) if m else None


def runs(name):
    text = open(os.path.join(work, name + ".screen")).read()
    rss = peak_rss_kb(name)
    # the LIGGGHTS runs: [settle, run 0 (snapshot), fast, (exact)]
    loops = re.findall(r"Loop time of (\S+) on \d+ procs for (\d+) steps with (\d+) atoms", text)
    pairs = [float(x) for x in re.findall(r"Pair  time \(%\) = (\S+)", text)]
    neigh = [int(x) for x in re.findall(r"Total # of neighbors = (\d+)", text)]
    ke = [float(x) for x in re.findall(r"BENCH end ke (\S+)", text)]
    kes = float(re.search(r"BENCH settled n \d+ ke (\S+)", text).group(1))
    # bounding-sphere overlaps in the settled snapshot = pairs that reach the narrow phase
    overl, within_skin = snapshot_overlaps(os.path.join(work, name + ".snap"))
    contacts = None  # true particle-particle contacts at the snapshot (run.sh --yade only)
    cpath = os.path.join(work, name + ".contacts")
    if os.path.exists(cpath):
        contacts = local_entries(cpath)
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
                        rss_mb=rss / 1024.0, contacts=contacts, ke_settled=kes, ke_end=ke[k - 2] if len(ke) > k - 2 else float("nan"),
                        load=loads.get(name, "")))
    return out


def write_table(rows, keys, csv_name, stamp_name, title, header):
    """rows -> results/<csv_name> (keys as columns); returns the stamp and the markdown head."""
    with open(os.path.join(res, csv_name), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(keys)
        for r in rows:
            w.writerow([r[k] for k in keys])
    stamp = open(os.path.join(res, stamp_name)).read()
    return stamp, md_head(title, stamp, header)


def md_head(title, stamp, header):
    """A markdown title, the stamp in a code block, the table's head (text columns first:
    named scene* or method, left-aligned; the others right-aligned)."""
    return [title, "", "```", stamp.strip(), "```", "", "| " + " | ".join(header) + " |",
            "|---" * sum(1 for h in header if h.startswith("scene") or h == "method") +
            "|---:" * sum(1 for h in header if not (h.startswith("scene") or h == "method")) + "|"]


def scaling():
    """run.sh --scaling: cost per particle-step against the number of grains (same bed height)."""
    names = sorted({f[:-len(".screen")] for f in os.listdir(work) if f.endswith(".screen")},
                   key=lambda n: (n.split("_")[0], int(n.split("_")[1])))
    rows = [r for n in names for r in runs(n)]
    for r in rows:
        r["kind"] = r["run"].split("_")[0]
    sph = {r["n"]: r for r in rows if r["kind"] == "sphere"}
    for r in rows:
        s = sph.get(r["n"])
        r["ratio_loop"] = r["us_per_ps"] / s["us_per_ps"] if s else float("nan")
        r["overlaps_per_grain"] = r["overlaps"] / r["n"]
        # the share of a core the whole process got (settling and start-up included): below ~90 %
        # in a long run, other jobs took the core and the wall-clock figures are inflated
        r["cpu_pct"] = cpu_share(r["run"])
    keys = ["run", "kind", "n", "steps", "loop", "pair", "us_per_ps", "pair_us_per_ps", "ratio_loop",
            "neigh", "overlaps", "overlaps_per_grain", "us_per_contact", "rss_mb", "cpu_pct",
            "ke_settled", "ke_end", "load"]
    stamp, md = write_table(rows, keys, "scaling.csv", "scaling_stamp.txt",
                            "# perf-polyhedra: cost against the number of grains (run.sh --scaling)",
                            ["scene", "grains", "loop us/particle-step", "pair us/particle-step", "polyhedra / spheres",
                             "bounding overlaps per grain", "pair us per overlap-pair-step", "peak RSS MB",
                             "CPU % of the process", "load"])
    for r in rows:
        md.append(f"| {'spheres hertz/mindlin' if r['kind'] == 'sphere' else 'AR 1.0 fast'} | {r['n']} | {r['us_per_ps']:.3f} | "
                  f"{r['pair_us_per_ps']:.3f} | {r['ratio_loop']:.1f} | {r['overlaps_per_grain']:.2f} | {r['us_per_contact']:.3f} | "
                  f"{r['rss_mb']:.0f} | {r['cpu_pct']} | {r['load']} |")
    for kind in ("sphere", "ar1"):
        k = [r for r in rows if r["kind"] == kind]
        if len(k) >= 2:
            lo, hi = k[0], k[-1]
            md.append("")
            md.append(f"{kind}: {lo['n']} -> {hi['n']} grains ({hi['n'] / lo['n']:.0f}x): cost per particle-step "
                      f"x{hi['us_per_ps'] / lo['us_per_ps']:.2f} (wall clock; 1.00 = linear in the number of grains)")
    open(os.path.join(res, "scaling.md"), "w").write("\n".join(md) + "\n")
    print("\n".join(md))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for kind, lab in (("sphere", "spheres, hertz/mindlin"), ("ar1", "25-corner polyhedra AR 1.0, detection fast")):
        k = [r for r in rows if r["kind"] == kind]
        ax.loglog([r["n"] for r in k], [r["us_per_ps"] for r in k], "o-", label=lab)
    ax.set_xlabel("grains (bed of 20 layers)")
    ax.set_ylabel("loop time per particle-step [us]")
    ax.set_title("cost against size (flat = linear)\n" + stamp.strip(), fontsize=6)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(res, "scaling.png"), dpi=120)
    sys.exit(0)


def ranks():
    """run.sh --ranks: the same bed on 1 and 2 MPI ranks: speed-up and parallel efficiency."""
    rows = [r for n in ("sphere_np1", "sphere_np2", "ar1_np1", "ar1_np2") for r in runs(n)]
    for r in rows:
        r["kind"], r["ranks"] = r["run"].split("_")[0], int(r["run"].split("_np")[1])
        one = next(o for o in rows if o["kind"] == r["kind"] and o["ranks"] == 1)
        r["speedup"] = one["loop"] / r["loop"]
        r["efficiency"] = r["speedup"] / r["ranks"]
        r["core_us_per_ps"] = r["ranks"] * r["us_per_ps"]
    keys = ["run", "kind", "ranks", "n", "steps", "loop", "us_per_ps", "core_us_per_ps", "speedup", "efficiency",
            "rss_mb", "load"]
    stamp, md = write_table(rows, keys, "ranks.csv", "ranks_stamp.txt",
                            "# perf-polyhedra: 1 against 2 MPI ranks (run.sh --ranks)",
                            ["scene", "ranks", "grains", "loop s", "us per particle-step (wall)",
                             "core-us per particle-step", "speed-up", "parallel efficiency", "load"])
    for r in rows:
        md.append(f"| {'spheres hertz/mindlin' if r['kind'] == 'sphere' else 'AR 1.0 fast'} | {r['ranks']} | {r['n']} | "
                  f"{r['loop']:.2f} | {r['us_per_ps']:.3f} | {r['core_us_per_ps']:.3f} | {r['speedup']:.2f} | "
                  f"{r['efficiency']:.2f} | {r['load']} |")
    open(os.path.join(res, "ranks.md"), "w").write("\n".join(md) + "\n")
    print("\n".join(md))
    sys.exit(0)


def poured():
    """poured.sh: the poured bed (stock spheres, hertz/mindlin spheres, polyhedra AR 0.5 / 1.0 /
    2.0 from settled restarts) and the 50 000-grain memory row. Writes TAG.csv, TAG_memory.csv
    (--memory) and TAG.md (both tables, each with its stamp), from the CSVs in res."""
    tag = sys.argv[sys.argv.index("--tag") + 1]
    memory_only = "--memory-only" in sys.argv
    names = dict(stock="stock LIGGGHTS gran hertz/history + wall/gran",
                 sphere="hertz/mindlin + wall/hertz/mindlin",
                 spherehist="hertz/mindlin tangential history + wall/hertz/mindlin tangential history")
    def method(run):
        return names.get(run, "polyhedron/hertz/mindlin fast + wall/polyhedron")

    def scene(run):
        return "spheres" if run in ("stock", "sphere", "spherehist") else "25 corners AR " + format(float(run[2:]), ".1f")

    def bench(text, key):  # the fields of a `BENCH key a 1 b 2` line as a dict of strings
        m = re.search(r"^BENCH " + key + r" (.*)$", text, re.M)
        f = m.group(1).split() if m else []
        return dict(zip(f[0::2], f[1::2]))

    def cpu_seconds(path):  # the main thread's schedstat (ns) if there, else utime + stime (ticks)
        f = open(path).read().split()
        return int(f[2]) * 1e-9 if len(f) >= 3 else sum(int(x) for x in f[:2]) / clk

    clk = os.sysconf("SC_CLK_TCK")
    present = [r for r in ("stock", "sphere", "spherehist", "ar0.5", "ar1", "ar2")
               if os.path.exists(os.path.join(work, r + ".screen"))]
    if not memory_only:
        rows = []
        for run in present:
            text = open(os.path.join(work, run + ".screen")).read()
            timed = text.split("BENCH begin timed", 1)[1]
            t, steps, n = re.search(r"Loop time of (\S+) on \d+ procs for (\d+) steps with (\d+) atoms", timed).groups()
            t, steps, n = float(t), int(steps), int(n)
            pair = float(re.search(r"Pair  time \(%\) = (\S+)", timed).group(1))
            cpu = cpu_seconds(os.path.join(work, run + ".cpu1")) - cpu_seconds(os.path.join(work, run + ".cpu0"))
            ov = [snapshot_overlaps(os.path.join(work, f"{run}_{k}.snap"))[0] for k in (0, 1)]
            if run == "stock":  # spheres: the bounding-sphere overlaps are the true contacts
                con = ov
            else:
                con = [local_entries(os.path.join(work, f"{run}_{k}.contacts")) for k in (0, 1)]
            bed = "stock" if run in ("stock", "sphere", "spherehist") else run
            ptext = open(os.path.join(work, f"pour_{bed}.screen")).read()
            pl = re.search(r"Loop time of (\S+) on \d+ procs for (\d+) steps", ptext)
            settled, pour_info = bench(ptext, "settled"), bench(ptext, "pour")
            r = dict(run=run, scene=scene(run), method=method(run), n=n, steps=steps, loop=t, pair=pair, cpu=cpu,
                     us_per_ps=1e6 * t / (n * steps), pair_us_per_ps=1e6 * pair / (n * steps),
                     cpu_us_per_ps=1e6 * cpu / (n * steps),
                     contacts_start=con[0], contacts_end=con[1], contacts=0.5 * (con[0] + con[1]),
                     overlaps=0.5 * (ov[0] + ov[1]))
            r["contacts_per_grain"] = r["contacts"] / n
            r["overlaps_per_grain"] = r["overlaps"] / n
            r["loop_us_per_contact"] = 1e6 * t / (steps * max(r["contacts"], 1))
            r["pair_us_per_contact"] = 1e6 * pair / (steps * max(r["contacts"], 1))
            r.update(rss_mb=peak_rss_kb(run) / 1024.0, cpu_pct=cpu_share(run),
                     bounding_ratio=float(pour_info.get("bounding_ratio", "nan")), bed=bed,
                     pour_steps=int(pl.group(2)) if pl else 0, pour_loop=float(pl.group(1)) if pl else float("nan"),
                     bed_top=float(settled.get("zmax", "nan")), ke_settled=float(settled.get("ke", "nan")),
                     ke_warm=float(bench(text, "warm").get("ke", "nan")),
                     ke_end=float(bench(text, "end timed").get("ke", "nan")), load=loads.get(run, ""))
            rows.append(r)
        ref = next((r for r in rows if r["run"] == "stock"), None)
        for r in rows:
            for k, v in (("ratio_loop", "us_per_ps"), ("ratio_pair", "pair_us_per_ps"), ("ratio_cpu", "cpu_us_per_ps")):
                r[k] = r[v] / ref[v] if ref else float("nan")
        keys = ["run", "scene", "method", "n", "steps", "loop", "pair", "cpu", "us_per_ps", "pair_us_per_ps",
                "cpu_us_per_ps", "ratio_loop", "ratio_pair", "ratio_cpu", "contacts_start", "contacts_end", "contacts",
                "contacts_per_grain", "overlaps", "overlaps_per_grain", "loop_us_per_contact", "pair_us_per_contact",
                "rss_mb", "cpu_pct", "bounding_ratio", "bed", "pour_steps", "pour_loop", "bed_top", "ke_settled",
                "ke_warm", "ke_end", "load"]
        write_table(rows, keys, tag + ".csv", tag + "_stamp.txt", "", [])
    mem_present = [r for r in ("stock", "sphere", "ar0.5", "ar1", "ar2")
                   if os.path.exists(os.path.join(work, "mem_" + r + ".screen"))]
    if mem_present:
        mrows = []
        for run in mem_present:
            name = "mem_" + run
            text = open(os.path.join(work, name + ".screen")).read()
            steps, n = re.search(r"Loop time of \S+ on \d+ procs for (\d+) steps with (\d+) atoms", text).groups()
            hwm = re.search(r"VmHWM:\s*(\d+) kB", open(os.path.join(work, name + ".hwm")).read()).group(1)
            ov = snapshot_overlaps(os.path.join(work, name + ".snap"))[0]
            con = ov if run == "stock" else local_entries(os.path.join(work, name + ".contacts"))
            mrows.append(dict(run=run, scene=scene(run), method=method(run), n=int(n), steps=int(steps),
                              hwm_mb=int(hwm) / 1024.0, rss_mb=peak_rss_kb(name) / 1024.0,
                              contacts=con, contacts_per_grain=con / int(n), overlaps=ov, overlaps_per_grain=ov / int(n),
                              ke_end=float(bench(text, "end").get("ke", "nan")), load=loads.get(name, "")))
        for base in ("stock", "sphere"):
            b = next((m for m in mrows if m["run"] == base), None)
            for m in mrows:
                m["bytes_beyond_" + base] = (1024.0 * 1024.0 * (m["hwm_mb"] - b["hwm_mb"]) / m["n"]) if b else float("nan")
        mkeys = ["run", "scene", "method", "n", "steps", "hwm_mb", "rss_mb", "bytes_beyond_stock", "bytes_beyond_sphere",
                 "contacts", "contacts_per_grain", "overlaps", "overlaps_per_grain", "ke_end", "load"]
        if memory_only:
            write_table(mrows, mkeys, tag + "_memory.csv", tag + "_memory_stamp.txt", "", [])
        else:  # the memory row of this invocation: its stamp is the invocation's
            open(os.path.join(res, tag + "_memory_stamp.txt"), "w").write(open(os.path.join(res, tag + "_stamp.txt")).read())
            write_table(mrows, mkeys, tag + "_memory.csv", tag + "_memory_stamp.txt", "", [])

    def read(csv_name):
        path = os.path.join(res, csv_name)
        return list(csv.DictReader(open(path))) if os.path.exists(path) else []

    def f(v, spec):
        try:
            return format(float(v), spec)
        except (TypeError, ValueError):
            return str(v)
    md, notes = [], []
    trows = read(tag + ".csv")
    if trows:
        md += md_head("# perf-polyhedra: the poured bed (poured.sh)", open(os.path.join(res, tag + "_stamp.txt")).read(),
                      ["scene", "method", "grains", "loop us/particle-step", "pair us/particle-step",
                       "loop vs stock", "pair vs stock", "CPU us/particle-step", "CPU vs stock", "true contacts",
                       "contacts per grain", "loop us per contact-step", "pair us per contact-step",
                       "bounding overlaps per grain", "peak RSS MB", "CPU % of process", "load"])
        for r in trows:
            md.append(f"| {r['scene']} | {r['method']} | {r['n']} | {f(r['us_per_ps'], '.3f')} | {f(r['pair_us_per_ps'], '.3f')} | "
                      f"{f(r['ratio_loop'], '.1f')} | {f(r['ratio_pair'], '.1f')} | {f(r['cpu_us_per_ps'], '.3f')} | "
                      f"{f(r['ratio_cpu'], '.1f')} | {f(r['contacts'], '.0f')} | {f(r['contacts_per_grain'], '.2f')} | "
                      f"{f(r['loop_us_per_contact'], '.3f')} | {f(r['pair_us_per_contact'], '.3f')} | "
                      f"{f(r['overlaps_per_grain'], '.2f')} | {f(r['rss_mb'], '.0f')} | {r['cpu_pct']} | {r['load']} |")
        md += ["", "Beds (settled by in.poured; the timed runs start from its restart):", "",
               "| scene | bounding / equivalent radius | pour + settling steps | pour loop s | top grain centre mm | "
               "kinetic energy J: settled / after warm-up / after timing |", "|---|---:|---:|---:|---:|---:|"]
        for r in trows:
            md.append(f"| {r['run']} (bed {r['bed']}) | {f(r['bounding_ratio'], '.3f')} | {r['pour_steps']} | "
                      f"{f(r['pour_loop'], '.1f')} | {f(1000 * float(r['bed_top']), '.1f')} | "
                      f"{f(r['ke_settled'], '.2e')} / {f(r['ke_warm'], '.2e')} / {f(r['ke_end'], '.2e')} |")
        for r in trows:
            for run, lim, issue in (("ar1", 8.0, 17), ("ar2", 12.0, 17), ("sphere", 1.5, 18), ("spherehist", 1.1, 18)):
                if r["run"] == run:
                    v = float(r["ratio_loop"])
                    notes.append(f"target: {run} loop / stock spheres = {v:.2f}x (issue {issue}: <= {lim:g}x): "
                                 f"{'met' if v <= lim else 'MISSED'} (CPU time: {float(r['ratio_cpu']):.2f}x)")
    mrows = read(tag + "_memory.csv")
    if mrows:
        if md:
            md.append("")
        md += md_head("## Memory (poured.sh --memory)", open(os.path.join(res, tag + "_memory_stamp.txt")).read(),
                      ["scene", "method", "grains", "steps", "peak RSS MB (VmHWM before output)", "peak RSS MB (time -v)",
                       "bytes per grain beyond stock spheres", "bytes per grain beyond hertz/mindlin spheres",
                       "true contacts per grain", "bounding overlaps per grain", "load"])
        for m in mrows:
            md.append(f"| {m['scene']} | {m['method']} | {m['n']} | {m['steps']} | {f(m['hwm_mb'], '.1f')} | "
                      f"{f(m['rss_mb'], '.1f')} | {f(m['bytes_beyond_stock'], '.0f')} | {f(m['bytes_beyond_sphere'], '.0f')} | "
                      f"{f(m['contacts_per_grain'], '.2f')} | {f(m['overlaps_per_grain'], '.2f')} | {m['load']} |")
        for m in mrows:
            if m["run"].startswith("ar"):
                v = float(m["bytes_beyond_stock"])
                notes.append(f"target: {m['run']} memory beyond stock spheres = {v:.0f} B per grain at {m['n']} grains "
                             f"(issue 17: <= 300 B): {'met' if v <= 300 else 'MISSED'} "
                             f"(beyond hertz/mindlin spheres: {float(m['bytes_beyond_sphere']):.0f} B)")
    if notes:
        md += [""] + ["- " + x for x in notes]
    open(os.path.join(res, tag + ".md"), "w").write("\n".join(md) + "\n")
    print("\n".join(md))
    sys.exit(1 if (strict and any("MISSED" in x for x in notes)) else 0)



if "--poured" in sys.argv:
    poured()
if "--scaling" in sys.argv:
    scaling()
if "--ranks" in sys.argv:
    ranks()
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
stamp, md = write_table(rows, keys, "benchmark.csv", "stamp.txt", "# perf-polyhedra results",
                        ["scene", "method", "grains", "loop us/particle-step", "pair us/particle-step",
                         "loop ratio vs spheres", "pair ratio", "neighbour pairs",
                         "bounding overlaps (reach narrow phase)", "share", "pair us per overlap-pair-step",
                         "peak RSS MB", "load"])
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
yade_out = os.path.join(work, "yade.out")
if os.path.exists(yade_out):  # run.sh --yade: the peer comparison on the settled AR 1.0 bed
    y = dict(l.strip().split("=", 1) for l in open(yade_out) if "=" in l)
    yrss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)",
                         open(os.path.join(work, "yade.time")).read()).group(1)) / 1024.0
    yn, ysteps, yloop = int(y["n"]), int(y["steps"]), float(y["loop"])
    ycont = int(y["touch_pp_start"])
    yrow = dict(code="Yade " + y.get("version", ""), method="Volumetric (CGAL)", n=yn, steps=ysteps,
                us_per_ps=float(y["us_per_ps"]), pair_us_per_ps=1e6 * float(y["interaction_loop"]) / (yn * ysteps),
                contacts=ycont, wall_contacts=int(y["touch_pw_start"]), narrow=int(y["pairs_start"]),
                rss_mb=yrss, load=loads.get("yade", y.get("load", "")))
    yrow["loop_us_per_contact"] = 1e6 * yloop / (ysteps * max(ycont, 1))
    yrow["pair_us_per_narrow"] = 1e6 * float(y["interaction_loop"]) / (ysteps * max(yrow["narrow"], 1))
    comp = []
    for r in rows:
        if r["run"] not in ("sphere", "ar1"):
            continue
        c = dict(code="iDEM", method=r["method"] if r["run"] != "sphere" else "spheres hertz/mindlin",
                 n=r["n"], steps=r["steps"], us_per_ps=r["us_per_ps"], pair_us_per_ps=r["pair_us_per_ps"],
                 contacts=r["contacts"], wall_contacts=None, narrow=r["overlaps"], rss_mb=r["rss_mb"],
                 load=r["load"])
        c["loop_us_per_contact"] = (1e6 * r["loop"] / (r["steps"] * r["contacts"])) if r["contacts"] else float("nan")
        c["pair_us_per_narrow"] = r["us_per_contact"]
        comp.append(c)
    comp.append(yrow)

    for c, name in zip(comp, ("sphere", "ar1", "ar1", "yade")):
        c["cpu_pct"] = cpu_share(name)
    for c in comp:
        c["yade_over_this_ps"] = yrow["us_per_ps"] / c["us_per_ps"]
        c["yade_over_this_contact"] = yrow["loop_us_per_contact"] / c["loop_us_per_contact"]
    ykeys = ["code", "method", "n", "steps", "us_per_ps", "pair_us_per_ps", "contacts", "wall_contacts",
             "loop_us_per_contact", "narrow", "pair_us_per_narrow", "yade_over_this_ps",
             "yade_over_this_contact", "rss_mb", "cpu_pct", "load"]
    with open(os.path.join(res, "yade.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(ykeys)
        for c in comp:
            w.writerow([c[k] for k in ykeys])

    def fmt(v, spec):
        return "" if v is None else format(v, spec)
    ymd = ["# perf-polyhedra: iDEM vs Yade on the settled AR 1.0 bed", "", "```", stamp.strip(),
           "yade: NRELAX=%s NSTEP=%s verletDist=%s kn=%.4g N/m^3 ks=%.4g N/m damping=%.3f threads=%s" % (
               y["nrelax"], y["steps"], y.get("verlet", "0"), float(y["kn"]), float(y["ks"]),
               float(y["damping"]), y["threads"]), "```", "",
           "| code | model | grains | timed steps | loop us/particle-step | pair (Yade: InteractionLoop) us/particle-step | "
           "particle contacts | wall contacts | loop us per contact-step | narrow-phase pairs | pair us per narrow-phase pair-step | "
           "Yade / this, per particle-step | Yade / this, per contact | peak RSS MB | CPU % of process | load |",
           "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for c in comp:
        ymd.append(f"| {c['code']} | {c['method']} | {c['n']} | {c['steps']} | {c['us_per_ps']:.3f} | {c['pair_us_per_ps']:.3f} | "
                   f"{fmt(c['contacts'], 'd')} | {fmt(c['wall_contacts'], 'd')} | {c['loop_us_per_contact']:.3f} | {c['narrow']} | "
                   f"{c['pair_us_per_narrow']:.3f} | {c['yade_over_this_ps']:.1f} | {c['yade_over_this_contact']:.1f} | "
                   f"{c['rss_mb']:.0f} | {fmt(c['cpu_pct'], 'd')} | {c['load']} |")
    if "cpu" in y:  # process time of the timed Yade steps (less sensitive to the shared machine)
        ymd += ["", "Yade's timed steps took %.1f s wall clock and %.1f s CPU (process time): %.1f us/particle-step "
                "of CPU time." % (yloop, float(y["cpu"]), 1e6 * float(y["cpu"]) / (yn * ysteps))]
    open(os.path.join(res, "yade.md"), "w").write("\n".join(ymd) + "\n")
    print()
    print("\n".join(ymd))
    for c in comp:
        if c["code"] == "iDEM" and c["method"] in ("fast", "exact"):
            print(f"target: Yade / iDEM {c['method']} = {c['yade_over_this_ps']:.1f}x per particle-step, "
                  f"{c['yade_over_this_contact']:.1f}x per contact (target >= 20x): "
                  f"{'met' if c['yade_over_this_ps'] >= 20 else 'MISSED'}")
sys.exit(1 if (strict and not ok) else 0)
