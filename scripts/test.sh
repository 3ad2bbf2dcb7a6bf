#!/usr/bin/env bash
# Sets up graincal and runs every test: the C++ suites (engine physics, laboratory, interpretation,
# store, service) built optimised with debug info, then the web page's unit tests and its
# end-to-end test in a headless Chromium against `graincal serve`.
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/install-dependencies.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)"
if [[ -f web/package.json ]]; then
  # The page: unit tests, the build that graincal serves, then a browser against the real server.
  # node_modules is installed again whenever package-lock.json is newer than the last install.
  (cd web && { [[ node_modules/.package-lock.json -nt package-lock.json ]] || npm ci --no-audit --no-fund; } &&
    npm test --silent && npm run build --silent)
  GRAINCAL_BIN=build/app/graincal node --test tests/web/page.e2e.test.mjs
fi
