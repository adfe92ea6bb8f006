#!/usr/bin/env bash
# Installs what vboxc needs on a Debian 12 machine (idempotent: only missing packages).
# docs/dependencies.md says why each package is here.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  llvm-19-dev llvm-19-tools libzstd-dev clang-19 libclang-rt-19-dev lld-19
  libeigen3-dev libcli11-dev nlohmann-json3-dev libxxhash-dev zlib1g-dev
  libgtest-dev libbenchmark-dev
  libcairo2-dev
  libjpeg62-turbo-dev libgif-dev
  python3-vtk9
  lammps
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
