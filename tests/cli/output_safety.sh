#!/usr/bin/env bash
# Output safety, second round: a pipe's first bytes, read to recognise its format, still reach the
# reader. docs/reliability.md ("Output safety, second round") lists what each case holds.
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

finish
