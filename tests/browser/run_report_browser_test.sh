#!/usr/bin/env bash
# The report's browser test (CTest report_browser, label gpu):
#   run_report_browser_test.sh GLINT ARTIFACTS
# renders a small head and base results folder (make_fixture.js), records both into a SQLite
# history when `glint record` exists, writes the report and checks it in headless Chromium
# (report_browser_test.js). Leaves ARTIFACTS/report/ (the report) and ARTIFACTS/report.png.
set -euo pipefail
glint=$1
artifacts=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$artifacts"
mkdir -p "$artifacts"
node "$here/make_fixture.js" --glint "$glint" --out "$artifacts/results"
db_args=()
if "$glint" record --help >/dev/null 2>&1; then
  "$glint" record "$artifacts/results/base" --db "$artifacts/history.sqlite" >/dev/null
  "$glint" record "$artifacts/results/head" --db "$artifacts/history.sqlite" >/dev/null
  db_args=(--db "$artifacts/history.sqlite")
else
  echo "glint record not available: the report is checked without history"
fi
index=$("$glint" report --results "$artifacts/results/head" --base-results "$artifacts/results/base" \
  "${db_args[@]}" --out "$artifacts/report")
echo "report: $index"
node "$here/report_browser_test.js" --report "$artifacts/report" --artifacts "$artifacts"
