#!/usr/bin/env bash
# Measures how well `glint gate` tells real changes from noise on this machine.
#   Timing: A/B gate runs of one binary against itself (A/A: no change) and with a slowdown of
#     5%, 10% and 20% of one pass injected into the head (GLINT_INJECT_WORK, a fixed number of
#     workgroups calibrated once for all trials), by default the pathtrace pass of cornell at
#     64x36; SCENE, MODE, RESOLUTION, PASS and FRAMES pick a configuration of ci.json instead
#     (SCENE=picapica MODE=hybrid RESOLUTION=320x180 PASS=lighting), CALIBRATION="12 36" the
#     two workgroup counts the calibration measures. Power = share of trials with a regression
#     verdict for that pass; false alarms = share of A/A trials with any regression verdict.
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

pass=${PASS:-pathtrace}
read -r low high <<<"${CALIBRATION:-12 36}"
echo "$pass" >"$out/pass.txt"
cat >"$out/timing.json" <<EOF
{"name": "gate-validation-timing", "scenes": ["${SCENE:-cornell}"],
 "resolutions": ["${RESOLUTION:-64x36}"], "mode": "${MODE:-pathtrace}",
 "frames": ${FRAMES:-8}, "warmup": 2, "repetitions": 6}
EOF

# One calibration for every trial, so each head process adds the same work. The spin's cost in
# the frame is a fixed part (its barrier and dispatch) plus a part per workgroup. Both are
# measured the way the trials measure: two A/B gate runs (10 repetitions a side, interleaved, so
# a drifting load cancels) with 12 and with 36 workgroups give the pathtrace pass's head/base
# ratio at each, hence the line, and each level gets the workgroups where the line crosses it.
# The table's median head/base ratio shows what the trials then measured.
calibration_ratio() { # workgroups -> the pass's head/base ratio
  local dir="$out/calibration-$1"
  rm -rf "$dir"
  "$glint" gate --base-bin "$glint" --head-bin "$glint" --spec "$out/timing.json" --out "$dir" \
    --head-env "GLINT_INJECT_WORK=$pass:$1wg" --repetitions 10 --max-repetitions 10 \
    --json "$dir.json" >"$dir.log" 2>&1
  /usr/bin/python3 -c "import json; r=json.load(open('$dir.json')); \
print([c['ratio'] for c in r['comparisons'] if c['kind']=='time' and c['metric']=='$pass'][0])"
}
ratio_low=$(calibration_ratio "$low")
ratio_high=$(calibration_ratio "$high")
groups_for() { # level -> workgroups
  /usr/bin/python3 -c "per=($ratio_high - $ratio_low) / ($high - $low); \
fixed=($ratio_low - 1) - $low * per; print(max(1, round(($1 / 100 - fixed) / per)))"
}
declare -A groups
for level in 5 10 20; do groups[$level]=$(groups_for $level); done
echo "$pass pass head/base: $ratio_low with $low workgroups, $ratio_high with $high (A/B, 10" \
  "repetitions a side); workgroups for 5/10/20%: ${groups[5]}/${groups[10]}/${groups[20]}" |
  tee "$out/pass_ms.txt"

timing_trial() { # level trial
  local level=$1 trial=$2 dir="$out/time-$1-$2"
  local env=()
  if [[ $level != 0 ]]; then
    env=(--head-env "GLINT_INJECT_WORK=$pass:${groups[$level]}wg")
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
