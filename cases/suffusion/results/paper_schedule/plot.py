"""Fig. 12-style plot of the spheres' runs of the paper's schedule at medium: the shares of the
inserted fines above the top filter, permeable (below it) and out of the bottom against time, with
the paper's values at 12 s; ideal filters (to 12 s) and, if sphere_bars_fines_timeseries.csv is
here, filter plates with 1 mm bars (as far as that run went). Usage: /usr/bin/python3 plot.py  (reads and writes beside it)."""
import os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "analysis"))
from suffusion_io import inserted_shares as shares  # noqa: E402
fig, ax = plt.subplots(figsize=(7, 4.2))
t, share = shares(os.path.join(here, "sphere_fines_timeseries.csv"))
for name, label, colour, paper in (("permeable", "permeable (below the top filter)", "C0", 62.11),
                                   ("above_top_filter", "above the top filter", "C1", 37.89),
                                   ("below_bottom_filter", "out of the bottom", "C2", 6.48)):
    ax.plot(t, share(name), color=colour, label=label + ", ideal filters")
    ax.plot([12.0], [paper], "o", color=colour, mfc="none")
bars = os.path.join(here, "sphere_bars_fines_timeseries.csv")  # BARS 0.001, as far as it ran
if os.path.exists(bars):
    tb, share_b = shares(bars)
    for name, label, colour in (("permeable", "permeable", "C0"), ("above_top_filter", "above the top filter", "C1"),
                                ("below_bottom_filter", "out of the bottom", "C2")):
        ax.plot(tb, share_b(name), "--", color=colour, label="%s, 1 mm bars (to %.1f s)" % (label, tb[-1]))
ax.axvspan(1.0, 7.0, color="0.92", zorder=0, label="fines inlet open (1-7 s)")
ax.set_xlim(0, 12.5); ax.set_ylim(0, 100)
ax.set_xlabel("t in stage 3 [s]"); ax.set_ylabel("share of the inserted fines [%]")
ax.set_title("spheres, medium, the paper's schedule (circles: the paper at 12 s)", fontsize=9)
ax.legend(fontsize=6.5, loc="center right")
fig.tight_layout()
fig.savefig(os.path.join(here, "sphere_fig12.png"), dpi=110)
print("written", os.path.join(here, "sphere_fig12.png"))
