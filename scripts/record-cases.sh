#!/bin/sh
# Keeps finished cases in the repository: every case folder under output/ given (or found below
# the folders given) that has a summary.json is copied, its case.json, summary.json and force.csv
# only, to docs/fidelity/cases/ at the same place. A new checkout starts with an empty output/;
# scripts/restore-cases.sh puts the cases back, so that `soilbin sweep|study --collect` (and
# --list) see them finished without running them again.
#
#   scripts/record-cases.sh output/fidelity-t1 [output/... ...]
set -eu
if [ $# -lt 1 ]; then echo "usage: $0 output/FOLDER [...]" >&2; exit 2; fi
for root in "$@"; do
  find "$root" -name summary.json | sort | while read -r summary; do
    dir=$(dirname "$summary")
    [ -f "$dir/case.json" ] || continue
    rel=${dir#output/}
    mkdir -p "docs/fidelity/cases/$rel"
    for f in case.json summary.json force.csv; do
      [ -f "$dir/$f" ] && cp "$dir/$f" "docs/fidelity/cases/$rel/$f"
    done
    echo "recorded $rel"
  done
done
