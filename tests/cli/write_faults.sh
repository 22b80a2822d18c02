#!/usr/bin/env bash
# Every writer against a real write failure: the file size limit (ulimit -f, with SIGXFSZ
# ignored, so that write() fails with EFBIG exactly as it fails with ENOSPC on a full disk) set
# so that the writing fails at the start, in the middle and at the close of each output. Each
# run must exit 1 with a message that names the output and the cause, and leave no output and
# no temporary file behind.
#
# A program writing several files (pept-fields' OUT.h5, .xdmf and figures; compare's; sim-tracer
# validate's table and figures) must leave none of them when a later one fails, not only the
# largest. The limit is per file, so a later, smaller file is made to fail by lowering the
# running program's limit (prlimit) once its first files are complete; and, where this user may
# mount a private tmpfs (unshare -rm), by a really full disk cut at the chosen file: the .xdmf
# after a complete .h5, the third figure after two.
#   tests/cli/write_faults.sh BIN_DIR SOURCE_DIR [SHARED_DATA_DIR]
set -u
bin=$1
src=$2
source "$2/tests/support/cli_checks.sh"

# The inputs: 300,000 LORs through a point (pept-locate), a 2 s circle track (sim-tracer).
awk 'BEGIN { print "t,x1,y1,z1,x2,y2,z2";
             for (i = 0; i < 300000; i++) printf "%d,%g,%g,-300,%g,%g,300\n", i, i % 97, i % 89, -(i % 97), -(i % 89) }' \
    > "$w/lors.csv"
cp "$src/data-samples/track_circle.csv" "$w/track.csv"
# The tiny drum, short: 0.1 s of settling and 0.2 s of rotation.
sed 's/^settle = .*/settle = 0.1/; s/^duration = .*/duration = 0.2/' \
    "$src/data-samples/scenarios/tiny.toml" > "$w/tiny.toml"
mkdir "$w/out"

# log_pipe: opens $log_fd, a pipe to a `cat` (its pid $log_cat) that writes $w/log: a command's
# stderr, which the file size limit would cut if it went to a file. log_done closes the pipe
# and waits for the cat, so that the log is whole before it is read (a bare `wait` did not
# always wait for a process substitution, and the log was read empty under load).
log_pipe() {
    exec {log_fd}> >(cat >"$w/log")
    log_cat=$!
}
log_done() {
    exec {log_fd}>&-
    wait "$log_cat" 2>/dev/null
}

# limited KB COMMAND...: runs COMMAND with files limited to KB kilobytes (of 1024 bytes); its
# stderr goes through a pipe (not limited) to $w/log.
limited() {
    local kb=$1
    shift
    log_pipe
    (trap '' XFSZ; ulimit -f "$kb"; exec "$@") >/dev/null 2>&"$log_fd"
    local rc=$?
    log_done
    return $rc
}

# size_kb COMMAND...: the size, in whole kilobytes rounded up, of the largest file the command
# leaves in out/ (or in a folder in it) when nothing fails.
size_kb() {
    rm -rf "$w/out" && mkdir "$w/out"
    "$@" >/dev/null 2>&1 || { echo 0; return; }
    local bytes
    bytes=$(find "$w/out" -type f -printf '%s\n' | sort -n | tail -1)
    echo $(((${bytes:-0} + 1023) / 1024))
}

# left_in_out: what is in out/ (files and folders, hidden ones too), one line.
left_in_out() { find "$w/out" -mindepth 1 -printf '%P ' 2>/dev/null; }

# check NAME COMMAND...: fails the command at the start, in the middle and at the close.
check() {
    local name=$1
    shift
    local full
    full=$(size_kb "$@")
    if [ "$full" -lt 1 ]; then fail "$name: no output without a limit"; return; fi
    local kb
    for kb in $(printf "%s\n" 0 $((full / 2)) $((full - 1)) | sort -un); do
        rm -rf "$w/out" && mkdir "$w/out"
        limited "$kb" "$@"
        local rc=$?
        local left
        left=$(left_in_out)
        if [ $rc -ne 1 ]; then
            fail "$name, cut at $kb of $full KB: exit $rc: $(head -c 300 "$w/log")"
        elif ! grep -q "error: .*out/.*File too large" "$w/log"; then
            fail "$name, cut at $kb of $full KB: the message does not name the output and the cause: $(head -c 300 "$w/log")"
        elif [ -n "$left" ]; then
            fail "$name, cut at $kb of $full KB: left behind: $left"
        else
            pass "$name, cut at $kb of $full KB"
        fi
    done
}

check "pept-locate -> CSV" "$bin/pept-locate" "$w/lors.csv" --sample-size 20 -o "$w/out/loc.csv" -q
check "pept-locate -> HDF5" "$bin/pept-locate" "$w/lors.csv" --sample-size 20 -o "$w/out/loc.h5" -q
check "sim-tracer lors -> CSV and truth" "$bin/sim-tracer" lors "$w/track.csv" -o "$w/out/l.csv" \
    --seed 1 -q
check "sim-tracer lors -> HDF5" "$bin/sim-tracer" lors "$w/track.csv" -o "$w/out/l.h5" --seed 1 -q

# Several files: a later one fails, and none of them is left.
if command -v prlimit >/dev/null; then have_prlimit=1; else have_prlimit=0; fi
# pngs_done: sets pngs to the number of complete figures in out/ and a folder in it, staged ones
# too (globs only, no process: the poll must be quick).
pngs_done() {
    local list
    list=(); shopt -s nullglob
    list=("$w"/out/*.png "$w"/out/*/*.png "$w"/out/.peptkit-stage-*/*.png "$w"/out/*/.peptkit-stage-*/*.png)
    shopt -u nullglob
    pngs=${#list[@]}
}
# check_later NAME COUNT COMMAND...: once COUNT figures (PNG) of the command are complete, its
# file size limit is lowered to 1 KB, so that the next figure fails after the .h5 (or the
# table) and COUNT figures were written. The message must name a figure.
check_later() {
    local name=$1 count=$2
    shift 2
    if [ $have_prlimit -eq 0 ]; then echo "skip $name: no prlimit"; return; fi
    rm -rf "$w/out" && mkdir "$w/out"
    log_pipe
    (trap '' XFSZ; exec "$@") >/dev/null 2>&"$log_fd" &
    local pid=$! n=0
    for _ in $(seq 6000); do
        pngs_done
        n=$pngs
        [ "$n" -ge "$count" ] && break
        sleep 0.005
    done
    prlimit --pid $pid --fsize=1024 2>/dev/null
    wait $pid
    local rc=$?
    log_done
    local left
    left=$(left_in_out)
    if [ "$n" -lt "$count" ]; then
        fail "$name: $count figures never appeared (exit $rc): $(head -c 300 "$w/log")"
    elif [ $rc -ne 1 ]; then
        fail "$name, after $n figures: exit $rc: $(head -c 300 "$w/log")"
    elif ! grep -q "error: .*out/.*\.png.*File too large" "$w/log"; then
        fail "$name, after $n figures: the message does not name a figure and the cause: $(head -c 300 "$w/log")"
    elif [ -n "$left" ]; then
        fail "$name, a figure cut after $n: left behind: $left"
    else
        pass "$name: a figure cut once $n were complete, none left"
    fi
}

# With a private tmpfs (unshare -rm: a user and mount namespace), a disk really full at a byte
# of the outputs' sum: every file written before the chosen one fits, the chosen one does not.
if unshare -rm sh -c 'mount -t tmpfs -o size=4k tmpfs "$1"' _ "$w/out" 2>/dev/null; then
    have_tmpfs=1
else
    have_tmpfs=0
fi
# pages_kb FILE...: the room the files take on a tmpfs (whole 4 KiB pages), in KB.
pages_kb() {
    local f kb=0
    for f in "$@"; do kb=$((kb + ($(stat -c %s "$f") + 4095) / 4096 * 4)); done
    echo $kb
}
# disk_full NAME KB WHAT COMMAND...: runs the command with out/ a tmpfs of KB kilobytes; it must
# exit 1 naming out/WHAT and the full disk, and leave nothing in out/.
disk_full() {
    local name=$1 kb=$2 what=$3
    shift 3
    if [ $have_tmpfs -eq 0 ]; then echo "skip $name: no private tmpfs here (unshare -rm)"; return; fi
    rm -rf "$w/out" && mkdir "$w/out"
    unshare -rm bash -c 'mount -t tmpfs -o size="$1"k tmpfs "$2" || exit 99; out=$2; log=$3
        shift 3; "$@" >/dev/null 2>"$log"; rc=$?; find "$out" -mindepth 1 -printf "%P " >"$log.left"
        exit $rc' _ "$kb" "$w/out" "$w/log" "$@"
    local rc=$?
    local left
    left=$(cat "$w/log.left" 2>/dev/null)
    if [ $rc -ne 1 ]; then
        fail "$name, a disk of $kb KB: exit $rc: $(head -c 300 "$w/log")"
    elif ! grep -q "error: .*out/$what.*No space left on device" "$w/log"; then
        fail "$name, a disk of $kb KB: the message does not name out/$what and the full disk: $(head -c 300 "$w/log")"
    elif [ -n "$left" ]; then
        fail "$name, a disk of $kb KB: left behind: $left"
    else
        pass "$name, a disk full at $what ($kb KB)"
    fi
}

# pept-fields: OUT.h5, its .xdmf and the figures (a folder the run makes).
fields=("$bin/pept-fields" "$w/track.csv" --cell 4 -q)
check "pept-fields -> HDF5 and XDMF" "${fields[@]}" -o "$w/out/f.h5"
check "pept-fields -> HDF5, XDMF and figures" "${fields[@]}" -o "$w/out/f.h5" --png "$w/out/png"
check_later "pept-fields -> figures" 2 "${fields[@]}" -o "$w/out/f.h5" --png "$w/out/png"
rm -rf "$w/out" && mkdir "$w/out"
"${fields[@]}" -o "$w/out/f.h5" --png "$w/out/png" 2>"$w/log" || fail "pept-fields: $(cat "$w/log")"
# The room of the .h5; of the .h5, the .xdmf and the first two figures (with their provenance),
# and one page of the third (figures per plane, xy before xz).
p=$w/out/png
h5_kb=$(pages_kb "$w/out/f.h5")
two_kb=$(($(pages_kb "$w/out/f.h5" "$w/out/f.xdmf" "$p"/occupancy_xy.* "$p"/velocity_xy.*) + 4))
disk_full "pept-fields -> XDMF" "$h5_kb" f.xdmf "${fields[@]}" -o "$w/out/f.h5" --png "$w/out/png"
disk_full "pept-fields -> the third figure" "$two_kb" png/occupancy_xz.png \
    "${fields[@]}" -o "$w/out/f.h5" --png "$w/out/png"
# The .xdmf cannot be moved into place (a folder of its name): nothing of the run appears.
rm -rf "$w/out" && mkdir -p "$w/out/f.xdmf"
"${fields[@]}" -o "$w/out/f.h5" --png "$w/out/png" >/dev/null 2>"$w/log"
rc=$?
if [ $rc -eq 1 ] && grep -q "out/f.xdmf: a folder of that name" "$w/log" &&
   [ "$(left_in_out)" = "f.xdmf " ]; then
    pass "pept-fields: the .xdmf in the way of a folder: exit 1, neither the .h5 nor a figure left"
else
    fail "pept-fields, a folder at the .xdmf: exit $rc, left $(left_in_out): $(head -c 300 "$w/log")"
fi

# pept-fields compare: DIFF.h5, its .xdmf and the difference maps.
awk -F, -v OFS=, 'NR == 1 { print; next } { $2 += 3; print }' "$w/track.csv" > "$w/shifted.csv"
"${fields[@]}" -o "$w/a.h5" && "${fields[@]}" "$w/shifted.csv" -o "$w/b.h5" ||
    fail "pept-fields for compare"
compare=("$bin/pept-fields" compare "$w/a.h5" "$w/b.h5")
check "pept-fields compare -> HDF5, XDMF and maps" "${compare[@]}" -o "$w/out/d.h5" --png "$w/out/dpng"
check_later "pept-fields compare -> maps" 1 "${compare[@]}" -o "$w/out/d.h5" --png "$w/out/dpng"
rm -rf "$w/out" && mkdir "$w/out"
"${compare[@]}" -o "$w/out/d.h5" >/dev/null 2>"$w/log" || fail "compare: $(cat "$w/log")"
disk_full "pept-fields compare -> XDMF" "$(pages_kb "$w/out/d.h5")" d.xdmf "${compare[@]}" \
    -o "$w/out/d.h5" --png "$w/out/dpng"

# sim-tracer validate: the table and the figures (into out/ itself: --png takes a folder that
# exists).
check "sim-tracer validate -> table and figures" "$bin/sim-tracer" validate --table "$w/out/v.md" \
    --png "$w/out"
check_later "sim-tracer validate -> figures" 2 "$bin/sim-tracer" validate --table "$w/out/v.md" \
    --png "$w/out"

# sim-tracer accuracy: its table and its figure (a limit of 0 KB cuts the table, written first,
# the others the figure); they appear together or not at all: a disk full at the figure must
# take the table away too.
acc=("$bin/sim-tracer" accuracy --activities 5 --speeds 0.5 --locations 20)
check "sim-tracer accuracy -> table and PNG" "${acc[@]}" --table "$w/out/acc.md" --png "$w/out/acc.png"
rm -rf "$w/out" && mkdir "$w/out"
"${acc[@]}" --table "$w/out/acc.md" >/dev/null 2>"$w/log" || fail "accuracy: $(cat "$w/log")"
disk_full "sim-tracer accuracy -> the figure after the table" "$(pages_kb "$w/out/acc.md")" acc.png \
    "${acc[@]}" --table "$w/out/acc.md" --png "$w/out/acc.png"

# sim-tracer count-rates: the same pair, from the reference curve (when the shared data are here).
curve=${3:-}/forte-gate-countrate/countrate_525mm.csv
if [ -f "$curve" ]; then
    cr=("$bin/sim-tracer" count-rates "$curve" --draws 100000)
    check "sim-tracer count-rates -> table and PNG" "${cr[@]}" --table "$w/out/cr.md" --png "$w/out/cr.png"
    rm -rf "$w/out" && mkdir "$w/out"
    "${cr[@]}" --table "$w/out/cr.md" >/dev/null 2>"$w/log" || fail "count-rates: $(cat "$w/log")"
    disk_full "sim-tracer count-rates -> the figure after the table" "$(pages_kb "$w/out/cr.md")" cr.png \
        "${cr[@]}" --table "$w/out/cr.md" --png "$w/out/cr.png"
else
    echo "skip sim-tracer count-rates: no reference curve at $curve"
fi

# sim-tracer mesh: the STL (and its provenance beside it).
check "sim-tracer mesh -> STL (binary)" "$bin/sim-tracer" mesh "$w/tiny.toml" -o "$w/out/d.stl"
check "sim-tracer mesh -> STL (ASCII)" "$bin/sim-tracer" mesh "$w/tiny.toml" -o "$w/out/d.stl" --ascii

# sim-tracer run: the H5MD file.
run=("$bin/sim-tracer" run "$w/tiny.toml" --threads 1 -q)
check "sim-tracer run -> H5MD" "${run[@]}" -o "$w/out/s.h5"
rm -rf "$w/out" && mkdir "$w/out"
"${run[@]}" -o "$w/whole.h5" 2>"$w/log" || fail "sim-tracer run: $(cat "$w/log")"

# With --lors, the LOR file cut: the H5MD file is complete and kept (the LORs are made from it
# again by `sim-tracer lors`); no LOR file, no temporary file.
"${run[@]}" -o "$w/out/s.h5" --lors "$w/out/l.h5" --activity 30 2>"$w/log" || fail "run --lors: $(cat "$w/log")"
sim_kb=$((($(stat -c %s "$w/out/s.h5") + 1023) / 1024))
lors_kb=$((($(stat -c %s "$w/out/l.h5") + 1023) / 1024))
if [ "$lors_kb" -le "$sim_kb" ]; then
    fail "run --lors: the LOR file ($lors_kb KB) is not larger than the H5MD file ($sim_kb KB)"
fi
for kb in $(printf "%s\n" "$sim_kb" $(((sim_kb + lors_kb) / 2)) $((lors_kb - 1)) | sort -un); do
    [ "$kb" -lt "$lors_kb" ] || continue
    rm -rf "$w/out" && mkdir "$w/out"
    limited "$kb" "${run[@]}" -o "$w/out/s.h5" --lors "$w/out/l.h5" --activity 30
    rc=$?
    left=$(left_in_out)
    if [ $rc -ne 1 ]; then
        fail "run --lors, cut at $kb of $lors_kb KB: exit $rc: $(head -c 300 "$w/log")"
    elif ! grep -q "error: .*out/l.h5.*File too large.*s.h5 is complete and kept" "$w/log"; then
        fail "run --lors, cut at $kb KB: the message: $(head -c 400 "$w/log")"
    elif [ "$left" != "s.h5 " ] || ! h5diff "$w/whole.h5" "$w/out/s.h5" >/dev/null 2>&1; then
        fail "run --lors, cut at $kb KB: left $left (s.h5 alone, as a whole run, expected)"
    else
        pass "run --lors, the LOR file cut at $kb of $lors_kb KB: the H5MD file kept whole, no LOR file"
    fi
done

# With --checkpoint (one every block of steps): a checkpoint or the output cut. No output and no
# temporary file are left; a checkpoint left is a complete one, and resumed it gives the whole
# run's data.
ckrun=("${run[@]}" -o "$w/out/s.h5" --checkpoint "$w/out/ck.h5" --checkpoint-every 1e-9)
full=$(size_kb "${ckrun[@]}")
for kb in $(printf "%s\n" 0 $((full / 2)) $((full - 1)) | sort -un); do
    rm -rf "$w/out" && mkdir "$w/out"
    limited "$kb" "${ckrun[@]}"
    rc=$?
    left=$(left_in_out)
    if [ $rc -ne 1 ] || ! grep -q "error: .*out/.*File too large" "$w/log"; then
        fail "run --checkpoint, cut at $kb of $full KB: exit $rc: $(head -c 300 "$w/log")"
    elif [ -n "$left" ] && [ "$left" != "ck.h5 " ]; then
        fail "run --checkpoint, cut at $kb of $full KB: left behind: $left"
    elif [ -n "$left" ] && ! { "$bin/sim-tracer" run --resume "$w/out/ck.h5" -o "$w/resumed.h5" \
            --threads 1 -q 2>"$w/log" &&
            h5diff --exclude-attribute /parameters "$w/whole.h5" "$w/resumed.h5" >/dev/null 2>&1; }; then
        fail "run --checkpoint, cut at $kb of $full KB: the checkpoint left does not resume to the whole run: $(head -c 300 "$w/log")"
    else
        pass "run --checkpoint, cut at $kb of $full KB: no output${left:+, a checkpoint that resumes to the whole run}"
    fi
done

finish
