#!/usr/bin/python3
"""Turns results/*.csv into results/summary.md (tables, stamped). Run by validate.py at the
end; can be re-run alone: /usr/bin/python3 validation/polyhedra/summary.py"""
import csv, os, sys
RES = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "results")


def table(name, fmt=None):
    p = os.path.join(RES, name)
    if not os.path.exists(p):
        return [f"({name}: not run)"]
    rows = list(csv.reader(open(p)))
    out = ["| " + " | ".join(rows[0]) + " |", "|" + "---|" * len(rows[0])]
    for r in rows[1:]:
        cells = []
        for c in r:
            try:
                v = float(c)
                cells.append(c if v.is_integer() and abs(v) < 1e6 and "." not in c else f"{v:.4g}")
            except ValueError:
                cells.append(c)
        out.append("| " + " | ".join(cells) + " |")
    return out


md = ["# validation/polyhedra results", "", "```", open(os.path.join(RES, "stamp.txt")).read().strip(), "```", ""]
for title, name in (("Checks", "checks.csv"), ("Test 1: elastic cube drops", "drop_energy.csv"),
                    ("Test 2: box on an incline", "incline.csv"),
                    ("Test 4: N-corner quasi-spheres vs spheres", "quasispheres.csv"),
                    ("Test 5: porosity in the paper's 50 mm cylinder", "porosity_paper.csv")):
    md += [f"## {title}", ""] + table(name) + [""]
open(os.path.join(RES, "summary.md"), "w").write("\n".join(md))
print("wrote results/summary.md")
