#!/usr/bin/env bash
# Output safety, second round: what a program writes never replaces what is not its own. A FIFO or
# a device at an output path is refused, not replaced; every file written (a CSV's provenance
# file, a figure's, the truth of --lors) is checked against every input before any work, and two
# outputs of one name are found before the DEM runs; a pipe's first bytes, read to recognise its
# format, still reach the reader; a live run's temporary file is kept even where its PID means
# nothing (another PID namespace); a doubled SIGTERM, as GNU timeout sends it, still leaves the
# checkpoint. docs/reliability.md ("Output safety, second round") lists what each case holds.
#   tests/cli/output_safety.sh BIN_DIR SOURCE_DIR [SHARED_DATA_DIR]
set -u
bin=$1
src=$2
source "$2/tests/support/cli_checks.sh"
locate=$bin/pept-locate
fields=$bin/pept-fields
sim=$bin/sim-tracer
good=$src/data-samples/lors_point_source.csv

# A short version of the README's tiny drum.
sed 's/^settle = .*/settle = 0.05/; s/^duration = .*/duration = 0.05/' \
    "$src/data-samples/scenarios/tiny.toml" >"$w/tiny.toml"

# refused NAME CODE TEXT COMMAND...: exit CODE, the message holds TEXT.
refused() {
    local name=$1 code=$2 text=$3
    shift 3
    timeout -s KILL 60 "$@" >"$w/log" 2>&1
    local rc=$?
    if [ $rc -ne "$code" ]; then fail "$name: exit $rc: $(head -c 300 "$w/log")"
    elif ! grep -qF -- "$text" "$w/log"; then fail "$name: message lacks '$text': $(head -c 300 "$w/log")"
    else pass "$name"; fi
}
# kept NAME PATH KIND: PATH is still a FIFO (p), a symbolic link (l) or a regular file (f) as
# before, and no temporary file was left beside it.
kept() {
    local ok=0
    case $3 in
        p) [ -p "$2" ] && ok=1 ;;
        l) [ -L "$2" ] && ok=1 ;;
        f) [ -f "$2" ] && ok=1 ;;
    esac
    if [ $ok -eq 1 ] && ! ls "$2".part-* >/dev/null 2>&1; then pass "$1"
    else fail "$1: $(ls -l "$(dirname "$2")" | head -20)"; fi
}

# --- 1. a FIFO or a device at an output path is refused, never replaced --------------------------
mkfifo "$w/pipe.csv" "$w/pipe.h5" "$w/pipe.stl" "$w/pipe.md"
special="is a FIFO (a named pipe), not a regular file"
refused "pept-locate -o FIFO.csv" 1 "pipe.csv: $special" "$locate" "$good" -o "$w/pipe.csv"
kept "... the FIFO is still a FIFO" "$w/pipe.csv" p
refused "pept-locate -o FIFO.h5" 1 "pipe.h5: $special" "$locate" "$good" -o "$w/pipe.h5"
refused "sim-tracer run -o FIFO.h5" 1 "pipe.h5: $special" "$sim" run "$w/tiny.toml" -o "$w/pipe.h5"
kept "... the FIFO is still a FIFO" "$w/pipe.h5" p
refused "sim-tracer run --checkpoint FIFO" 1 "pipe.h5: $special" \
    "$sim" run "$w/tiny.toml" -o "$w/s.h5" --checkpoint "$w/pipe.h5"
refused "sim-tracer mesh -o FIFO.stl" 1 "pipe.stl: $special" "$sim" mesh "$w/tiny.toml" -o "$w/pipe.stl"
kept "... the FIFO is still a FIFO" "$w/pipe.stl" p
refused "sim-tracer validate --table FIFO" 1 "pipe.md: $special" "$sim" validate --table "$w/pipe.md"
kept "... the FIFO is still a FIFO" "$w/pipe.md" p
ln -s /dev/null "$w/null.csv"
refused "pept-locate -o a link to /dev/null" 1 "null.csv: a symbolic link to a character device" \
    "$locate" "$good" -o "$w/null.csv"
kept "... the link is still a link" "$w/null.csv" l
[ -c /dev/null ] && pass "... /dev/null is still a device" || fail "/dev/null is no longer a device"
cp "$src/data-samples/track_circle.csv" "$w/track.csv"
refused "sim-tracer lors -o FIFO.csv" 1 "pipe.csv: $special" "$sim" lors "$w/track.csv" -o "$w/pipe.csv"
rm -f "$w"/s.h5

# --- 3. pept-locate: an input named like the output's provenance file ----------------------------
cp "$good" "$w/x.provenance.txt"
refused "pept-locate x.provenance.txt -o x.csv" 1 \
    "x.provenance.txt: writing it as the provenance file of -o would destroy the input" \
    "$locate" "$w/x.provenance.txt" -o "$w/x.csv"
cmp -s "$good" "$w/x.provenance.txt" && [ ! -e "$w/x.csv" ] && pass "... the input is unchanged" ||
    fail "the input x.provenance.txt changed or x.csv was written"
ln -s "$(realpath "$good")" "$w/y.provenance.txt"
refused "... the input through a link named like it" 1 "would destroy the input" \
    "$locate" "$w/y.provenance.txt" -o "$w/y.csv"
kept "... the link is kept" "$w/y.provenance.txt" l

# --- 4. pept-fields: an input inside --png DIR named like a figure's provenance file -------------
"$locate" "$good" -o "$w/loc.csv" --sample-size 50 -q
mkdir "$w/figs"
cp "$w/loc.csv" "$w/figs/occupancy_xy.provenance.txt"
refused "pept-fields figs/occupancy_xy.provenance.txt --png figs" 1 "would destroy the input" \
    "$fields" "$w/figs/occupancy_xy.provenance.txt" -o "$w/f.h5" --png "$w/figs"
cmp -s "$w/loc.csv" "$w/figs/occupancy_xy.provenance.txt" && [ ! -e "$w/f.h5" ] &&
    pass "... the input is unchanged, nothing written" || fail "the input in figs/ changed"

# --- 15. a reused --png folder keeps no figure of an earlier run ----------------------------------
mkdir "$w/reused"
echo "an earlier run's phi_S" >"$w/reused/phi_small_xy.png"
echo "an earlier run's phi_S" >"$w/reused/phi_small_xy.provenance.txt"
echo "the user's" >"$w/reused/notes.txt"
if "$fields" "$w/loc.csv" -o "$w/r.h5" --png "$w/reused" -q 2>"$w/log" &&
   [ ! -e "$w/reused/phi_small_xy.png" ] && [ ! -e "$w/reused/phi_small_xy.provenance.txt" ] &&
   [ -s "$w/reused/occupancy_xy.png" ] && [ -e "$w/reused/notes.txt" ]; then
    pass "a reused --png folder: the earlier run's figures this run does not draw are removed, other files kept"
else fail "reused --png: $(ls "$w/reused" | tr '\n' ' ') $(head -c 300 "$w/log")"; fi

# --- 15. pept-fields' provenance names --snapshots ------------------------------------------------
"$sim" run "$w/tiny.toml" -o "$w/snap.h5" --threads 1 -q 2>"$w/log"
if "$fields" --snapshots "$w/snap.h5" -o "$w/sf.h5" --cell 4 -q 2>"$w/log" &&
   h5dump -a /fields/occupancy/provenance "$w/sf.h5" 2>/dev/null | grep -qF "snapshots: $w/snap.h5"; then
    pass "pept-fields --snapshots: the provenance says the input was read as snapshots"
else fail "--snapshots provenance: $(h5dump -a /fields/occupancy/provenance "$w/sf.h5" 2>&1 | head -c 400) $(head -c 200 "$w/log")"; fi

# --- 5. sim-tracer run --lors: a scenario named like the LOR file's truth or provenance ----------
for side in truth.csv provenance.txt; do
    cp "$w/tiny.toml" "$w/L.$side"
    refused "sim-tracer run L.$side --lors L.csv" 1 "would destroy the input" \
        "$sim" run "$w/L.$side" -o "$w/l.h5" --lors "$w/L.csv" --threads 1
    cmp -s "$w/tiny.toml" "$w/L.$side" && [ ! -e "$w/l.h5" ] && [ ! -e "$w/L.csv" ] &&
        pass "... the scenario is unchanged, nothing written" || fail "L.$side changed or outputs written"
done

# --- 17. -o X --lors X before the DEM; run -o sim.csv ---------------------------------------------
refused "sim-tracer run -o X.h5 --lors X.h5: refused before the DEM" 1 \
    "X.h5 would be written twice, as -o and as --lors" \
    "$sim" run "$w/tiny.toml" -o "$w/X.h5" --lors "$w/X.h5" --threads 1
[ ! -e "$w/X.h5" ] && pass "... nothing written (the DEM did not run)" || fail "X.h5 was written"
refused "sim-tracer run -o sim.csv" 2 "-o $w/sim.csv: sim-tracer run writes an H5MD (HDF5) file" \
    "$sim" run "$w/tiny.toml" -o "$w/sim.csv"
[ ! -e "$w/sim.csv" ] && pass "... no sim.csv" || fail "sim.csv was written"

# --- 6. format detection on a pipe loses no byte --------------------------------------------------
"$locate" "$good" -o "$w/direct.csv" -q
if timeout -s KILL 60 "$locate" <(cat "$good") -o "$w/subst.csv" 2>"$w/log" &&
   grep -q "4000 LORs read" "$w/log" && cmp -s "$w/direct.csv" "$w/subst.csv"; then
    pass "pept-locate <(cat lors.csv): all 4000 LORs, the same locations as the file"
else fail "process substitution: $(head -c 300 "$w/log")"; fi
mkfifo "$w/lors.fifo"
cat "$good" >"$w/lors.fifo" &
feeder=$!
if timeout -s KILL 60 "$locate" "$w/lors.fifo" -o "$w/fifo.csv" 2>"$w/log" &&
   grep -q "4000 LORs read" "$w/log" && cmp -s "$w/direct.csv" "$w/fifo.csv"; then
    pass "pept-locate NAMED_FIFO: opened once, all 4000 LORs"
else fail "named FIFO: $(head -c 300 "$w/log")"; fi
kill $feeder 2>/dev/null
wait $feeder 2>/dev/null

# --- 7. a live run's temporary file in another PID namespace is kept ------------------------------
# The run inside is given a PID that no process has outside (ns_last_pid of its namespace): a
# cleanup by PID took it for dead and removed its OUT.part file, and the run lost its output at
# the commit. Its input is a FIFO fed by hand, so it is mid-run while the other run cleans up.
if unshare -r -p -f --mount-proc true 2>/dev/null; then
    pid_max=$(cat /proc/sys/kernel/pid_max)
    inner=$((pid_max - 7))
    while [ -e "/proc/$inner" ]; do inner=$((inner - 1)); done
    rm -f "$w/ns.fifo"
    mkfifo "$w/ns.fifo"
    unshare -r -p -f --mount-proc sh -c \
        'echo $(($1 - 1)) >/proc/sys/kernel/ns_last_pid && "$2" "$3" -o "$4"; exit $?' \
        sh "$inner" "$locate" "$w/ns.fifo" "$w/ns.csv" >"$w/nslog" 2>&1 &
    outer=$!
    exec 3<>"$w/ns.fifo"
    timeout 60 head -2000 "$good" >&3
    for _ in $(seq 300); do ls "$w"/ns.csv.part-* >/dev/null 2>&1 && break; sleep 0.1; done
    part=$(ls "$w"/ns.csv.part-* 2>/dev/null)
    "$locate" "$good" -o "$w/ns.csv" -q 2>"$w/log"  # the same output, from outside: cleans up
    if [ -n "$part" ] && [ -e "$part" ]; then still=1; else still=0; fi
    tail -n +2001 "$good" | timeout 60 cat >&3
    exec 3>&-
    wait $outer
    rc=$?
    if [ $still -eq 1 ] && [ $rc -eq 0 ] && cmp -s "$w/direct.csv" "$w/ns.csv"; then
        pass "a run in another PID namespace keeps its OUT.part while another run of that output cleans up, and commits"
    else fail "PID namespace: part '$part' kept=$still, exit $rc: $(head -c 300 "$w/nslog")"; fi
else
    echo "skip a run in another PID namespace: unshare -r -p cannot make one here"
fi

# --- 8. a doubled SIGTERM (GNU timeout: the process, then its group) leaves the checkpoint -------
sed 's/^duration = .*/duration = 100/' "$w/tiny.toml" >"$w/long.toml"
for try in 1 2 3; do
    rm -f "$w"/t.h5* "$w/t.ckpt"
    timeout -s TERM 1.5 "$sim" run "$w/long.toml" -o "$w/t.h5" --checkpoint "$w/t.ckpt" \
        --threads 1 -q >"$w/log" 2>&1
    rc=$?
    if [ $rc -eq 124 ] && [ -s "$w/t.ckpt" ] && ! ls "$w"/t.h5* >/dev/null 2>&1 &&
       grep -q "interrupted by SIGTERM" "$w/log"; then
        pass "timeout 1.5 sim-tracer run --checkpoint (try $try): a checkpoint, no output, said so"
    else fail "timeout (try $try): exit $rc, $(ls "$w" | grep -E '^t\.' | tr '\n' ' ') $(head -c 300 "$w/log")"; fi
done
# Two signals delivered one on top of the other, deterministically: sent while the run is stopped,
# both are pending when it continues (two of one kind would merge into one). The second one
# handled, the echo, once ended the run at once, before its checkpoint.
rm -f "$w"/t.h5* "$w/t.ckpt"
"$sim" run "$w/long.toml" -o "$w/t.h5" --checkpoint "$w/t.ckpt" --threads 1 -q >"$w/log" 2>&1 &
pid=$!
for _ in $(seq 300); do ls "$w"/t.h5.part-* >/dev/null 2>&1 && break; sleep 0.1; done
kill -STOP $pid
kill -TERM $pid
kill -HUP $pid
kill -CONT $pid
wait $pid
rc=$?
if { [ $rc -eq 129 ] || [ $rc -eq 143 ]; } && [ -s "$w/t.ckpt" ] && ! ls "$w"/t.h5* >/dev/null 2>&1 &&
   grep -qE "interrupted by SIG(HUP|TERM); no output written" "$w/log"; then
    pass "SIGTERM and SIGHUP at once: exit $rc (the first one's) with the checkpoint written"
else fail "SIGTERM and SIGHUP at once: exit $rc, $(ls "$w" | grep -E '^t\.' | tr '\n' ' ') $(head -c 300 "$w/log")"; fi

finish
