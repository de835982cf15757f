#!/usr/bin/env bash
# Installs the Debian 12 packages divsep needs to build, test and document (run as root).
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
packages=(g++ cmake ninja-build ccache libcgal-dev libgmp-dev libmpfr-dev libboost-dev
          libboost-program-options-dev catch2 libglpk-dev doxygen)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
