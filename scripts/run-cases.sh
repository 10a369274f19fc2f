#!/bin/sh
# Runs cases of sweeps and studies one after another, each on its own process, and logs when each
# starts and ends: the way the fidelity work keeps a core busy for a session (docs/fidelity.md).
#
#   scripts/run-cases.sh NAME FILE:CASE [FILE:CASE ...]
#
# FILE is a sweep (`soilbin sweep`) or a study (`soilbin study`, when its file has a
# [calibration] table), relative to the repository. Environment: SOILBIN (the binary, default
# build/app/soilbin), THREADS (per case, default 1), NICE (default 10). The log is
# output/logs/NAME.log, each case's output output/logs/NAME-<file's path>-CASE.out. A case that
# stops (killed, or the session ends) resumes from its checkpoint when run again.
set -u
cd "$(dirname "$0")/.."
if [ $# -lt 2 ]; then
  echo "usage: $0 NAME FILE:CASE [FILE:CASE ...]" >&2
  exit 2
fi
name=$1; shift
soilbin=${SOILBIN:-build/app/soilbin}
threads=${THREADS:-1}
mkdir -p output/logs
log=output/logs/$name.log
for job in "$@"; do
  file=${job%:*}; case_number=${job##*:}
  if [ ! -f "$file" ] || [ "$file" = "$job" ]; then
    echo "$0: '$job' is not FILE:CASE with an existing FILE" >&2
    exit 2
  fi
  command=sweep
  if grep -Eq '^[[:space:]]*\[[[:space:]]*calibration[[:space:]]*\]' "$file"; then command=study; fi
  out=output/logs/$name-$(echo "${file%.toml}" | tr '/' '_')-$case_number.out
  echo "$(date -u +%FT%TZ) start $command $file --case $case_number ($soilbin, $threads thread(s))" >> "$log"
  nice -n "${NICE:-10}" "$soilbin" "$command" "$file" --case "$case_number" --threads "$threads" > "$out" 2>&1
  rc=$?
  echo "$(date -u +%FT%TZ) end $file case $case_number rc=$rc" >> "$log"
done
