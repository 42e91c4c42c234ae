"""The filter plate's effect (README.md here): the shares of the inserted fines above the top
filter and permeable against time, one line style per bar width, from the
runs' fines_timeseries.csv copied beside this script as bars_<WIDTH>_fines_timeseries.csv.
Usage: /usr/bin/python3 plot.py  (reads and writes beside it)."""
import glob, os, re, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "analysis"))
from suffusion_io import inserted_shares as shares  # noqa: E402
fig, ax = plt.subplots(figsize=(9, 4.2))
styles = ["-", "--", ":", "-."]
files = sorted(glob.glob(os.path.join(here, "bars_*_fines_timeseries.csv")),
               key=lambda f: float(re.search(r"bars_([0-9.]+)_", f).group(1)))
for k, path in enumerate(files):
    width = float(re.search(r"bars_([0-9.]+)_", path).group(1))
    t, share = shares(path)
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
