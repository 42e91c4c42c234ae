"""Fig. 12-style plot of the runs of the paper's schedule at medium: the shares of the inserted
fines above the top filter, permeable (below it) and out of the bottom against time, with the
paper's values at 12 s. Left: spheres, ideal filters (to 12 s) and, if
sphere_bars_fines_timeseries.csv is here, filter plates with 1 mm bars. Right, if any
poly_ar<AR>_bars_fines_timeseries.csv is here: the polyhedra with the plates (as far as each run
went) beside the spheres with the plates, with the paper's permeable fines at 12 s for AR 0.5
and 2.0. Usage: /usr/bin/python3 plot.py  (reads and writes beside it)."""
import glob, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "analysis"))
from suffusion_io import inserted_shares as shares  # noqa: E402
ZONES = (("permeable", "permeable (below the top filter)", "C0", 62.11),
         ("above_top_filter", "above the top filter", "C1", 37.89),
         ("below_bottom_filter", "out of the bottom", "C2", 6.48))
polys = sorted(glob.glob(os.path.join(here, "poly_ar*_bars_fines_timeseries.csv")))
fig, axes = plt.subplots(1, 2 if polys else 1, figsize=(12 if polys else 7, 5.6), squeeze=False)
ax = axes[0][0]
t, share = shares(os.path.join(here, "sphere_fines_timeseries.csv"))
for name, label, colour, paper in ZONES:
    ax.plot(t, share(name), color=colour, label=label + ", ideal filters")
    ax.plot([12.0], [paper], "o", color=colour, mfc="none")
bars = os.path.join(here, "sphere_bars_fines_timeseries.csv")  # BARS 0.001, as far as it ran
if os.path.exists(bars):
    tb, share_b = shares(bars)
    for name, label, colour, _ in ZONES:
        ax.plot(tb, share_b(name), "--", color=colour, label="%s, 1 mm bars (to %.1f s)" % (label, tb[-1]))
ax.set_title("spheres, medium, the paper's schedule (circles: the paper at 12 s)", fontsize=9)
if polys:
    ax2 = axes[0][1]
    styles = iter(["-", "-.", ":"])
    for p in polys:
        ar = os.path.basename(p)[len("poly_ar"):-len("_bars_fines_timeseries.csv")]
        tp, share_p = shares(p)
        st = next(styles)
        for name, label, colour, _ in ZONES:
            ax2.plot(tp, share_p(name), st, color=colour, label="%s, AR %s (to %.1f s)" % (label, ar, tp[-1]))
    if os.path.exists(bars):
        for name, label, colour, _ in ZONES:
            ax2.plot(tb, share_b(name), "--", color=colour, lw=0.8, alpha=0.6, label="%s, spheres" % label)
    ax2.plot([12.0, 12.0], [30.55, 28.68], "s", color="C0", mfc="none", label="paper, permeable at 12 s: AR 0.5, 2.0")
    ax2.set_title("polyhedra (25 corners) and spheres, filter plates with 1 mm bars", fontsize=9)
for a in axes[0]:
    a.axvspan(1.0, 7.0, color="0.92", zorder=0, label="fines inlet open (1-7 s)")
    a.set_xlim(0, 12.5); a.set_ylim(0, 100)
    a.set_xlabel("t in stage 3 [s]"); a.set_ylabel("share of the inserted fines [%]")
    a.legend(fontsize=6.5, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2)
fig.tight_layout()
fig.savefig(os.path.join(here, "fig12.png"), dpi=110)
print("written", os.path.join(here, "fig12.png"))
