#!/bin/bash
#SBATCH --job-name=soilbin
#SBATCH --cpus-per-task=2
#SBATCH --mem=2G
#SBATCH --time=04:00:00
#SBATCH --output=soilbin-%A_%a.out
# One case of a soilbin study or sweep per array task (SLURM_ARRAY_TASK_ID is the case's
# index, as `soilbin study FILE --list` numbers them); run without an array index, it collects
# the finished cases into the tables (--collect). scripts/slurm/submit.sh submits the stages in
# the order the cases need (docs/cluster.md). By hand:
#   sbatch --array=0-2 scripts/slurm/study.sbatch study scenes/paper/study.toml --out /shared/run
#   sbatch --dependency=afterok:JOB scripts/slurm/study.sbatch study scenes/paper/study.toml --out /shared/run
# The environment variable SOILBIN names the executable (default: soilbin on the PATH).
set -euo pipefail
if [[ $# -lt 2 || ( $1 != study && $1 != sweep && $1 != calibrate ) ]]; then
  echo "usage: study.sbatch study|sweep|calibrate FILE [soilbin options, e.g. --out DIR]" >&2
  exit 2
fi
command=$1
file=$2
shift 2
soilbin=${SOILBIN:-soilbin}
threads=${SLURM_CPUS_PER_TASK:-1}
if [[ -n "${SLURM_ARRAY_TASK_ID:-}" ]]; then
  exec "$soilbin" "$command" "$file" --case "$SLURM_ARRAY_TASK_ID" --threads "$threads" --quiet "$@"
else
  exec "$soilbin" "$command" "$file" --collect "$@"
fi
