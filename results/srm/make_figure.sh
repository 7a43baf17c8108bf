#!/usr/bin/env bash
# Draw results/srm/cross_section_right_arm.png: build (or reuse from the cache) the Hubo right-arm map, export
# it, and plot its x-z slice about the right shoulder (Body_RSP) at home.
#   results/srm/make_figure.sh [path/to/throwkit]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
tk="${1:-$here/../../build/throwkit}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
file=$("$tk" srm build --json --quiet --group right_arm --ee ball --samples 1000000 | /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["file"])')
"$tk" srm info --json "$file" > "$tmp/info.json"
"$tk" srm export "$file" --csv -o "$tmp/map.csv"
"$tk" fk --json --link Body_RSP > "$tmp/fk.json"
/usr/bin/python3 "$here/cross_section.py" --csv "$tmp/map.csv" --fk "$tmp/fk.json" --info "$tmp/info.json" \
  -o "$here/cross_section_right_arm.png"
