#!/usr/bin/env bash
# The oracle of a change that must not change what runs produce: runs every bundled scenario
# (or those named) with two romie binaries and compares their run directories. Both must hold
# the same files, each byte-identical, except metrics.json, which must be identical apart from
# its wall-time fields (wall_time_s, real_time_factor, wall_time_breakdown_s) and the build's
# version (romie), which differ between any two builds.
#   tools/same-records.sh OLD_ROMIE NEW_ROMIE [scenarios/x.yaml ...]
# An old binary comes from any commit: git worktree add /tmp/old REV && bash /tmp/old/tools/build.sh
# Exit 0 when every scenario matches, 1 when one differs (the differing files are named).
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 2 ] || { echo "usage: $0 OLD_ROMIE NEW_ROMIE [SCENARIO...]" >&2; exit 2; }
old=$(realpath "$1") new=$(realpath "$2"); shift 2
scenarios=("$@")
[ ${#scenarios[@]} -gt 0 ] || scenarios=(scenarios/*.yaml)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# metrics.json without its wall-time fields, keys sorted, one value a line
strip_wall() {
  python3 -c 'import json,sys; m=json.load(open(sys.argv[1]))
for k in ("wall_time_s","real_time_factor","wall_time_breakdown_s","romie"): m.pop(k,None)
print(json.dumps(m,indent=1,sort_keys=True))' "$1"
}
status=0
for s in "${scenarios[@]}"; do
  name=$(basename "$s" .yaml)
  for side in old new; do
    bin=$old; [ $side = new ] && bin=$new
    start=$(date +%s%N)
    "$bin" run "$s" --no-render --out "$work/$side/$name" >/dev/null 2>"$work/$name.$side.err" || true
    echo "$name $side: $(( ($(date +%s%N) - start) / 1000000 )) ms wall"
  done
  bad=()
  # every file of either directory, metrics.json apart
  # (report.html and summary.md are made from the records and show wall time: not compared)
  files=$( (ls "$work/old/$name" "$work/new/$name" 2>/dev/null || true) | grep -v -e '^$' -e ':$' -e '^metrics.json$' -e '^report.html$' -e '^summary.md$' | sort -u)
  for f in $files; do
    cmp -s "$work/old/$name/$f" "$work/new/$name/$f" || bad+=("$f")
  done
  if [ -f "$work/old/$name/metrics.json" ] && [ -f "$work/new/$name/metrics.json" ]; then
    diff -q <(strip_wall "$work/old/$name/metrics.json") <(strip_wall "$work/new/$name/metrics.json") >/dev/null || bad+=(metrics.json)
  else
    bad+=("metrics.json (missing)")
  fi
  if [ ${#bad[@]} -eq 0 ]; then echo "$name: same records"; else echo "$name: DIFFERENT: ${bad[*]}"; status=1; fi
done
exit $status
