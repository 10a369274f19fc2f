#!/bin/sh
# Keeps finished cases in the repository: every case folder under output/ given (or found below
# the folders given) that has a summary.json is copied, its case.json, summary.json, force.csv
# and soilbin's mark on the folder only, to docs/fidelity/cases/ at the same place. A new checkout
# starts with an empty output/; scripts/restore-cases.sh puts the cases back, so that
# `soilbin sweep|study --list` shows them finished and `--collect` tables them.
#
#   scripts/record-cases.sh output/FOLDER [output/FOLDER ...]   (relative to the repository)
set -eu
cd "$(dirname "$0")/.."
if [ $# -lt 1 ]; then echo "usage: $0 output/FOLDER [...]" >&2; exit 2; fi
for root in "$@"; do
  root=${root#./}; root=${root%/}
  case "$root" in
    output/*) ;;
    *) echo "$0: '$root' is not a folder under output/" >&2; exit 2 ;;
  esac
  if [ ! -d "$root" ]; then echo "$0: no folder '$root'" >&2; exit 2; fi
  find "$root" -name summary.json | sort | while read -r summary; do
    dir=$(dirname "$summary")
    [ -f "$dir/case.json" ] || continue
    rel=${dir#output/}
    mkdir -p "docs/fidelity/cases/$rel"
    for f in case.json summary.json force.csv .soilbin-output; do
      if [ -f "$dir/$f" ]; then cp "$dir/$f" "docs/fidelity/cases/$rel/$f"; fi
    done
    echo "recorded $rel"
  done
done
