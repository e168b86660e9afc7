# An example CI workflow (GitHub Actions syntax) around the harness: the CI sweep split over a
# shard matrix, merged, gated against the stored baseline and recorded in the history; and the
# A/B perf gate of a pull request. Runners are Debian 12 machines like the development ones
# (lavapipe); baselines are per device class, so GPU runners compare only with their own.
name: perf

on:
  pull_request:
  push:
    branches: [main]

jobs:
  sweep:
    runs-on: [self-hosted, debian-12]
    strategy:
      fail-fast: false
      matrix:
        shard: [1, 2, 3, 4]
    steps:
      - uses: actions/checkout@v4
      - run: bash ci/setup.sh
      - run: cmake --preset release && cmake --build --preset release --target glint
      - run: >
          build/release/renderer/cli/glint sweep --spec scenes/sweeps/ci.json
          --out results-${{ matrix.shard }} --shard ${{ matrix.shard }}/4
      - uses: actions/upload-artifact@v4
        with:
          name: results-${{ matrix.shard }}
          path: results-${{ matrix.shard }}

  merge-and-gate:
    needs: sweep
    runs-on: [self-hosted, debian-12]
    steps:
      - uses: actions/checkout@v4
      - run: bash ci/setup.sh
      - run: cmake --preset release && cmake --build --preset release --target glint
      - uses: actions/download-artifact@v4
        with:
          pattern: results-*
      - run: build/release/renderer/cli/glint merge --out results results-1 results-2 results-3 results-4
      - name: gate against the stored baseline
        run: >
          build/release/renderer/cli/glint gate --baseline baselines --results results
          --json gate.json --junit gate.xml --markdown gate.md
      - name: record the run (main only)
        if: github.ref == 'refs/heads/main'
        run: build/release/renderer/cli/glint record results --db history.sqlite
      - name: report
        if: always()
        run: build/release/renderer/cli/glint report --results results --baseline baselines --out report || true
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: perf-report
          path: |
            gate.json
            gate.xml
            gate.md
            report
      - uses: mikepenz/action-junit-report@v4
        if: always()
        with:
          report_paths: gate.xml

  ab-gate:
    if: github.event_name == 'pull_request'
    runs-on: [self-hosted, debian-12]
    steps:
      - uses: actions/checkout@v4
        with:
          fetch-depth: 0
      - run: bash ci/perf-gate.sh --base origin/${{ github.base_ref }} --head HEAD --out perf-gate
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: perf-gate
          path: perf-gate
