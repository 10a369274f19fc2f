#!/bin/sh
# Debian 12 packages soilbin builds and tests with (run as root). `--fuzz` adds clang and its
# libFuzzer runtime, which only scripts/fuzz.sh needs (docs/testing.md).
set -eu
export DEBIAN_FRONTEND=noninteractive
extra=""
case "${1:-}" in
  "") ;;
  --fuzz) extra="clang libomp-dev libclang-rt-14-dev" ;;
  *) echo "usage: $0 [--fuzz]" >&2; exit 2 ;;
esac
apt-get update -qq
# shellcheck disable=SC2086 # $extra is a list of package names
apt-get install -y -qq --no-install-recommends \
  build-essential cmake pkg-config \
  libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev \
  libosmesa6-dev libpng-dev libcairo2-dev fonts-dejavu-core \
  libtoml11-dev libcli11-dev nlohmann-json3-dev \
  libgtest-dev libgmock-dev $extra
