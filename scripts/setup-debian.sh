#!/usr/bin/env bash
# Install the Debian packages the harness needs, only those that are missing.
# OpenFOAM v1912 (binaries, libraries, etc tree), the compiler and flex for wmake,
# OpenMPI headers for parallel builds, the EGL/GL libraries for off-screen figures, and
# Chromium, in which the tests open the report (tests/test_browser.py).
set -euo pipefail

packages=(openfoam g++ make flex libopenmpi-dev openmpi-bin libegl1 libgl1-mesa-dri
          libglx-mesa0 dpkg-dev python3-venv chromium)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

if [ "$(id -u)" -ne 0 ]; then
  sudo=sudo
else
  sudo=
fi
echo "setup: installing Debian packages: ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
