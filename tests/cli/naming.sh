#!/usr/bin/env bash
# The project's naming (.clang-tidy; docs/architecture.md, "Conventions"): clang-tidy's
# readability-identifier-naming over the translation units of the libraries and the programs
# (a unity build's batches cover their sources; every header of the project, public or private,
# is checked where those include it). Any name off the convention fails the check, with its
# file and line. The tests' 130 translation units take clang-tidy five times as long as the
# rest (ten minutes on two cores): by default the tests are only searched for the k-prefixed
# constants the convention replaced; PEPTKIT_NAMING_TESTS=1 runs clang-tidy over them too.
#   naming.sh BIN_DIR SOURCE_DIR [SHARED_DATA_DIR]
#   PEPTKIT_NAMING_JOBS (default: the cores)   PEPTKIT_NAMING_TESTS=1 (the tests too)
set -euo pipefail
build=$(cd "$1/.." && pwd)
src=$(cd "$2" && pwd)
tidy=$(command -v clang-tidy || command -v clang-tidy-14 || true)
if [ -z "$tidy" ]; then
    echo "FAIL naming: clang-tidy not found (Debian: apt-get install clang-tidy; scripts/setup.sh installs it)"
    exit 1
fi
# It must start and read the project's configuration with the check on (clang-tidy ignores an
# option it does not know, but not a configuration it cannot parse).
if ! listed=$("$tidy" --config-file="$src/.clang-tidy" --list-checks 2>&1) ||
    ! grep -q 'readability-identifier-naming' <<<"$listed"; then
    echo "FAIL naming: $tidy does not run readability-identifier-naming with $src/.clang-tidy:"
    echo "$listed" | tail -5
    exit 1
fi
if [ ! -f "$build/compile_commands.json" ]; then
    echo "FAIL naming: $build/compile_commands.json not found (CMAKE_EXPORT_COMPILE_COMMANDS is on in CMakeLists.txt)"
    exit 1
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The tests' precompiled header is GCC's: clang-tidy (clang) cannot read it, so each test is
# given the header's text instead (a copy without the .gch beside it).
python3 - "$build/compile_commands.json" "$work" "$src" "${PEPTKIT_NAMING_TESTS:-0}" "$build" <<'PY'
import json, os, shlex, shutil, sys
entries = json.load(open(sys.argv[1]))
work, src, tests, build = sys.argv[2], sys.argv[3], sys.argv[4] == "1", sys.argv[5]
test_roots = (os.path.join(src, "tests") + os.sep, os.path.join(build, "tests") + os.sep)
out = []
copies = {}  # each precompiled header once, whatever the number of units that use it
for e in entries:
    path = os.path.normpath(os.path.join(e.get("directory", ""), e["file"]))
    if not tests and path.startswith(test_roots):
        continue
    args = e.get("arguments") or shlex.split(e["command"])
    fixed = []
    k = 0
    while k < len(args):
        a = args[k]
        if a in ("-include", "--include") and k + 1 < len(args) and args[k + 1].endswith("cmake_pch.hxx"):
            header = args[k + 1]
            if header not in copies:
                copies[header] = os.path.join(work, "pch%d.hxx" % len(copies))
                shutil.copyfile(header, copies[header])
            fixed += ["-include", copies[header]]
            k += 2
            continue
        if a != "-Winvalid-pch":
            fixed.append(a)
        k += 1
    e = dict(e)
    e.pop("command", None)
    e["arguments"] = fixed
    out.append(e)
json.dump(out, open(os.path.join(work, "compile_commands.json"), "w"))
with open(os.path.join(work, "files"), "w") as f:
    for e in out:
        f.write(e["file"] + "\n")
PY
units=$(wc -l <"$work/files")
if [ "$units" -eq 0 ]; then
    echo "FAIL naming: no translation unit of the libraries or programs in $build/compile_commands.json"
    exit 1
fi
jobs=${PEPTKIT_NAMING_JOBS:-$(nproc)}
# One clang-tidy per translation unit, the project's .clang-tidy for its checks; each unit's
# output in UNIT.log and its exit status in UNIT.status (0: clean; else a name off the
# convention, which WarningsAsErrors makes an error, or a unit clang could not read).
xargs -a "$work/files" -d '\n' -P "$jobs" -I{} sh -c \
    'log="$2/$(printf %s "$4" | md5sum | cut -c1-16)"; "$1" --quiet -p "$2" --config-file="$3/.clang-tidy" "$4" >"$log.log" 2>&1; echo "$? $4" >"$log.status"' \
    _ "$tidy" "$work" "$src" {}
# The tests, when clang-tidy does not read them: no constant declared with a k prefix.
if [ "${PEPTKIT_NAMING_TESTS:-0}" != 1 ]; then
    # A name kName anywhere in their code (not in comments or strings; benchmark::kMillisecond
    # and the like, qualified, are Google Benchmark's).
    grep -rnE '\bk[A-Z][A-Za-z0-9]*\b' "$src/tests" --include='*.cpp' --include='*.hpp' --include='*.h' |
        sed -E 's#//.*$##; s/"([^"\\]|\\.)*"//g' |
        grep -E '(^|[^:A-Za-z0-9_])k[A-Z][A-Za-z0-9]*\b' |
        sed "s#^$src/##; s/\$/ (a name kName: name constants snake_case)/" >>"$work/k-constants" || true
fi
# What it found, once per place (a header is seen by every file that includes it).
sed -E 's/\x1b\[[0-9;]*m//g' "$work"/*.log | grep -E "^.+:[0-9]+:[0-9]+: (warning|error): " | sort -u >"$work/found" || true
# A unit that failed with nothing of that form (clang-tidy crashed, an unknown argument, a
# missing header without a location): its last lines.
for status in "$work"/*.status; do
    read -r rc unit <"$status"
    [ "$rc" = 0 ] && continue
    log=${status%.status}.log
    if ! sed -E 's/\x1b\[[0-9;]*m//g' "$log" | grep -qE "^.+:[0-9]+:[0-9]+: (warning|error): "; then
        { echo "$unit: clang-tidy exited with $rc:"; tail -5 "$log"; } >>"$work/found"
    fi
done
if [ "$(ls "$work"/*.status 2>/dev/null | wc -l)" -ne "$units" ]; then
    echo "clang-tidy ran on $(ls "$work"/*.status 2>/dev/null | wc -l) of $units translation units" >>"$work/found"
fi
if [ -f "$work/k-constants" ]; then cat "$work/k-constants" >>"$work/found"; fi
if [ -s "$work/found" ]; then
    sed "s#^$src/##" "$work/found"
    echo "FAIL naming: $(wc -l <"$work/found") names or errors off the convention (.clang-tidy says which is which)"
    exit 1
fi
echo "naming: $units translation units, every name follows .clang-tidy"
