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
if [ ! -f "$build/compile_commands.json" ]; then
    echo "FAIL naming: $build/compile_commands.json not found (CMAKE_EXPORT_COMPILE_COMMANDS is on in CMakeLists.txt)"
    exit 1
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The tests' precompiled header is GCC's: clang-tidy (clang) cannot read it, so each test is
# given the header's text instead (a copy without the .gch beside it).
python3 - "$build/compile_commands.json" "$work" "$src" "${PEPTKIT_NAMING_TESTS:-0}" <<'PY'
import json, os, shlex, shutil, sys
entries = json.load(open(sys.argv[1]))
work, src, tests = sys.argv[2], sys.argv[3], sys.argv[4] == "1"
out = []
for i, e in enumerate(entries):
    if not tests and "/tests/" in e["file"]:
        continue
    args = e.get("arguments") or shlex.split(e["command"])
    fixed = []
    it = iter(range(len(args)))
    skip = False
    for k, a in enumerate(args):
        if skip:
            skip = False
            continue
        if a in ("-include", "--include") and k + 1 < len(args) and args[k + 1].endswith("cmake_pch.hxx"):
            copy = os.path.join(work, "pch%d.hxx" % i)
            shutil.copyfile(args[k + 1], copy)
            fixed += ["-include", copy]
            skip = True
            continue
        if a == "-Winvalid-pch":
            continue
        fixed.append(a)
    e = dict(e)
    e.pop("command", None)
    e["arguments"] = fixed
    out.append(e)
json.dump(out, open(os.path.join(work, "compile_commands.json"), "w"))
with open(os.path.join(work, "files"), "w") as f:
    for e in out:
        f.write(e["file"] + "\n")
PY
jobs=${PEPTKIT_NAMING_JOBS:-$(nproc)}
# One clang-tidy per translation unit, the project's .clang-tidy for its checks.
xargs -a "$work/files" -P "$jobs" -I{} sh -c \
    '"$1" --quiet -p "$2" --config-file="$3/.clang-tidy" "$4" >"$2/$(echo "$4" | md5sum | cut -c1-16).log" 2>&1 || true' \
    _ "$tidy" "$work" "$src" {}
# The tests, when clang-tidy does not read them: no constant declared with a k prefix.
if [ "${PEPTKIT_NAMING_TESTS:-0}" != 1 ]; then
    grep -rnE '(const|constexpr)[^=;(]*[ *&]k[A-Z][A-Za-z0-9]*( *=| *\[| *\{)' "$src/tests" \
        --include='*.cpp' --include='*.hpp' --include='*.h' | sed "s#^$src/##; s/\$/ (a constant named kName: name it snake_case)/" >>"$work/k-constants" || true
fi
# What it found, once per place (a header is seen by every file that includes it).
grep -hE "^[^ ]+:[0-9]+:[0-9]+: (warning|error): " "$work"/*.log | sed -E 's/\x1b\[[0-9;]*m//g' | sort -u >"$work/found" || true
[ -f "$work/k-constants" ] && cat "$work/k-constants" >>"$work/found"
if [ -s "$work/found" ]; then
    sed "s#^$src/##" "$work/found"
    echo "FAIL naming: $(wc -l <"$work/found") names or errors off the convention (.clang-tidy says which is which)"
    exit 1
fi
echo "naming: $(wc -l <"$work/files") translation units, every name follows .clang-tidy"
