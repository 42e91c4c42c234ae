"""The filter plate's effect (README.md here): the shares of the inserted fines above the top
filter and permeable against time, one line style per bar width, from the
runs' fines_timeseries.csv copied beside this script as bars_<WIDTH>_fines_timeseries.csv.
Usage: /usr/bin/python3 plot.py  (reads and writes beside it)."""
import csv, glob, os, re
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
fig, ax = plt.subplots(figsize=(9, 4.2))
styles = ["-", "--", ":", "-."]
files = sorted(glob.glob(os.path.join(here, "bars_*_fines_timeseries.csv")),
               key=lambda f: float(re.search(r"bars_([0-9.]+)_", f).group(1)))
for k, path in enumerate(files):
    width = float(re.search(r"bars_([0-9.]+)_", path).group(1))
    rows = [r for r in csv.reader(l for l in open(path) if not l.startswith("#"))]
    head = rows[0]
    data = [list(map(float, r)) for r in rows[1:] if r[0] != head[0]]
    col = {name: i for i, name in enumerate(head)}
    data = [r for r in data if r[col["inserted"]] > 0]
    t = [r[col["t"]] for r in data]
    share = lambda name: [100.0 * r[col[name]] / r[col["inserted"]] for r in data]
    name = "ideal filter (bars 0)" if width == 0 else "bars %.1f mm (%.0f %% open)" % (width * 1e3, 100 * (2.0 / (2.0 + width * 1e3)) ** 2)
    for what, colour in (("permeable", "C0"), ("above_top_filter", "C1")):
        ax.plot(t, share(what), styles[k % len(styles)], color=colour,
                label=f"{what.replace('_', ' ')}, {name}")
ax.set_ylim(0, 100)
ax.set_xlabel("t in stage 3 [s]"); ax.set_ylabel("share of the inserted fines [%]")
ax.set_title("spheres, medium (inlet 0.2-1.2 s): 2 mm holes, bar width varied (none out of the bottom by 1.7 s)", fontsize=9)
ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
fig.tight_layout()
fig.savefig(os.path.join(here, "filter_plate.png"), dpi=110)
print("written", os.path.join(here, "filter_plate.png"))
