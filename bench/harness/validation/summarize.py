"""Summarises run_validation.sh's gate reports into the power / false-alarm table (Markdown)."""
import glob
import json
import os
import re
import sys

out = sys.argv[1]


def verdicts(path, kinds, metric=None):
    report = json.load(open(path))
    return [c["verdict"] for c in report["comparisons"]
            if c["kind"] in kinds and (metric is None or c["metric"] == metric)]


def pass_name(out):
    """The pass the timing trials slowed (pass.txt; older runs: pathtrace)."""
    path = os.path.join(out, "pass.txt")
    return open(path).read().strip() if os.path.exists(path) else "pathtrace"


PASS = pass_name(out)


def pass_value(path, key):
    report = json.load(open(path))
    values = [c.get(key) for c in report["comparisons"]
              if c["kind"] == "time" and c["metric"] == PASS]
    value = values[0] if values else None
    return value if isinstance(value, (int, float)) else float("inf")


def loads(out):
    """Load average (1 minute) after each timing trial, by level, from trials.log."""
    by_level = {}
    path = os.path.join(out, "trials.log")
    if os.path.exists(path):
        for line in open(path):
            m = re.match(r"time level=(\d+) trial=\d+ exit=\d+ load=([\d.]+)", line)
            if m:
                by_level.setdefault(m.group(1), []).append(float(m.group(2)))
    return by_level


def median(values):
    values = sorted(values)
    n = len(values)
    return (values[n // 2] + values[(n - 1) // 2]) / 2 if n else float("nan")


def repetitions(path):
    report = json.load(open(path))
    counts = [c["head_samples"] for c in report["comparisons"] if c["kind"] == "time"]
    return max(counts) if counts else 0


rows = []
trial_loads = loads(out)
for level in ["0", "5", "10", "20"]:
    files = sorted(glob.glob(os.path.join(out, f"time-{level}-*.json")))
    if not files:
        continue
    caught = unknown = any_regression = 0
    reps, ratios, detectable = [], [], []
    for f in files:
        v = verdicts(f, {"time"}, PASS)
        caught += "regression" in v
        unknown += "unknown" in v
        any_regression += "regression" in verdicts(f, {"time", "count", "quality", "image",
                                                         "values"})
        reps.append(repetitions(f))
        ratios.append(pass_value(f, "ratio"))
        detectable.append(pass_value(f, "detectable_slowdown"))
    n = len(files)
    load = trial_loads.get(level, [])
    load_range = f"{min(load):.1f}-{max(load):.1f}" if load else "-"
    label = "A/A (no change)" if level == "0" else f"{PASS} +{level}%"
    rate = any_regression if level == "0" else caught
    what = "false alarms" if level == "0" else "power"
    finite = [100.0 * d for d in detectable if d != float("inf")]
    reported = (f"{median(finite):.1f}% ({min(finite):.1f}-{max(finite):.1f})"
                if finite else "none")
    rows.append(f"| {label} | {n} | {rate}/{n} = {100.0 * rate / n:.0f}% {what} | "
                f"{unknown} | {sum(reps) / n:.1f} | {median(ratios):.3f} | {reported} | "
                f"{load_range} |")

for bias in ["1.00", "1.03"]:
    files = sorted(glob.glob(os.path.join(out, f"quality-{bias}-*.json")))
    if not files:
        continue
    flagged = sum("regression" in verdicts(f, {"quality", "values", "image"}) for f in files)
    n = len(files)
    label = "quality A/A (other seed)" if bias == "1.00" else "image 3% too bright"
    what = "false alarms" if bias == "1.00" else "power"
    rows.append(f"| {label} | {n} | {flagged}/{n} = {100.0 * flagged / n:.0f}% {what} | - | 1 | - | - | - |")

pass_ms = open(os.path.join(out, "pass_ms.txt")).read().strip()
print(f"Base: {pass_ms}\n")
print("| change | trials | verdict rate | unknown | repetitions per side (mean) | "
      f"median head/base ratio | detectable {PASS} slowdown reported (median, range) | "
      "load average |")
print("|---|---|---|---|---|---|---|---|")
print("\n".join(rows))
