#!/usr/bin/env bash
# R against the filling, as the Letter's Fig. 6 right takes it (docs/reproduction.md, section 8):
# for each analysed case segregation_F* of scripts/reproduce.sh (the other contact parameters'
# among them) and each convex control control_*, R/R0 in the section the analysis followed (the
# pentagon; a control's first section) averaged over ten snapshots spread evenly over the last
# two revolutions (mean and standard deviation of the ten), beside the last snapshot's and the
# section's fill as measured after settling, as a Markdown table on stdout; and the figure of R/R0
# against F (the Letter's Fig. 6 right: each seed with the ten snapshots' standard deviation as
# its error bar, the seeds' mean joined, the controls beside) as DIR/r-against-f.png, when
# matplotlib is there.
#
#   scripts/reproduce-sweep.sh [DIR]     DIR: the reproduction's folder (default out/reproduce)
#
# Reads DIR/segregation_F*.analysis.h5 and DIR/control_*.analysis.h5 (`sim-tracer analyse`: /segregation/time in ms and
# /segregation/number_ratio, R in the section the analysis was given). Needs /usr/bin/python3
# with numpy and h5py (Debian: python3-h5py).
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-out/reproduce}
py=/usr/bin/python3
"$py" -c 'import h5py, numpy' 2>/dev/null ||
    { echo "reproduce-sweep: $py needs numpy and h5py (apt-get install python3-h5py)" >&2; exit 1; }
shopt -s nullglob
files=("$dir"/segregation_F*.analysis.h5 "$dir"/control_*.analysis.h5)
[ ${#files[@]} -gt 0 ] || { echo "reproduce-sweep: no $dir/segregation_F*.analysis.h5 (run scripts/reproduce.sh first)" >&2; exit 1; }
"$py" - "${files[@]}" <<'PY'
import re, sys
import h5py
import numpy as np

revolution_ms = 4000.0  # Omega = pi/2 rad/s
rows = []
for path in sys.argv[1:]:
    m = re.search(r"segregation_F(\d+)(?:_([A-Za-z0-9.]+))?\.analysis\.h5$", path)
    control = re.search(r"(control_\w+)\.analysis\.h5$", path)
    if not m and not control:
        continue
    filling, case = (int(m.group(1)), m.group(2) or "seed1") if m else (50, control.group(1))
    with h5py.File(path, "r") as f:
        t = f["segregation/time"][:]
        r = f["segregation/number_ratio"][:]
        g = f["segregation"]
        section = "?"
        if "section_name" in g and "section_index" in g.attrs:
            section = g["section_name"].asstr()[int(g.attrs["section_index"])]
    if len(t) < 2 or not np.isfinite(r[0]) or r[0] <= 0:
        print(f"reproduce-sweep: {path}: no usable number ratio", file=sys.stderr)
        continue
    last = np.where(t >= t[-1] - 2 * revolution_ms - 1e-9)[0]
    ten = last[np.linspace(0, len(last) - 1, 10).round().astype(int)]
    ratio = r[ten] / r[0]
    # The followed section's fill measured after settling, from the run beside the analysis.
    fill = float("nan")
    run = path[: -len(".analysis.h5")] + ".h5"
    try:
        with h5py.File(run, "r") as f, h5py.File(path, "r") as a:
            fill = 100 * f["parameters/section_fill_measured"][int(a["segregation"].attrs["section_index"])]
    except (OSError, KeyError):
        pass
    rows.append((filling, case, ratio.mean(), ratio.std(ddof=1), r[-1] / r[0],
                 t[-1] / revolution_ms, section, fill))
rows.sort()
print("| F | case | R/R0, ten snapshots of the last two revolutions (mean +- sd) | R/R0, last snapshot | revolutions | section | F measured there |")
print("|---|---|---|---|---|---|---|")
for F, case, mean, sd, final, revs, section, fill in rows:
    print(f"| {F} % | {case} | {mean:.3f} +- {sd:.3f} | {final:.3f} | {revs:.1f} | {section} | {fill:.1f} % |")
# The seeds of one filling together: the mean of their means and the spread between seeds.
by_f = {}
for F, case, mean, *_ in rows:
    if case.startswith("seed"):
        by_f.setdefault(F, []).append(mean)
multi = {F: v for F, v in by_f.items() if len(v) > 1}
for F, v in sorted(multi.items()):
    print(f"\nF = {F} %: {len(v)} seeds, R/R0 {np.mean(v):.3f} +- {np.std(v, ddof=1):.3f} (sd between seeds)")

# The figure: R/R0 against F.
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("reproduce-sweep: no matplotlib, no figure (apt-get install python3-matplotlib)", file=sys.stderr)
    sys.exit(0)
import os
out = os.path.join(os.path.dirname(sys.argv[1]), "r-against-f.png")
fig, ax = plt.subplots(figsize=(7.5, 4.8))
seeds = [row for row in rows if row[1].startswith("seed")]
for k, name in enumerate(sorted({row[1] for row in seeds})):
    mine = [row for row in seeds if row[1] == name]
    ax.errorbar([row[0] + 0.6 * (k - 1) for row in mine], [row[2] for row in mine],
                yerr=[row[3] for row in mine], fmt="o", capsize=3, label=f"composite, {name.replace('seed', 'seed ')}")
means = sorted(by_f.items())
if means:
    ax.plot([F for F, _ in means], [np.mean(v) for _, v in means], "-", color="0.3", lw=1,
            label="composite, mean of the seeds")
others = [row for row in rows if not row[1].startswith("seed")]
for k, row in enumerate(others):
    ax.errorbar(row[0] + 2.5 + 0.8 * k, row[2], yerr=row[3], fmt="s", capsize=3,
                label=(f"control: {row[1][len('control_'):].replace('_', ' + ')} ({row[6]})"
                       if row[1].startswith("control_") else f"composite, {row[1]} ({row[6]})"))
ax.axhline(1.0, color="0.6", lw=0.8, ls=":")
ax.set_xlim(25, 75)
ax.set_xticks([30, 40, 50, 60, 70])
ax.set_xlabel("filling F (%, nominal; the controls and other variants drawn right of their F)")
ax.set_ylabel("R / R0, ten snapshots of the last two revolutions")
ax.set_title("R = N_large / N_small against F (the composite: in its pentagon)")
ax.legend(fontsize=7, loc="best")
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(out, dpi=110)
print(f"\nfigure: {out}")
PY
