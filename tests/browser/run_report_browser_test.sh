#!/usr/bin/env bash
# The report's browser test (CTest report_browser, label gpu):
#   run_report_browser_test.sh GLINT ARTIFACTS
# sweeps a tiny spec (report_sweep.json: cornell, 64x36, the hybrid frame and the path tracer at
# three sample counts, scored against a 64x36 Embree reference rendered here) twice, as base and
# head; records both into a SQLite history; gates head against base (gate.json); writes the
# report and checks it in headless Chromium (report_browser_test.js). Leaves ARTIFACTS/report/ and ARTIFACTS/report.png.
set -euo pipefail
glint=$1
artifacts=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$artifacts"
mkdir -p "$artifacts"
cd "$artifacts"
cp "$here/report_sweep.json" spec.json
mkdir -p refs
"$glint" reference --scene cornell --width 64 --height 36 --spp 256 --store refs >/dev/null
for side in base head; do
  "$glint" sweep --spec spec.json --out "$side" >/dev/null
  "$glint" record "$side" --db history.sqlite >/dev/null
done
# The gate's verdicts go into the head folder, where the report shows them. Same binary on both
# sides, so it should pass; a noisy verdict (exit 1) is still a valid gate.json for the report.
status=0
"$glint" gate --baseline base --results head --json head/gate.json >/dev/null || status=$?
if [[ $status -gt 1 || ! -f head/gate.json ]]; then
  echo "glint gate failed (exit $status)" >&2
  exit 1
fi
index=$("$glint" report --results head --base-results base --db history.sqlite --out report)
echo "report: $index"
node "$here/report_browser_test.js" --report "$artifacts/report" --artifacts "$artifacts" \
  --expect-history --expect-gate
