#!/usr/bin/env bash
# Installs the Debian packages fastrt needs, only those that are missing. Safe to re-run.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config clang-format
  libembree-dev libtbb-dev libglm-dev nlohmann-json3-dev libpng-dev zlib1g-dev libcli11-dev
  libtinyobjloader-dev libopenexr-dev libgtest-dev
  openmpi-bin libopenmpi-dev python3
  slurmctld slurmd slurm-client munge iproute2
  gnuplot-nox
  tachyon-bin-nox tachyon-doc
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
