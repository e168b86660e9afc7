#!/usr/bin/env bash
# Measures how well `glint gate` tells real changes from noise on this machine.
#   Timing: A/B gate runs of one binary against itself (A/A: no change) and with a slowdown of
#     5%, 10% and 20% of the pathtrace pass injected into the head (GLINT_INJECT_WORK, a fixed
#     number of workgroups calibrated once for all trials), on
#     cornell at 64x36. Power = share of trials with a regression verdict for that pass;
#     false alarms = share of A/A trials with any regression verdict.
#   Quality: a base sweep and a head sweep of cornell at 320x180 (scored against the committed
#     reference) with different seeds, the head either unchanged or 3% too bright
#     (GLINT_INJECT_BIAS=1.03), gated with --baseline/--results on the quality metrics.
# Trials of every kind are interleaved, so a run stopped early still has balanced figures.
#   bash bench/harness/validation/run_validation.sh [trials] [out]
# Environment: GLINT (the binary; default build/release/renderer/cli/glint), KINDS ("timing",
# "quality" or both, the default), MAX_REPETITIONS (the A/B cap per side, default 12).
set -uo pipefail
cd "$(dirname "$0")/../../.."

trials=${1:-20}
out=${2:-validation-out}
glint=${GLINT:-build/release/renderer/cli/glint}
glint=$(realpath "$glint")
mkdir -p "$out"
out=$(realpath "$out")

cat >"$out/timing.json" <<'EOF'
{"name": "gate-validation-timing", "scenes": ["cornell"], "resolutions": ["64x36"],
 "mode": "pathtrace", "frames": 8, "warmup": 2, "repetitions": 6}
EOF

# One calibration for every trial, so each head process adds the same work: the pathtrace
# pass's median and the spin's workgroups for 1% of it, each the median of five renders.
median_of_five() { sort -n | sed -n 3p; }
pass_ms=$(for i in 1 2 3 4 5; do
  "$glint" render --scene cornell --mode pathtrace --width 64 --height 36 --frames 8 --warmup 2 \
    --out "$out/probe.exr" --timings "$out/probe.json" >/dev/null 2>&1
  /usr/bin/python3 -c "import json,sys; d=json.load(open('$out/probe.json')); \
print([p['median_ms'] for p in d['summary']['passes'] if p['name']=='pathtrace'][0])"
done | median_of_five)
us_per_percent=$(/usr/bin/python3 -c "print(int($pass_ms * 10))")
groups_per_percent=$(for i in 1 2 3 4 5; do
  GLINT_INJECT_WORK=pathtrace:$us_per_percent "$glint" render --scene cornell --mode pathtrace \
    --width 8 --height 8 --frames 1 --out "$out/probe.exr" 2>&1 >/dev/null |
    sed -n 's/^GLINT_INJECT_WORK: \([0-9]*\) workgroups.*/\1/p'
done | median_of_five)
echo "pathtrace pass: $pass_ms ms (median of 5 renders); 1% of it: $groups_per_percent workgroups" |
  tee "$out/pass_ms.txt"

timing_trial() { # level trial
  local level=$1 trial=$2 dir="$out/time-$1-$2"
  local env=()
  if [[ $level != 0 ]]; then
    env=(--head-env "GLINT_INJECT_WORK=pathtrace:$((groups_per_percent * level))wg")
  fi
  rm -rf "$dir"
  "$glint" gate --base-bin "$glint" --head-bin "$glint" --spec "$out/timing.json" --out "$dir" \
    "${env[@]}" --max-repetitions "${MAX_REPETITIONS:-12}" --json "$dir.json" >"$dir.log" 2>&1
  echo "time level=$level trial=$trial exit=$? load=$(cut -d' ' -f1 /proc/loadavg)"
}

cat >"$out/quality.json.in" <<'EOF'
{"name": "gate-validation-quality", "references": "REFS", "scenes": ["cornell"],
 "resolutions": ["320x180"], "mode": "pathtrace", "frames": 1, "warmup": 0, "repetitions": 1,
 "metrics": ["flip", "relmse", "welch_reject", "mean_bias"],
 "settings": {"pathtrace.spp_per_frame": 4, "seed": SEED}}
EOF

quality_trial() { # bias trial
  local bias=$1 trial=$2 dir="$out/quality-$1-$2"
  rm -rf "$dir"
  mkdir -p "$dir"
  for side in base head; do
    local seed=$((2 * trial + 100))
    [[ $side == head ]] && seed=$((seed + 1))
    sed -e "s|REFS|$PWD/baselines/references|" -e "s|SEED|$seed|" "$out/quality.json.in" \
      >"$dir/$side.json"
    local env=()
    [[ $side == head && $bias != 1.00 ]] && env=("GLINT_INJECT_BIAS=$bias")
    env "${env[@]}" "$glint" sweep --spec "$dir/$side.json" --out "$dir/$side" >"$dir/$side.log" 2>&1
  done
  # Different seeds give different configuration ids: compare them under one id.
  for side in base head; do
    mv "$dir/$side/configs/"* "$dir/$side/configs/x"
    /usr/bin/python3 -c "import json,sys; p=sys.argv[1]; d=json.load(open(p)); d['id']='x'; \
json.dump(d, open(p, 'w'))" "$dir/$side/configs/x/result.json"
  done
  "$glint" gate --baseline "$dir/base" --results "$dir/head" --json "$dir.json" >"$dir.log" 2>&1
  echo "quality bias=$bias trial=$trial exit=$?"
}

kinds=${KINDS:-timing quality}
for ((t = 1; t <= trials; ++t)); do
  if [[ $kinds == *timing* ]]; then
    for level in 0 5 10 20; do timing_trial "$level" "$t"; done
  fi
  if [[ $kinds == *quality* ]]; then
    for bias in 1.00 1.03; do quality_trial "$bias" "$t"; done
  fi
done | tee -a "$out/trials.log"

/usr/bin/python3 "$(dirname "$0")/summarize.py" "$out" | tee "$out/summary.md"
