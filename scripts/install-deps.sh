#!/usr/bin/env bash
# Installs froude's build dependencies from Debian packages (Debian 12), only those missing.
# Run as root (or with sudo available). Nothing is downloaded from anywhere else.
set -euo pipefail
packages=(g++ cmake make libtomlplusplus-dev libfmt-dev libcli11-dev libgtest-dev libbenchmark-dev python3 python3-matplotlib)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all build dependencies present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
