#!/usr/bin/env bash
# End-to-end tests of pept-locate --method pept-ml: the two real 2-tracer recordings come out as
# two labelled tracks with no location between them (skipped when the recordings are absent);
# labelled CSV and HDF5 outputs agree; --label selects tracks; PEPT-ML options are refused with
# the Birmingham method and bad values are usage errors.
#   tests/cli/pept_ml.sh BIN_DIR SOURCE_DIR SHARED_DATA_DIR
set -u
bin=$1/pept-locate
src=$2
data=$3/pept-example
source "$2/tests/support/cli_checks.sh"
py=/usr/bin/python3

# --- the static recording: two tracers standing still ------------------------------------------
if [ -f "$data/sample_2p_static.csv" ]; then
    if "$bin" "$data/sample_2p_static.csv" --method pept-ml --max-tracers 2 -o "$w/s.csv" \
            >"$w/log" 2>&1; then
        $py - "$w/s.csv" <<'P' && pass "static recording: two still tracks, nothing between" ||
import sys, numpy as np
d = np.genfromtxt(sys.argv[1], delimiter=",", names=True)
labels = sorted(set(d["label"].astype(int)) - {-1})
assert labels == [0, 1], labels
c = [np.median(np.c_[d["x"], d["y"], d["z"]][d["label"] == k], axis=0) for k in labels]
sep = np.linalg.norm(c[0] - c[1])
assert sep > 20, sep
p = np.c_[d["x"], d["y"], d["z"]]
dist = np.stack([np.linalg.norm(p - ck, axis=1) for ck in c])
between = (dist.min(axis=0) > 5).sum()
assert between == 0, (between, len(d))
# each location is labelled with the tracer it lies at
own = dist[d["label"].astype(int).clip(0), np.arange(len(d))]
assert (own[d["label"] >= 0] < 5).all()
for k in labels:
    assert (d["label"] == k).sum() > 100, k
P
            fail "static recording: $(head -c 300 "$w/log")"
    else
        fail "static recording: pept-locate failed: $(head -c 300 "$w/log")"
    fi
else
    echo "skip the real recordings: $data/sample_2p_static.csv not found"
fi

# --- the rotating recording: two tracers on circles at 42 rpm ------------------------------------
if [ -f "$data/sample_2p_42rpm.csv" ]; then
    if "$bin" "$data/sample_2p_42rpm.csv" --method pept-ml --max-tracers 2 -o "$w/r.h5" \
            >"$w/log" 2>&1; then
        $py - "$w/r.h5" <<'P' && pass "42 rpm recording: two tracks, each on its circle, nothing between" ||
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
d = f["/locations"][:]
cols = f["/locations"].attrs["columns"].split(",")
t, x, y, z, label = (d[:, cols.index(k)] for k in ("t", "x", "y", "z", "label"))
label = label.astype(int)
labels = sorted(set(label) - {-1})
assert labels == [0, 1], labels
p = np.c_[x, y, z]

def circle(q):
    # the best plane (SVD), then the best circle in it (algebraic fit)
    m = q.mean(axis=0)
    u, s, vt = np.linalg.svd(q - m)
    a, b = (q - m) @ vt[0], (q - m) @ vt[1]
    A = np.c_[a, b, np.ones_like(a)]
    sol = np.linalg.lstsq(A, a * a + b * b, rcond=None)[0]
    ca, cb = sol[0] / 2, sol[1] / 2
    r = np.sqrt(sol[2] + ca * ca + cb * cb)
    centre = m + ca * vt[0] + cb * vt[1]
    return centre, r, vt[2]

def distance(q, c):
    centre, r, n = c
    v = q - centre
    h = v @ n
    inplane = np.linalg.norm(v - np.outer(h, n), axis=1)
    return np.hypot(h, inplane - r)

fits = [circle(p[label == k]) for k in labels]
dist = np.stack([distance(p, c) for c in fits])
for k in labels:
    own = dist[k][label == k]
    assert np.sqrt((own ** 2).mean()) < 3.0, (k, np.sqrt((own ** 2).mean()))
    assert 20 < fits[k][1] < 300, fits[k][1]
    assert (label == k).sum() > 200, k
assert (dist.min(axis=0) > 5).sum() == 0, (dist.min(axis=0) > 5).sum()
# no switching: every labelled location lies nearer its own circle than the other's, or both
# circles pass within 5 mm of it (where the two come close)
wrong = [(dist[k][label == k] > dist[1 - k][label == k] + 5).sum() for k in labels]
assert sum(wrong) == 0, wrong
P
            fail "42 rpm recording: $(head -c 300 "$w/log")"
        # The CSV output holds the same locations.
        "$bin" "$data/sample_2p_42rpm.csv" --method pept-ml --max-tracers 2 -o "$w/r.csv" \
            --quiet && $py - "$w/r.h5" "$w/r.csv" <<'P' && pass "labelled CSV and HDF5 agree" ||
import sys, h5py, numpy as np
a = h5py.File(sys.argv[1], "r")["/locations"][:]
b = np.genfromtxt(sys.argv[2], delimiter=",", skip_header=1, ndmin=2)
assert a.shape == b.shape and a.shape[1] == 7, (a.shape, b.shape)
assert (a == b).all()
P
            fail "labelled CSV and HDF5 differ"
        "$bin" "$data/sample_2p_42rpm.csv" --method pept-ml --max-tracers 2 --label 1 \
            -o "$w/one.csv" --quiet && $py - "$w/r.csv" "$w/one.csv" <<'P' && pass "--label 1 writes track 1 alone" ||
import sys, numpy as np
a = np.genfromtxt(sys.argv[1], delimiter=",", names=True)
b = np.genfromtxt(sys.argv[2], delimiter=",", names=True)
assert (b["label"] == 1).all() and len(b) == (a["label"] == 1).sum(), (len(b),)
assert (b["x"] == a["x"][a["label"] == 1]).all()
P
            fail "--label 1"
    else
        fail "42 rpm recording: pept-locate failed: $(head -c 300 "$w/log")"
    fi
fi

# --- options --------------------------------------------------------------------------------
"$bin" "$src/data-samples/lors_point_source.csv" --max-tracers 2 -o "$w/x.csv" >"$w/log" 2>&1
rc=$?
if [ $rc -eq 1 ] && grep -q "applies to --method pept-ml only" "$w/log" && [ ! -e "$w/x.csv" ]; then
    pass "a PEPT-ML option with the Birmingham method is refused"
else
    fail "PEPT-ML option with Birmingham: exit $rc: $(head -c 300 "$w/log")"
fi
for bad in "--max-distance 0" "--true-fraction 2" "--max-tracers 0" "--cutoffs 1,2,3" \
           "--tracks sideways"; do
    # shellcheck disable=SC2086
    "$bin" "$src/data-samples/lors_point_source.csv" --method pept-ml $bad -o "$w/x.csv" \
        >"$w/log" 2>&1
    rc=$?
    if [ $rc -eq 2 ] && [ ! -e "$w/x.csv" ]; then pass "$bad: usage error"; else
        fail "$bad: exit $rc: $(head -c 200 "$w/log")"; fi
done
"$bin" "$src/data-samples/lors_point_source.csv" --method pept-ml --sample-size 100 \
    --overlap 100 -o "$w/x.csv" >"$w/log" 2>&1
rc=$?
if [ $rc -eq 1 ] && grep -q "overlap" "$w/log"; then pass "overlap >= sample size refused"; else
    fail "overlap >= sample size: exit $rc: $(head -c 200 "$w/log")"; fi
# One tracer: PEPT-ML finds the point source too.
"$bin" "$src/data-samples/lors_point_source.csv" --method pept-ml -o "$w/p.csv" --quiet &&
    $py - "$w/p.csv" <<'P' && pass "point source found by PEPT-ML within 1 mm" || fail "point source by PEPT-ML"
import sys, numpy as np
d = np.genfromtxt(sys.argv[1], delimiter=",", names=True, ndmin=1)
assert len(d) > 0
m = np.array([np.median(d["x"]), np.median(d["y"]), np.median(d["z"])])
assert abs(m - [10, -5, 3]).max() < 1.0, m
P
finish
