#!/bin/sh
# soilbin against LIGGGHTS on the same scene (bench/peer/peer.toml: the paper's bin of 20 mm
# spheres, unbonded, T1 carved in at mid-bin and moving at 0.8 m/s, Hooke contact with the
# stiffness set directly, friction 0.5, the same dt), at 1 and 2 threads / MPI ranks, in turn
# A B A B. Prints particle-steps/s of each, the ratios, and both codes' mean draft.
# Run from anywhere as root (installs Debian's liggghts and openmpi when missing):
#
#   bench/peer/run.sh [WARMUP_STEPS] [TIMED_STEPS] [ROUNDS]     (default 500 1000 2)
#
# PEER_THREADS="1" runs only the given thread counts. Both read one bed: bench_peer writes it
# with soilbin's own export (`soilbin bed --export`'s LIGGGHTS data file) from the state
# soilbin starts from. The draft is the mean of -Fx over the timed steps (every 10th), with the
# sd of those samples.
#
# PEER_BASELINE=/path/to/another/bench_peer runs that binary too in every round (code
# "baseline" in the table): an A/B of two soilbin builds in the same minutes as LIGGGHTS.
#
# Needs build/ (cmake -S . -B build && cmake --build build -j2). The peer bed is built and
# cached by soilbin on the first call (a few minutes).
set -eu
cd "$(dirname "$0")/../.."
warmup="${1:-500}"
steps="${2:-1000}"
rounds="${3:-2}"
scene="${PEER_SCENE:-bench/peer/peer.toml}"
if ! command -v liggghts > /dev/null || ! command -v mpirun > /dev/null; then
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends liggghts openmpi-bin
fi
work=output/peer
mkdir -p "$work"
./build/bench/bench_peer export "$scene" "$work"
results="$work/results.jsonl"
: > "$results"

liggghts_once() {  # ranks
  log="$work/liggghts-$1.log"
  (cd "$work" && mpirun --allow-run-as-root --oversubscribe -np "$1" liggghts -in in.peer \
      -var warmup "$warmup" -var steps "$steps" -echo none -log none > "$(basename "$log")" 2>&1) || {
    echo "LIGGGHTS failed; see $log" >&2; tail -20 "$log" >&2; exit 1; }
  # The second run's loop time, and the mean and sd of -f_tool[1] over its thermo lines.
  awk -v ranks="$1" -v steps="$steps" '
    /^ *Step/ { run++; next }
    /^Loop time of/ { loop[run] = $4; atoms = $(NF-1) ; next }
    # (its first line is the state before the first timed step: which soilbin does not sample: left out)
    run == 2 && $1 ~ /^[0-9]+$/ && NF >= 5 { if (seen++) { sum += -$3; squares += $3 * $3; n++; block += -$3
                                                            if (n % 100 == 0) { blocks = blocks sep block / 100; sep = ","; block = 0 } }
                                              atoms_now = $2 }
    END { mean = (n ? sum / n : 0); sd = (n ? sqrt(squares / n - mean * mean) : 0)
          printf "{\"code\":\"liggghts\",\"threads\":%d,\"particles\":%d,\"steps\":%d,\"seconds\":%.6g,\"particle_steps_per_s\":%.6g,\"draft_mean\":%.6g,\"draft_sd\":%.6g,\"draft_blocks\":[%s]}\n",
                 ranks, atoms_now, steps, loop[2], atoms_now * steps / loop[2], mean, sd, blocks }' "$log"
}

for round in $(seq "$rounds"); do
  for t in ${PEER_THREADS:-1 2}; do
    ./build/bench/bench_peer run "$scene" --warmup "$warmup" --steps "$steps" --threads "$t" > "$work/row.json"
    cat "$work/row.json" | tee -a "$results"
    if [ -n "${PEER_BASELINE:-}" ]; then
      "$PEER_BASELINE" run "$scene" --warmup "$warmup" --steps "$steps" --threads "$t" |
        sed 's/"code":"soilbin"/"code":"baseline"/' > "$work/row.json"
      cat "$work/row.json" | tee -a "$results"
    fi
    liggghts_once "$t" > "$work/row.json"
    cat "$work/row.json" | tee -a "$results"
  done
done

python3 - "$results" <<'PY'
import json, sys, statistics
rows = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
print("\n%-8s %-8s %14s %14s %12s %16s" % ("code", "threads", "M p-steps/s", "(each round)", "draft (N)", "sd in window (N)"))
best, draft = {}, {}
for code in ("soilbin", "baseline", "liggghts"):
    for t in (1, 2):
        rs = [r for r in rows if r["code"] == code and r["threads"] == t]
        if not rs: continue
        rates = [r["particle_steps_per_s"] / 1e6 for r in rs]
        best[(code, t)] = statistics.median(rates)
        draft[(code, t)] = statistics.mean(r["draft_mean"] for r in rs)
        print("%-8s %-8d %14.2f %14s %12.1f %16.1f" % (code, t, best[(code, t)], " ".join("%.2f" % x for x in rates),
                                                     draft[(code, t)], statistics.mean(r.get("draft_sd", 0) for r in rs)))
def blocks(code, t):
    return [r.get("draft_blocks", []) for r in rows if r["code"] == code and r["threads"] == t][:1] or [[]]
for t in (1, 2):
    a, b = blocks("soilbin", t)[0], blocks("liggghts", t)[0]
    if a and len(a) == len(b) and len(a) > 1:
        d = [x - y for x, y in zip(a, b)]
        print("draft per 1000 steps at %d: soilbin %s, LIGGGHTS %s; difference %.1f +- %.1f N (mean, se over %d blocks)" % (
            t, " ".join("%.0f" % x for x in a), " ".join("%.0f" % x for x in b), statistics.mean(d),
            statistics.stdev(d) / len(d) ** 0.5, len(d)))
for t in (1, 2):
    if ("soilbin", t) in best and ("liggghts", t) in best:
        print("soilbin / LIGGGHTS at %d thread(s) / rank(s): speed %.2f, draft %+.1f %%" % (
            t, best[("soilbin", t)] / best[("liggghts", t)], 100 * (draft[("soilbin", t)] / draft[("liggghts", t)] - 1)))
    if ("baseline", t) in best and ("liggghts", t) in best:
        print("baseline / LIGGGHTS at %d: %.2f; soilbin / baseline %.3f" % (
            t, best[("baseline", t)] / best[("liggghts", t)], best[("soilbin", t)] / best[("baseline", t)]))
PY
