#!/usr/bin/env python3
"""Equal-time error of the receiver-aware roulette against constant delta, from slc_bench JSON.

Reads the output of

    slc_bench --glossy-receivers on --receiver-roulette off,on --reference --deltas D1,D2,... \
              --benchmark_format=json > FILE.json

(one scene per file) and prints a Markdown table: for each delta of the receiver-aware roulette, its
median time (cull + shade, plus its reduction and range pass) and the relative MSE of L_s against the
reference (specular_relative_rmse squared), beside the relative MSE that the constant-delta roulette
reaches in the same time, interpolated log-log between the two constant-delta runs whose times bracket
it (rows outside the constant-delta runs' times are left out), and the ratio of the two.

    scripts/equal_time.py room.json caustic.json
"""
import json
import math
import sys


def points(path):
    """(receiver_roulette, delta, median ms, relative MSE of L_s) per benchmark."""
    with open(path) as f:
        data = json.load(f)
    out = []
    for b in data["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        fields = dict(part.split(":", 1) for part in b["run_name"].split("/") if ":" in part)
        if "receiver-roulette" not in fields or "specular_relative_rmse" not in b:
            sys.exit(f"{path}: {b['run_name']}: run slc_bench with --glossy-receivers on --receiver-roulette off,on --reference")
        out.append((fields["receiver-roulette"] == "on", float(fields["delta"]), b["real_time"], b["specular_relative_rmse"] ** 2))
    return data["context"].get("scene", path), out


def interpolate(constant, ms):
    """The constant-delta curve's (delta, relative MSE) at time ms, log-log between bracketing runs."""
    ordered = sorted(constant, key=lambda p: p[2])
    for lo, hi in zip(ordered, ordered[1:]):
        if lo[2] <= ms <= hi[2] and hi[2] > lo[2]:
            t = (math.log(ms) - math.log(lo[2])) / (math.log(hi[2]) - math.log(lo[2]))
            def mix(a, b):
                return math.exp(math.log(a) + t * (math.log(b) - math.log(a)))
            return mix(lo[1], hi[1]), mix(lo[3], hi[3])
    return None


def main(paths):
    print("| scene | δ (receiver-aware) | time | relMSE of L_s | constant δ at that time | its relMSE | ratio |")
    print("|---|---|---|---|---|---|---|")
    for path in paths:
        scene, runs = points(path)
        constant = [p for p in runs if not p[0]]
        for _, delta, ms, mse in sorted(p for p in runs if p[0]):
            at = interpolate(constant, ms)
            if at is None or mse <= 0.0:
                continue
            print(f"| {scene} | {delta:g} | {ms:.1f} ms | {mse:.4g} | ≈ {at[0]:.3g} | {at[1]:.4g} | {at[1] / mse:.1f}× |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
