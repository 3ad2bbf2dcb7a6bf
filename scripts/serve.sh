#!/usr/bin/env bash
# Sets up graincal (Debian packages, an optimised build, the web page) and starts the service
# with its embedded SQLite store. Arguments go to `graincal serve` (e.g. --port 9000).
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/install-dependencies.sh
if [[ -f web/package.json ]]; then
  (cd web && { [[ -d node_modules ]] || npm ci --no-audit --no-fund; } && npm run build --silent)
fi
cmake -S . -B build-release -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build-release --target graincal -j"$(nproc)"
exec ./build-release/app/graincal serve "$@"
