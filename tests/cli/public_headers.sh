#!/usr/bin/env bash
# Every public header (lib/*/include, sim/.../include, apps/common/include) is included by a
# test of its own concept: some file under tests/ (unit tests, fuzz targets, benchmarks, at any
# depth) includes it directly, or it is on the exemption list tests/public_header_exemptions.txt
# (one header as an #include spells it, then "# why", per line: headers of plain data or
# interfaces that every test of their users exercises). A header neither tested nor exempt,
# and an exemption for a header that no longer exists or is now tested, fail the check.
#   public_headers.sh BIN_DIR SOURCE_DIR [SHARED_DATA_DIR]
set -euo pipefail
src=$2
list=$src/tests/public_header_exemptions.txt
declare -A exempt=()
if [ -f "$list" ]; then
    while IFS= read -r line; do
        name=${line%%#*}
        name=${name//[[:space:]]/}
        [ -n "$name" ] || continue
        if [[ $line != *"#"?* ]]; then
            echo "FAIL $list: '$name' has no reason (write: HEADER  # why)"
            exit 1
        fi
        exempt[$name]=1
    done <"$list"
fi
# Every #include "peptkit/..." of the tests, once.
included=$(grep -rhoE '#include "peptkit/[^"]+"' "$src/tests" | sed -E 's/#include "(.*)"/\1/' | sort -u)
bad=0
declare -A public=()
while IFS= read -r header; do
    name=peptkit/${header#*/include/peptkit/}
    public[$name]=1
    if grep -qxF "$name" <<<"$included"; then
        if [ -n "${exempt[$name]:-}" ]; then
            echo "FAIL $name is tested now: take it off $list"
            bad=1
        fi
    elif [ -z "${exempt[$name]:-}" ]; then
        echo "FAIL $name: no test includes it (test its concept, or exempt it in $list, with why)"
        bad=1
    fi
done < <(find "$src/lib" "$src/sim" "$src/apps" -path '*/include/peptkit/*' -name '*.hpp' | sort)
for name in "${!exempt[@]}"; do
    if [ -z "${public[$name]:-}" ]; then
        echo "FAIL $list: $name is not a public header (any more)"
        bad=1
    fi
done
[ "$bad" -eq 0 ] && echo "ok: ${#public[@]} public headers, each tested or exempt (${#exempt[@]} exempt)"
exit $bad
