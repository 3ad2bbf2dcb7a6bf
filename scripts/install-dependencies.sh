#!/usr/bin/env bash
# Installs what graincal needs from Debian's packages, skipping what is already there.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libnlopt-cxx-dev libcpp-httplib-dev nlohmann-json3-dev libsqlite3-dev
  libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev sqlite3 libboost-dev
  libopenmpi-dev openmpi-bin
)
# The web page is built with npm; a machine that has Node.js from elsewhere keeps it.
if [[ "${GRAINCAL_WITH_WEB:-1}" == 1 ]] && ! command -v npm > /dev/null; then
  packages+=(nodejs npm)
fi
# The page's end-to-end test drives Debian's Chromium (no browser download is possible here).
if [[ "${GRAINCAL_WITH_WEB:-1}" == 1 ]]; then
  packages+=(chromium)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  sudo=""
  [[ $(id -u) -ne 0 ]] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
