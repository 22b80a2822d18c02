#!/usr/bin/env bash
# End-to-end tests of pept-locate: the samples in data-samples/, the real recordings, the flags,
# and every kind of bad input (clear message, non-zero exit, no output left behind).
#   tests/cli/pept_locate.sh BIN_DIR SOURCE_DIR SHARED_DATA_DIR
set -u
bin=$1/pept-locate
src=$2
data=$3/pept-example
source "$2/tests/support/cli_checks.sh"

# check_error CODE NAME EXPECTED_TEXT ARGS... : exit CODE, message contains the text, no output.
check_error() {
    local code=$1 name=$2 text=$3
    shift 3
    rm -f "$w"/out.*
    "$bin" "$@" -o "$w/out.csv" --quiet >"$w/log" 2>&1
    local rc=$?
    if [ $rc -ne "$code" ]; then
        fail "$name: exit $rc, not $code: $(head -c 300 "$w/log")"; return
    fi
    if ! grep -qF -- "$text" "$w/log"; then
        fail "$name: message lacks '$text': $(head -c 300 "$w/log")"; return
    fi
    if ls "$w"/out.* >/dev/null 2>&1; then fail "$name: output left behind"; return; fi
    pass "$name (exit $code)"
}
# An error in an input, an output or a parameter: exit 1. A usage error: exit 2.
expect_error() { check_error 1 "$@"; }
expect_usage() { check_error 2 "$@"; }

py=/usr/bin/python3

# --- the demo samples -----------------------------------------------------------------------
"$bin" "$src/data-samples/lors_point_source.csv" -o "$w/p.csv" --sample-size 200 --fopt 0.5 \
    >"$w/log" 2>&1 || fail "point source: $(cat "$w/log")"
$py - "$w/p.csv" <<'P' && pass "point source located at (10, -5, 3) within 1 mm" || fail "point source accuracy"
import sys, numpy as np
d = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1, ndmin=2)
assert d.shape == (20, 5), d.shape
assert abs(d[:, 1:4].mean(axis=0) - [10, -5, 3]).max() < 1.0, d[:, 1:4].mean(axis=0)
P
grep -q "4000 LORs read, 20 locations written" "$w/log" && pass "summary line" || fail "summary: $(cat "$w/log")"

"$bin" "$src/data-samples/screens_moving_tracer.txt" --format screens --sample-size 250 \
    --fopt 0.05 -o "$w/m.h5" --quiet >"$w/log" 2>&1 || fail "moving tracer: $(cat "$w/log")"
[ -s "$w/log" ] && fail "--quiet printed: $(cat "$w/log")" || pass "--quiet prints nothing"
$py - "$w/m.h5" <<'P' && pass "moving tracer follows its circle within 2 mm RMS" || fail "moving tracer accuracy"
import sys, numpy as np, h5py
d = h5py.File(sys.argv[1], "r")["locations"][:]
assert d.shape == (80, 5), d.shape
ph = 2 * np.pi * d[:, 0] / 1000.0
truth = np.column_stack([190 + 40 * np.cos(ph), 255 + 40 * np.sin(ph), 300 + 0 * ph])
rms = np.sqrt(((d[:, 1:4] - truth) ** 2).sum(axis=1).mean())
assert rms < 2.0, rms
P

# --- real recordings ------------------------------------------------------------------------
if [ -f "$data/sample_2p_static.csv" ]; then
    "$bin" "$data/sample_2p_static.csv" --format screens --sample-size 250 --fopt 0.05 \
        -o "$w/s.csv" >"$w/log" 2>&1 || fail "static recording: $(cat "$w/log")"
    grep -q "last line is not a full row" "$w/log" && pass "trailer warning" || fail "no trailer warning"
    $py - "$w/s.csv" <<'P' && pass "static recording: 120 locations on two fixed tracers" || fail "static recording result"
import sys, numpy as np
d = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1, ndmin=2)
assert d.shape == (120, 5), d.shape
# Two static tracers: every location is close to one of two points (1 mm particles).
from itertools import product
p = d[:, 1:4]
a = p[0]
far = p[np.linalg.norm(p - a, axis=1) > 20]
b = far[0]
near = np.minimum(np.linalg.norm(p - a, axis=1), np.linalg.norm(p - b, axis=1))
assert np.median(near) < 5, np.median(near)
assert np.all(np.diff(d[:, 0]) > 0)
P
    # Threads give identical output.
    "$bin" "$data/sample_2p_42rpm.csv" --format screens --threads 1 -o "$w/r1.csv" --quiet &&
    "$bin" "$data/sample_2p_42rpm.csv" --format screens --threads 2 -o "$w/r2.csv" --quiet &&
    cmp -s "$w/r1.csv" "$w/r2.csv" && pass "1 and 2 threads give identical files" || fail "threads differ"
    # --separation overrides the header.
    "$bin" "$data/sample_2p_static.csv" --format screens --separation 500 -o "$w/sep.csv" --quiet 2>/dev/null
    $py - "$w/s.csv" "$w/sep.csv" <<'P' && pass "--separation moves the locations" || fail "--separation"
import sys, numpy as np
a = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1); b = np.loadtxt(sys.argv[2], delimiter=",", skiprows=1)
assert b[:, 3].max() < 500 and a[:, 3].mean() > b[:, 3].mean()
P
    # Two files are joined in time (the second export's clock starts afresh: shifted).
    cp "$data/sample_2p_static.csv" "$w/second_export.csv"
    "$bin" "$data/sample_2p_static.csv" "$w/second_export.csv" --format screens \
        --sample-size 250 -o "$w/two.csv" --quiet 2>/dev/null
    $py - "$w/two.csv" <<'P' && pass "two inputs joined in time" || fail "two inputs"
import sys, numpy as np
d = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1)
assert len(d) == 60052 // 250 and np.all(np.diff(d[:, 0]) > 0) and d[-1, 0] > 1400
P
else
    echo "skip the real recordings: $data/sample_2p_static.csv is absent"
fi

# --- help and version: exit 0 ---------------------------------------------------------------
"$bin" --help >"$w/log" 2>&1; rc=$?
[ $rc -eq 0 ] && grep -q -- "--sample-size" "$w/log" && pass "--help (exit 0)" || fail "--help: exit $rc"
"$bin" --version >"$w/log" 2>&1; rc=$?
[ $rc -eq 0 ] && grep -q "pept-locate (peptkit)" "$w/log" && pass "--version (exit 0)" || fail "--version: exit $rc"

# --- bad input ------------------------------------------------------------------------------
good=$src/data-samples/lors_point_source.csv
printf '1,2,3,4,5,6,7\n2,2,3,abc,5,6,7\n' >"$w/nonnum.csv"
printf '1,2,3,4,5,6,7\n2,2,3,4,5,6,7,8\n3,1,1,1,1,1,1\n' >"$w/cols.csv"
printf '1,2,3,4,5,6,7\n2,2,3,nan,5,6,7\n' >"$w/nan.csv"
printf '1,2,3,4,5,6,7\n2,2,3,inf,5,6,7\n' >"$w/inf.csv"
printf '5,2,3,4,5,6,7\n4,2,3,4,5,6,7\n' >"$w/back.csv"
printf 'hello\n' >"$w/lors.xyz"
printf 'not hdf5' >"$w/fake.h5"
head -c 1500 /dev/urandom >"$w/trunc.da01"
expect_usage "missing file" "absent.csv" "$w/absent.csv"
chmod 000 "$w/nonnum.csv" 2>/dev/null
if [ "$(id -u)" -ne 0 ]; then expect_error "unreadable file" "cannot open" "$w/nonnum.csv"; fi
chmod 644 "$w/nonnum.csv"
# An unknown extension: a text file is read as CSV, anything else is refused.
expect_error "unknown extension, text: read as CSV" "lors.xyz:1: the header line names the columns 'hello'" "$w/lors.xyz"
printf '\001\002\000\003binary' >"$w/lors.bin"
expect_error "unknown extension, binary" "unknown LOR file format" "$w/lors.bin"
expect_error "unknown --format" "unknown LOR format 'xml'" "$good" --format xml
expect_error "non-numeric field" "nonnum.csv:2: column 4: 'abc' is not a number" "$w/nonnum.csv" --sample-size 2 --fopt 1
expect_error "wrong number of columns" "cols.csv:2: expected 7 columns" "$w/cols.csv" --sample-size 2 --fopt 1
expect_error "NaN value" "nan.csv:2: column 4: 'nan' is not a finite number" "$w/nan.csv" --sample-size 2 --fopt 1
expect_error "infinite value" "inf.csv:2: column 4" "$w/inf.csv" --sample-size 2 --fopt 1
expect_error "time going backwards" "back.csv: line 2: time goes backwards" "$w/back.csv" --sample-size 2 --fopt 1
expect_error "not HDF5" "fake.h5: not a readable HDF5 file" "$w/fake.h5"
expect_error "truncated binary" "trunc.da01: byte" "$w/trunc.da01"
expect_usage "sample size < 2" "pept-locate: error: --sample-size: must be at least 2, got 1" "$good" --sample-size 1
expect_usage "fopt = 0" "--fopt: must be in (0, 1], got 0" "$good" --fopt 0
expect_usage "fopt > 1" "--fopt: must be in (0, 1], got 1.5" "$good" --fopt 1.5
expect_usage "fopt not a number" "--fopt: 'half' is not a number" "$good" --fopt half
expect_usage "separation = 0" "--separation: must be > 0, got 0" "$good" --format screens --separation 0
expect_error "overlap >= sample size" "overlap must be smaller than the sample size" "$good" --sample-size 100 --overlap 100
expect_error "fewer than 2 LORs kept" "floor(0.015 * 100) = 1" "$good" --sample-size 100 --fopt 0.015
expect_error "screens without separation" "no 'Separation=' header" "$w/back.csv" --format screens

# --- usage errors: exit 2, "pept-locate: error: ..." and where to find the options -----------------
expect_usage "unknown flag" "pept-locate: error: The following argument was not expected: --bogus" "$good" --bogus
expect_usage "usage error names --help" "Run 'pept-locate --help'" "$good" --bogus
"$bin" "$good" >"$w/log" 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q -- "--output is required" "$w/log" && pass "no -o: exit 2" || fail "no -o: exit $rc $(cat "$w/log")"
"$bin" >"$w/log" 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "INPUT is required" "$w/log" && pass "no input: exit 2" || fail "no input: exit $rc $(cat "$w/log")"

# --- --threads: 0 (all cores) up to 64 per core and 1024 in all --------------------------------
expect_usage "--threads < 0" "--threads: must be >= 0 (0: all cores), got -1" "$good" --threads -1
expect_usage "--threads too many" "--threads: 1000000000 is too many: at most" "$good" --threads 1000000000
expect_usage "--threads beyond 1024" "never more than 1024" "$good" --threads 1025
expect_usage "--threads not whole" "--threads: '1.5' is not a whole number" "$good" --threads 1.5
most=$((64 * $(nproc))); [ $most -gt 1024 ] && most=1024
"$bin" "$good" -o "$w/t0.csv" --threads 0 --quiet && "$bin" "$good" -o "$w/tmax.csv" --threads $most --quiet &&
    cmp -s "$w/t0.csv" "$w/tmax.csv" && pass "--threads 0 and --threads $most (the most) run, same output" ||
    fail "--threads 0 / $most"

# --- fewer LORs than one sample: a warning and an empty, valid output ---------------------------
head -50 "$good" >"$w/few.csv"
if "$bin" "$w/few.csv" -o "$w/few_out.csv" >"$w/log" 2>&1 && grep -q "fewer than one sample" "$w/log" &&
   [ "$(cat "$w/few_out.csv")" = "t,x,y,z,error" ]; then pass "fewer LORs than a sample"; else fail "fewer LORs: $(cat "$w/log")"; fi
"$bin" "$w/few.csv" -o "$w/few_out.h5" --quiet 2>/dev/null
$py -c "import h5py,sys; d=h5py.File(sys.argv[1])['locations']; assert d.shape==(0,5)" "$w/few_out.h5" &&
    pass "empty HDF5 output is valid" || fail "empty HDF5 output"

"$bin" "$good" -o "$w/out.xyz" >"$w/log" 2>&1; rc=$?
if [ $rc -ne 1 ]; then fail "bad output name: exit $rc, not 1"
elif grep -q "must end in .csv, .txt, .h5 or .hdf5" "$w/log" && [ ! -e "$w/out.xyz" ]; then pass "bad output name (exit 1)"
else fail "bad output name: $(cat "$w/log")"; fi

# --- an interrupted run leaves nothing ----------------------------------------------------------
# The input is a FIFO we feed by hand, so the signal lands mid-run whatever the machine speed: once
# the output's temporary file exists (the run is under way), the signal, then the rest and the end.
# interrupted SIGNAL CODE [EXT]: the run, writing int.EXT (csv), exits CODE (128 + the signal),
# says so, leaves no output.
interrupted() {
    local sig=$1 code=$2 ext=${3:-csv}
    rm -f "$w"/int.* "$w/fifo.csv"
    mkfifo "$w/fifo.csv"
    "$bin" "$w/fifo.csv" -o "$w/int.$ext" >"$w/log" 2>&1 &
    local pid=$!
    exec 3<>"$w/fifo.csv"
    timeout 60 head -2000 "$good" >&3
    for _ in $(seq 300); do ls "$w"/int."$ext".part-* >/dev/null 2>&1 && break; sleep 0.1; done
    kill -"$sig" $pid
    sleep 0.2
    head -3000 "$good" | tail -1000 | timeout 60 cat >&3
    exec 3>&-
    wait $pid
    local rc=$?
    if [ $rc -eq "$code" ] && grep -q "pept-locate: interrupted by SIG$sig; no output written" "$w/log" &&
       ! ls "$w"/int.* >/dev/null 2>&1; then
        pass "SIG$sig ($ext output): exit $code, no output file, no OUT.part-* file"
    else fail "SIG$sig: rc=$rc $(cat "$w/log"); $(ls "$w")"; fi
}
interrupted INT 130
interrupted TERM 143
interrupted HUP 129
interrupted INT 130 h5

# --- a huge sample size: refused with its bound (it was std::bad_alloc) -------------------------
expect_error "--sample-size 1e11" "sample size must be at most 1000000 LORs (got 100000000000)" \
    "$good" --sample-size 100000000000
expect_error "--sample-size 2^64 - 1" \
    "sample size must be at most 1000000 LORs (got 18446744073709551615)" "$good" \
    --sample-size 18446744073709551615
expect_error "--sample-size 1000001" "sample size must be at most 1000000 LORs" "$good" \
    --sample-size 1000001

finish
