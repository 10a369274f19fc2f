#!/bin/sh
# Debian 12 packages soilbin builds and tests with (run as root); clang and libomp-dev
# only for the fuzz targets (docs/testing.md).
set -eu
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends \
  build-essential cmake pkg-config \
  libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev \
  libosmesa6-dev libpng-dev libcairo2-dev fonts-dejavu-core \
  libtoml11-dev libcli11-dev nlohmann-json3-dev \
  libgtest-dev libgmock-dev \
  clang libomp-dev libclang-rt-14-dev
