#!/usr/bin/env python3
"""Equal-time error of the receiver-aware roulette against constant delta, from slc_bench JSON.

Reads runs of

    slc_bench --scene S --glossy-receivers on --receiver-roulette off,on --reference \
              --deltas D1,D2,... --benchmark_format=json > S_RUN.json

(several runs of several scenes; runs of one scene are pooled) and prints two Markdown tables.

Measured: per scene, roulette and delta, the median over the runs of each run's median time (cull +
shade, plus the receiver-aware roulette's reduction and range pass) and the relative MSE of L_s against
`reference` (specular_relative_rmse squared; deterministic for fixed seeds, so equal in every run).

Equal time: a time measured on a shared machine is noisy, the error is not. Each roulette's time is
fitted as a power of delta (least squares in log-log: t = A * delta^-b); for each delta of the
receiver-aware roulette, the fitted time is matched on the constant-delta fit, which gives the delta the
constant-delta roulette runs in the same time, and its relative MSE is interpolated log-log between the
measured deltas around it. Rows whose matching delta falls outside the measured deltas are left out
(they would be extrapolations). The ratio is constant-delta relMSE over receiver-aware relMSE: above 1,
the receiver-aware roulette is better at equal time.

    scripts/equal_time.py out/room_1.json out/room_2.json out/caustic_1.json ...
"""
import json
import math
import statistics
import sys


def load(paths):
    """{scene: {(receiver_roulette, delta): ([ms per run], relative MSE)}}"""
    scenes = {}
    for path in paths:
        with open(path) as f:
            data = json.load(f)
        scene = data["context"].get("scene", path)
        for b in data["benchmarks"]:
            if b.get("aggregate_name") != "median":
                continue
            fields = dict(part.split(":", 1) for part in b["run_name"].split("/") if ":" in part)
            if "receiver-roulette" not in fields or "specular_relative_rmse" not in b:
                sys.exit(f"{path}: {b['run_name']}: run slc_bench with --glossy-receivers on "
                         "--receiver-roulette off,on --reference")
            key = (fields["receiver-roulette"] == "on", float(fields["delta"]))
            times, _ = scenes.setdefault(scene, {}).get(key, ([], 0.0))
            scenes[scene][key] = (times + [b["real_time"]], b["specular_relative_rmse"] ** 2)
    return scenes


def fit(points):
    """Least squares of log t = a + b log delta over (delta, ms): returns t(delta) and its inverse."""
    xs = [math.log(d) for d, _ in points]
    ys = [math.log(t) for _, t in points]
    mx, my = statistics.fmean(xs), statistics.fmean(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    intercept = my - slope * mx
    return (lambda d: math.exp(intercept + slope * math.log(d)),
            lambda t: math.exp((math.log(t) - intercept) / slope), slope)


def interpolate(curve, delta):
    """Log-log interpolation of relMSE over (delta, relMSE) sorted by delta; None outside."""
    for (d0, e0), (d1, e1) in zip(curve, curve[1:]):
        if d0 <= delta <= d1 and e0 > 0.0 and e1 > 0.0:
            t = (math.log(delta) - math.log(d0)) / (math.log(d1) - math.log(d0))
            return math.exp(math.log(e0) + t * (math.log(e1) - math.log(e0)))
    return None


def main(paths):
    scenes = load(paths)
    print("| scene | δ | constant δ: time (median of runs) | relMSE of L_s | receiver-aware: time | relMSE of L_s |")
    print("|---|---|---|---|---|---|")
    for scene, runs in scenes.items():
        for delta in sorted({d for _, d in runs}):
            cells = []
            for on in (False, True):
                times, mse = runs.get((on, delta), ([], float("nan")))
                cells += [f"{statistics.median(times):.1f} ms ({len(times)} runs)" if times else "", f"{mse:.4g}"]
            print(f"| {scene} | {delta:g} | " + " | ".join(cells) + " |")
    print()
    print("| scene | δ (receiver-aware) | fitted time | relMSE of L_s | constant δ in that time | its relMSE | ratio |")
    print("|---|---|---|---|---|---|---|")
    for scene, runs in scenes.items():
        constant = sorted((d, statistics.median(t)) for (on, d), (t, _) in runs.items() if not on)
        aware = sorted((d, statistics.median(t)) for (on, d), (t, _) in runs.items() if on)
        if len(constant) < 2 or len(aware) < 2:
            continue
        constantTime, constantDelta, constantSlope = fit(constant)
        awareTime, _, awareSlope = fit(aware)
        curve = sorted((d, e) for (on, d), (_, e) in runs.items() if not on)
        for delta, _ in aware:
            ms = awareTime(delta)
            matched = constantDelta(ms) if constantSlope < 0.0 else float("nan")
            expected = interpolate(curve, matched) if math.isfinite(matched) else None
            mse = runs[(True, delta)][1]
            if expected is None or mse <= 0.0:
                continue
            print(f"| {scene} | {delta:g} | {ms:.1f} ms | {mse:.4g} | {matched:.3g} | {expected:.4g} | {expected / mse:.1f}× |")
        print(f"<!-- {scene}: time ∝ δ^{constantSlope:.3f} (constant δ), δ^{awareSlope:.3f} (receiver-aware) -->")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
