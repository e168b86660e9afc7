#!/usr/bin/env bash
# Installs every Debian 12 package glint needs to build, test and run. Idempotent; run as root.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git clang clang-format libclang-rt-14-dev
  libvulkan-dev vulkan-tools mesa-vulkan-drivers vulkan-validationlayers
  glslang-tools spirv-tools
  libembree-dev libtbb-dev
  libopenimageio-dev openimageio-tools
  libbenchmark-dev libbenchmark-tools libgtest-dev libgmock-dev
  libglm-dev libtinygltf-dev nlohmann-json3-dev libcli11-dev libsqlite3-dev
  assimp-testmodels
  # glint report: Chart.js (copied into each report with its licence); its browser test
  libjs-chart.js chromium nodejs
  # Google Benchmark's compare.py (libbenchmark-tools) runs its U test with SciPy
  python3-scipy
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  if [[ $(id -u) -ne 0 ]]; then
    echo "ci/setup.sh: missing packages (${missing[*]}); run as root to install them" >&2
    exit 2
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
