#!/usr/bin/env bash
# Takes the README's screenshots of every page (docs/screenshots/*.png): the browser test run
# against a fresh store on its small configuration, saving a picture of each page as it goes.
# Needs what scripts/test.sh builds: build/app/graincal and web/dist.
set -euo pipefail
cd "$(dirname "$0")/.."
(cd web && npm run build --silent)
GRAINCAL_BIN="${GRAINCAL_BIN:-build/app/graincal}" GRAINCAL_E2E_SCREENSHOTS=docs/screenshots \
  node --test tests/web/page.e2e.test.mjs
