#!/usr/bin/env bash
# R against the filling, as the Letter's Fig. 6 right takes it (docs/reproduction.md, section 8):
# for each analysed case segregation_F* of scripts/reproduce.sh (the other contact parameters'
# among them) and each convex control control_*, R/R0 in the section the analysis followed (the
# pentagon; a control's first section) averaged over ten snapshots spread evenly over the last
# two revolutions (mean and standard deviation of the ten), beside the last snapshot's, as a
# Markdown table on stdout.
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
    rows.append((filling, case, ratio.mean(), ratio.std(ddof=1), r[-1] / r[0],
                 t[-1] / revolution_ms, section))
rows.sort()
print("| F | case | R/R0, ten snapshots of the last two revolutions (mean +- sd) | R/R0, last snapshot | revolutions | section |")
print("|---|---|---|---|---|---|")
for F, case, mean, sd, final, revs, section in rows:
    print(f"| {F} % | {case} | {mean:.3f} +- {sd:.3f} | {final:.3f} | {revs:.1f} | {section} |")
# The seeds of one filling together: the mean of their means and the spread between seeds.
by_f = {}
for F, case, mean, *_ in rows:
    if case.startswith("seed"):
        by_f.setdefault(F, []).append(mean)
multi = {F: v for F, v in by_f.items() if len(v) > 1}
for F, v in sorted(multi.items()):
    print(f"\nF = {F} %: {len(v)} seeds, R/R0 {np.mean(v):.3f} +- {np.std(v, ddof=1):.3f} (sd between seeds)")
PY
