#!/usr/bin/env bash
# The main job from a fresh machine: installs packages, builds glint, runs the default sweep
# (scenes/sweeps/ci.json: the hybrid frame on every built-in scene, its shadow/AO variants and the
# GPU path tracer) on the default device (lavapipe here), scores every image against the
# committed Embree references, records the run in a SQLite history, gates it against the
# committed baseline of this device class when there is one, and writes the report. Output goes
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
"$glint" sweep --spec "$spec" --out "$results" --resume
"$glint" record "$results" --db "$out/history.sqlite"
baseline=()
# The baseline of this run's device class, if one is committed (baselines/<class>/ci.json).
class=$(sed -n 's/.*"device_class": *"\([^"]*\)".*/\1/p' "$results/run.json" | head -n 1)
if [[ -n $class && -f baselines/$class/ci.json ]]; then
  # Exit 1 is a regression: reported, not a failure of the job.
  "$glint" gate --baseline baselines --results "$results" --json "$results/gate.json" ||
    [[ $? -eq 1 ]]
  baseline=(--baseline baselines)
fi
"$glint" report --results "$results" "${baseline[@]}" --db "$out/history.sqlite" \
  --out "$out/report"
