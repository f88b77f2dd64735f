#!/usr/bin/env bash
# Installs everything aerial_lift needs on a fresh Debian 12 machine: the build toolchain (and clang
# with libFuzzer for the fuzz targets), the libraries (all Debian packages), COLMAP (structure from
# motion for `reconstruct`), the tools the test suite checks our files with (Draco, GDAL, PROJ,
# exiftool, PostGIS, Chromium), three.js for the web viewer (npm, exporters/viewer) and the npm
# packages of tests/js. Run as root; as another user it calls sudo.
set -euo pipefail
cd "$(dirname "$0")/.."

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends \
  build-essential cmake ninja-build pkg-config git ca-certificates clang libclang-rt-14-dev \
  libpcl-dev libcgal-dev libgeographiclib-dev libopenmesh-dev libdraco-dev libeigen3-dev \
  libopencv-dev libtbb-dev libgdal-dev nlohmann-json3-dev libcli11-dev libembree-dev \
  libnanoflann-dev libgtest-dev libgmock-dev libpq-dev libexiv2-dev libopenmpi-dev openmpi-bin \
  libtinygltf-dev libcpp-httplib-dev \
  colmap draco gdal-bin python3-gdal proj-bin libimage-exiftool-perl postgresql-15-postgis-3 postgresql-15-pointcloud chromium \
  fonts-dejavu-core
# Node.js for the independent JavaScript readers (the machine's own Node.js if it has one).
if ! command -v npm >/dev/null 2>&1; then
  $SUDO apt-get install -y --no-install-recommends nodejs npm
fi

# three.js for the web viewer (built into the executable) and the tests' JavaScript readers.
npm ci --prefix exporters/viewer --no-audit --no-fund
npm ci --prefix tests/js --no-audit --no-fund
