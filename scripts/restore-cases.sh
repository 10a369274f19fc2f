#!/bin/sh
# Puts the cases kept by scripts/record-cases.sh back under output/, leaving alone any case folder
# that already holds a summary.json (a case run here wins over its record).
set -eu
cd "$(dirname "$0")/.."
[ -d docs/fidelity/cases ] || exit 0
find docs/fidelity/cases -name summary.json | sort | while read -r summary; do
  dir=$(dirname "$summary")
  rel=${dir#docs/fidelity/cases/}
  if [ -f "output/$rel/summary.json" ]; then continue; fi
  mkdir -p "output/$rel"
  cp -R "$dir/." "output/$rel/"
  echo "restored $rel"
done
