# `logged NAME CMD...` for the scripts that run long cases (sourced, not run): runs CMD and
# appends a line NAME, the command, its start and end (UTC), wall time (s) and exit status,
# tab-separated, to the file named by $log (made with its header line if absent); returns CMD's
# exit status.
logged() {
    local name=$1
    shift
    local start t0 t1 status=0
    [ -s "$log" ] || printf 'case\tcommand\tstart\tend\twall_s\texit\n' >"$log"
    start=$(date -u +%FT%TZ)
    t0=$(date +%s.%N)
    "$@" || status=$?
    t1=$(date +%s.%N)
    printf '%s\t%s\t%s\t%s\t%.1f\t%d\n' "$name" "$*" "$start" "$(date -u +%FT%TZ)" \
        "$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')" "$status" >>"$log"
    return "$status"
}
