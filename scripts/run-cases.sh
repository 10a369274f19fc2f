#!/bin/sh
# Runs cases of sweeps and studies one after another, each on its own process, and logs when each
# starts and ends: the way the fidelity work keeps a core busy for a session (docs/fidelity.md).
#
#   scripts/run-cases.sh NAME FILE:CASE [FILE:CASE ...]
#   scripts/run-cases.sh NAME --queue QUEUE.txt
#
# With --queue, the jobs are the lines of QUEUE.txt (FILE:CASE each), taken from the top one at
# a time: the file may be edited while it runs (a line added, moved or removed), and it has no
# jobs left when all have run.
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
queue=
if [ "$1" = "--queue" ]; then
  queue=${2:-}
  if [ ! -f "$queue" ]; then echo "$0: no queue file '$queue'" >&2; exit 2; fi
fi
next_job() {  # the queue's first line, taken off it; nothing when it is empty
  job=$(sed -n '/[^[:space:]]/{p;q;}' "$queue")
  [ -n "$job" ] || return 1
  sed -i "0,/[^[:space:]]/{/[^[:space:]]/d;}" "$queue"
}
run_job() {
  file=${job%:*}; case_number=${job##*:}
  if [ ! -f "$file" ] || [ "$file" = "$job" ]; then
    echo "$0: '$job' is not FILE:CASE with an existing FILE" >&2
    echo "$(date -u +%FT%TZ) skipped '$job': not FILE:CASE with an existing FILE" >> "$log"
    return 2
  fi
  command=sweep
  if grep -Eq '^[[:space:]]*\[[[:space:]]*calibration[[:space:]]*\]' "$file"; then command=study; fi
  out=output/logs/$name-$(echo "${file%.toml}" | tr '/' '_')-$case_number.out
  echo "$(date -u +%FT%TZ) start $command $file --case $case_number ($soilbin, $threads thread(s))" >> "$log"
  nice -n "${NICE:-10}" "$soilbin" "$command" "$file" --case "$case_number" --threads "$threads" > "$out" 2>&1
  rc=$?
  echo "$(date -u +%FT%TZ) end $file case $case_number rc=$rc" >> "$log"
}
if [ -n "$queue" ]; then
  while next_job; do run_job || true; done  # (a bad line is logged and skipped)
else
  for job in "$@"; do run_job || exit 2; done  # (a bad job stops a list given on the line)
fi
