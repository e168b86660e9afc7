#!/usr/bin/env bash
# The perf-gate job: builds the base and the head commit in separate build folders (git
# worktrees, so the working tree is untouched), runs the interleaved A/B gate over a sweep spec
# on this machine and leaves the reports in the output folder. Exit 0 pass (or too noisy to
# tell), 1 regression, 2 error.
#   bash ci/perf-gate.sh [--base REV] [--head REV] [--spec scenes/sweeps/ci.json] [--out perf-gate]
# Base defaults to the merge base with origin/main (else HEAD~1), head to HEAD.
set -euo pipefail
cd "$(dirname "$0")/.."

base=
head=HEAD
spec=scenes/sweeps/ci.json
out=perf-gate
extra=()
while (($#)); do
  case "$1" in
    --base) base=$2; shift 2 ;;
    --head) head=$2; shift 2 ;;
    --spec) spec=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    *) echo "ci/perf-gate.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
if [[ -z $base ]]; then
  base=$(git merge-base origin/main "$head" 2>/dev/null || git rev-parse "$head~1")
fi

bash ci/setup.sh
root=$(pwd)
work="$root/build/perf-gate"
mkdir -p "$work"

build() { # name revision -> path of its glint
  local name=$1 revision=$2 tree="$work/$1-src"
  if [[ ! -d $tree ]]; then
    git worktree add --detach "$tree" "$revision" >&2
  else
    git -C "$tree" checkout --detach -q "$revision"
  fi
  cmake -S "$tree" -B "$work/$name" -G Ninja -DCMAKE_BUILD_TYPE=Release >&2
  cmake --build "$work/$name" --target glint >&2
  echo "$work/$name/renderer/cli/glint"
}

base_glint=$(build base "$base")
head_glint=$(build head "$head")
rm -rf "$out"
mkdir -p "$out"
status=0
"$head_glint" gate --base-bin "$base_glint" --head-bin "$head_glint" --spec "$spec" \
  --out "$out/ab" --json "$out/gate.json" --junit "$out/gate.xml" --markdown "$out/gate.md" \
  "${extra[@]}" || status=$?
echo "perf gate: base $(git rev-parse --short "$base"), head $(git rev-parse --short "$head"): exit $status"
exit $status
