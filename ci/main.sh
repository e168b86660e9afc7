#!/usr/bin/env bash
# The main job from a fresh machine: installs packages, builds glint, runs the default sweep
# (scenes/sweeps/ci.json: the hybrid frame on every built-in scene, its shadow/AO variants and the
# GPU path tracer) on the default device (lavapipe here), scores every image against the
# committed Embree references, records the run in a SQLite history, gates it against the
# committed baseline of this driver when there is one (timings only against one of this run's
# own device class), and writes the report. Output goes
# to out/ (or the directory given as the first argument); the last line is the report's
# index.html.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
spec=scenes/sweeps/ci.json

bash ci/setup.sh
cmake --preset release
cmake --build --preset release --target glint
mkdir -p "$out"
glint=build/release/renderer/cli/glint
"$glint" devices
# A rerun continues the same commit's results; results of another build are kept aside.
results="$out/results-$(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
"$glint" sweep --spec "$spec" --out "$results" --resume --reference-cache "$out/reference-cache"
"$glint" record "$results" --db "$out/history.sqlite"
baseline=()
# A committed baseline of this run's driver (baselines/<class>/ci.json): the gate compares
# timings only when it is of this run's own device class (the CPU model and threads on
# lavapipe), and counts, images and quality with any class of the driver.
driver=$(sed -n 's/.*"driver_class": *"\([^"]*\)".*/\1/p' "$results/run.json" | head -n 1)
if [[ -n $driver ]] && grep -qs "\"driver_class\": \"$driver\"" baselines/*/ci.json; then
  # Exit 1 is a regression: reported, not a failure of the job.
  "$glint" gate --baseline baselines --results "$results" --json "$results/gate.json" ||
    [[ $? -eq 1 ]]
  baseline=(--baseline baselines)
fi
"$glint" report --results "$results" "${baseline[@]}" --db "$out/history.sqlite" \
  --out "$out/report"
