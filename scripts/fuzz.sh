#!/bin/sh
# Builds the libFuzzer targets with clang (ASan + UBSan) in build-fuzz/ and runs each for
# SECONDS (default 60) on a copy of its seed corpus. `scripts/fuzz.sh 0` only replays the
# seed corpora. Needs clang: scripts/install-deps.sh --fuzz. See docs/testing.md.
set -eu
cd "$(dirname "$0")/.."
seconds="${1:-60}"
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSOILBIN_FUZZ=ON \
  -DSOILBIN_SANITIZE=address,undefined -DSOILBIN_TESTS=OFF -DSOILBIN_BENCH=OFF > /dev/null
cmake --build build-fuzz -j2 --target fuzz_stl fuzz_scene fuzz_bed fuzz_plan
for target in stl scene bed plan; do
  if [ "$seconds" = 0 ]; then
    ./build-fuzz/fuzz/fuzz_$target -runs=0 "fuzz/corpus/$target"
  else
    mkdir -p "build-fuzz/corpus-$target"
    cp -n fuzz/corpus/$target/* "build-fuzz/corpus-$target/" 2>/dev/null || true
    ./build-fuzz/fuzz/fuzz_$target -max_total_time="$seconds" -max_len=8192 -timeout=10 \
      -artifact_prefix="build-fuzz/crash-$target-" "build-fuzz/corpus-$target"
  fi
done
