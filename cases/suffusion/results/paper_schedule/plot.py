"""Fig. 12-style plot of the spheres' run of the paper's schedule at medium (partial): the shares of
the inserted fines above the top filter, permeable (below it) and out of the bottom against time,
with the paper's values at 12 s. Usage: /usr/bin/python3 plot.py  (reads and writes beside it)."""
import csv, os
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
rows = [r for r in csv.reader(l for l in open(os.path.join(here, "sphere_fines_timeseries.csv")) if not l.startswith("#"))]
head, data = rows[0], [list(map(float, r)) for r in rows[1:]]
col = {name: k for k, name in enumerate(head)}
data = [r for r in data if r[col["inserted"]] > 0]
t = [r[col["t"]] for r in data]
share = lambda name: [100.0 * r[col[name]] / r[col["inserted"]] for r in data]
fig, ax = plt.subplots(figsize=(7, 4.2))
for name, label, colour, paper in (("permeable", "permeable (below the top filter)", "C0", 62.11),
                                   ("above_top_filter", "above the top filter", "C1", 37.89),
                                   ("below_bottom_filter", "out of the bottom", "C2", 6.48)):
    ax.plot(t, share(name), color=colour, label=label)
    ax.plot([12.0], [paper], "o", color=colour, mfc="none")
ax.axvspan(1.0, 7.0, color="0.92", zorder=0, label="fines inlet open (1-7 s)")
ax.set_xlim(0, 12.5); ax.set_ylim(0, 100)
ax.set_xlabel("t in stage 3 [s]"); ax.set_ylabel("share of the inserted fines [%]")
ax.set_title("spheres, medium, the paper's schedule (to %.2f s; circles: the paper at 12 s)" % t[-1], fontsize=9)
ax.legend(fontsize=8, loc="center right")
fig.tight_layout()
fig.savefig(os.path.join(here, "sphere_fig12.png"), dpi=110)
print("written", os.path.join(here, "sphere_fig12.png"))
