#!/bin/bash
# Submits a soilbin study or sweep to SLURM as dependent stages of scripts/slurm/study.sbatch:
#   a sweep:  every case as one array, then --collect;
#   a study:  the calibration's sweep as one array; its refinement steps one after another
#             (each needs the ones before); the chosen value's other seeds and every point as
#             one array; then --collect.
# Usage: scripts/slurm/submit.sh study|sweep FILE [soilbin options, e.g. --out DIR]
# Extra sbatch options go in SBATCH_OPTIONS (e.g. "--partition=short --account=soil").
set -euo pipefail
if [[ $# -lt 2 || ( $1 != study && $1 != sweep ) ]]; then
  echo "usage: submit.sh study|sweep FILE [soilbin options, e.g. --out DIR]" >&2
  exit 2
fi
command=$1
file=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
soilbin=${SOILBIN:-soilbin}
listing=$("$soilbin" "$command" "$file" --list "$@")
# shellcheck disable=SC2086
submit() { sbatch --parsable ${SBATCH_OPTIONS:-} "$@" "$here/study.sbatch" "$command" "$file" "${args[@]}"; }
args=("$@")
if [[ $command == sweep ]]; then
  last=$(grep -Ec '^ *[0-9]+  ' <<<"$listing")
  [[ $last -gt 0 ]] || { echo "submit.sh: no cases in $file" >&2; exit 1; }
  cases=$(submit --array=0-$((last - 1)))
  collect=$(submit --dependency=afterok:"$cases")
  echo "sweep $file: cases job $cases (0..$((last - 1))), collect job $collect"
  exit 0
fi
# The study's first line: "... N cases (sweep A..B, refinement C..D, the chosen value on the
# other seeds E..F, points G..H)"; refinement, chosen and points may be absent.
head=$(head -1 <<<"$listing")
range() { sed -n "s/.*$1 \([0-9]*\)\.\.\([0-9]*\).*/\1 \2/p" <<<"$head"; }
read -r sweep_from sweep_to <<<"$(range sweep)"
[[ -n ${sweep_from:-} ]] || { echo "submit.sh: cannot read the cases of $file from: $head" >&2; exit 1; }
after=$(submit --array="$sweep_from-$sweep_to")
echo "study $file: calibration sweep job $after ($sweep_from..$sweep_to)"
read -r refine_from refine_to <<<"$(range refinement)"
if [[ -n ${refine_from:-} ]]; then
  for ((k = refine_from; k <= refine_to; k++)); do
    after=$(submit --array="$k" --dependency=afterok:"$after")
    echo "  refinement step (case $k) job $after"
  done
fi
later_from=$(sed -n 's/.*other seeds \([0-9]*\)\.\..*/\1/p' <<<"$head")
[[ -n $later_from ]] || later_from=$(sed -n 's/.*points \([0-9]*\)\.\..*/\1/p' <<<"$head")
later_to=$(sed -n 's/.* \([0-9]*\) cases.*/\1/p' <<<"$head")
if [[ -n $later_from ]]; then
  after=$(submit --array="$later_from-$((later_to - 1))" --dependency=afterok:"$after")
  echo "  the chosen value's other seeds and the points ($later_from..$((later_to - 1))) job $after"
fi
collect=$(submit --dependency=afterok:"$after")
echo "  collect job $collect"
