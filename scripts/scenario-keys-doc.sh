#!/usr/bin/env bash
# Writes the generated tables of every scenario key (`sim-tracer run --keys`) into
# docs/scenarios.md, between its <!-- keys:TABLE --> and <!-- /keys --> markers (a test checks
# that the page holds exactly these tables).
#   scripts/scenario-keys-doc.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
sim=${1:-build}/bin/sim-tracer
[ -x "$sim" ] || { echo "scenario-keys-doc: no $sim (build first: scripts/setup.sh)" >&2; exit 2; }
keys=$(mktemp)
trap 'rm -f "$keys" docs/scenarios.md.part' EXIT
"$sim" run --keys >"$keys"
python3 - "$keys" docs/scenarios.md <<'PY'
import re, sys
tables = {}
name = None
for line in open(sys.argv[1], encoding="utf-8").read().split("\n"):
    m = re.match(r"^### \[+([a-z.]+)\]+$", line)
    if m:
        name = m.group(1)
        tables[name] = []
    elif name is not None and line.startswith("|"):
        tables[name].append(line)
page = open(sys.argv[2], encoding="utf-8").read()
def table(m):
    body = "\n".join(tables[m.group(1)])
    return "<!-- keys:%s -->\n%s\n<!-- /keys -->" % (m.group(1), body)
new = re.sub(r"<!-- keys:([a-z.]+) -->\n.*?<!-- /keys -->", table, page, flags=re.S)
open(sys.argv[2] + ".part", "w", encoding="utf-8").write(new)
PY
mv docs/scenarios.md.part docs/scenarios.md
echo "scenario-keys-doc: docs/scenarios.md's key tables written from $sim run --keys"
