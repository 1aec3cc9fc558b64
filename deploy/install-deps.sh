#!/usr/bin/env bash
# Installs every Debian package that building and testing scanforge needs; with --bench also the
# peers the benchmarks compare against (PCL's command-line tools, SAGA GIS).
# Idempotent: when everything is present it only runs dpkg queries and exits.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config clang clang-format
  libgrpc++-dev libgrpc-dev protobuf-compiler protobuf-compiler-grpc libprotobuf-dev
  libabsl-dev libeigen3-dev librocksdb-dev libspdlog-dev libfmt-dev libzstd-dev libssl-dev
  zlib1g-dev libgtest-dev libgmock-dev libbenchmark-dev
  openssl libexpat1-dev libpcl-dev libopencv-dev libembree-dev libclang-rt-14-dev
  libqhull-dev libassimp-dev
  libdxflib-dev python3-ezdxf
  libcpp-httplib-dev libpng-dev chromium
  docker-compose python3-grpcio python3-yaml
)
# Node runs the independent E57 check (web-e57). A machine that already has node and npm (from
# any source) keeps them: Debian's packages conflict with other installs.
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)
# FCL and OctoMap: the collision benchmark's peers (bench/collision, not built without them).
if [[ "${1:-}" == --bench ]]; then packages+=(pcl-tools saga libfcl-dev liboctomap-dev); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
