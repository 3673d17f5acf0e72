#!/usr/bin/env python3
"""The benchmark suite's sweeps, defined once: `run` for scripts/bench.sh, `check` for CTest.

    scripts/bench.py run --bench BUILD/samples/slc_bench --out DIR [--quick] [--commit C]
    scripts/bench.py check --bench BUILD/samples/slc_bench --out DIR

run: each sweep of the chosen set is one `slc_bench --sweep` process (configurations interleaved within
it), writing DIR/data/<tag>.jsonl; their rows are joined into DIR/data/results.jsonl, which
scripts/bench_report.py reads; then the temporal study (`slc_bench --temporal`) into DIR/data/temporal.jsonl
and the visibility curve (`slc_bench --visibility-curve`) into DIR/data/visibility.jsonl, which the report
reads from beside results.jsonl.

check: the quick set at its smallest (one timed frame, a small converged image), the temporal study and the
visibility curve at their smallest, then the results file's schema (and the targets each row's --errors gave it), the property
that error falls as delta falls, the bias check, and a report without FLIP (scripts/bench_report.py
--no-flip). Exit status 1 with the reason on a
failure.
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys

from bench_report import save as write_rows  # the results file, written whole or not at all

HERE = os.path.dirname(os.path.abspath(__file__))

# (tag, slc_bench --sweep flags). Sizes are chosen for this 2-core llvmpipe machine: the full set runs in
# under 30 minutes there, the quick set in under one. The targets are shared through the cache: one
# converged image per scene (a `reference` of 2^17 sites at K = 1: minutes each here) and one K = 1
# `reference` per scene and site count.
SWEEPS = {
    "quick": [
        ("quick", {"scenes": "caustic", "sizes": "160x90", "sites": "4096", "methods": "tiled,nocull,reference",
                   "deltas": "0.01,0.04", "interleaves": "4", "frames": "2", "bias-seeds": "4",
                   "converged-sites": "16384"}),
        # The scaling sweep's shape: (a) and the bias up to 1,024 sites, time and counters beyond.
        ("quick_scaling", {"scenes": "caustic", "sizes": "96x54", "sites": "1024,4096", "methods": "tiled",
                           "errors": "a", "errors-up-to-sites": "1024", "frames": "2", "bias-seeds": "4"}),
        # The paper's bound and method tables at their smallest (times and counters, no errors), so that the
        # quick report prints them beside its own figures as the full one does.
        ("bounds", {"scenes": "caustic", "sizes": "96x54", "sites": "4096", "methods": "tiled",
                    "bounds": "sphere,tight-sphere,ellipsoid", "interleaves": "4", "frames": "2", "errors": "off"}),
        ("methods", {"scenes": "caustic", "sizes": "96x54", "sites": "4096", "methods": "splat,clustered",
                     "bounds": "ellipsoid", "interleaves": "4", "frames": "1", "errors": "off"}),
    ],
    "full": [
        # The paper's bound table: tiled with each bound, beside nocull, at the defaults.
        ("bounds", {"scenes": "room,caustic", "sizes": "192x108", "sites": "65536", "methods": "tiled,nocull",
                    "bounds": "sphere,tight-sphere,ellipsoid", "interleaves": "8", "filters": "on", "frames": "3",
                    "bias-seeds": "4"}),
        # The paper's method table (ellipsoids): splat and clustered; tiled is in "bounds". 2 timed frames
        # and 2 bias seeds: clustered emulates conservative raster in a geometry shader on llvmpipe, many
        # seconds a frame at 65,536 sites (its images, and so its errors, are nocull's: TiledGLTest).
        ("methods", {"scenes": "room,caustic", "sizes": "192x108", "sites": "65536", "methods": "splat,clustered",
                     "bounds": "ellipsoid", "interleaves": "8", "filters": "on", "frames": "2", "bias-seeds": "2"}),
        # Time against error: delta, K, the filter and more sites for tiled; reference and nocull (whose
        # images are tiled's, not its times) at K = 8 (a reference at K = 4 costs 4 times as much).
        ("quality", {"scenes": "room,caustic", "sizes": "192x108", "sites": "16384,65536", "methods": "tiled",
                     "deltas": "0.0025,0.01,0.04,0.16", "interleaves": "4,8", "filters": "on,off", "frames": "3",
                     "bias-seeds": "4"}),
        ("quality_reference", {"scenes": "room,caustic", "sizes": "192x108", "sites": "16384,65536",
                               "methods": "reference", "interleaves": "8", "filters": "on,off", "frames": "3"}),
        ("quality_nocull", {"scenes": "room,caustic", "sizes": "192x108", "sites": "16384,65536", "methods": "nocull",
                            "deltas": "0.0025,0.01,0.04,0.16", "interleaves": "8", "filters": "on", "frames": "3",
                            "bias-seeds": "2"}),
        # The distance clamp (--min-distance, biased): its bias against the variance it removes, in metres
        # (the built-in scenes are rooms of about 4 m).
        ("clamp", {"scenes": "room,caustic", "sizes": "192x108", "sites": "65536", "methods": "tiled",
                   "filters": "on,off", "min-distances": "0,0.01,0.03,0.1,0.3", "frames": "3", "bias-seeds": "4"}),
        # Tile size (the image is the same: culling is exact; the time is not).
        ("tiles", {"scenes": "room,caustic", "sizes": "192x108", "sites": "65536", "methods": "tiled",
                   "tiles": "8,16,32", "frames": "3", "bias-seeds": "4"}),
        # Scaling with the VPL count and the resolution: (a) and the bias up to 65,536 sites (their target
        # is a reference at the row's K; the K = 1 reference and the converged image at 640x360 would take
        # minutes each), time and counters beyond.
        ("scaling", {"scenes": "room,caustic", "sizes": "160x90,320x180,640x360", "sites": "4096,16384,65536,262144",
                     "methods": "tiled", "errors": "a", "errors-up-to-sites": "65536", "frames": "3", "bias-seeds": "4"}),
        # The roughness scale: every target, made per scale (each is another scene to the estimator).
        ("roughness", {"scenes": "room,caustic", "sizes": "192x108", "sites": "65536", "methods": "tiled",
                       "roughness-scales": "0.5,1,2", "frames": "3", "bias-seeds": "4"}),
    ],
}

# The temporal study (slc_bench --temporal, samples/slc_bench/temporal.h): its truths are means of many VPL
# sets (32 reference frames of 32,768 sites: about 2 minutes each at 160x90 here, seven poses per scene),
# cached like the sweeps' targets. Its rows go to DIR/data/temporal.jsonl.
TEMPORAL = {
    "quick": {"scenes": "room", "size": "96x54", "study-frames": "1,4,16", "vpl-sets": "2", "truth-sets": "4",
              "truth-sites": "8192"},
    "full": {"scenes": "room", "size": "160x90", "study-frames": "1,4,16,64", "vpl-sets": "4", "truth-sets": "32",
             "truth-sites": "32768"},
    "check": {"scenes": "room", "size": "48x27", "study-frames": "1,4", "vpl-sets": "1", "truth-sets": "2",
              "truth-sites": "1024"},
}


# The visibility curve (slc_bench --visibility-curve, samples/slc_bench/visibility.h): off, rays by τ and
# exact against the visible truth, on the repository's doorway scene and CornellBox (about 12 minutes here
# for the full set). Its rows go to DIR/data/visibility.jsonl.
SCENES = os.path.join(os.path.dirname(HERE), "tests", "scenes")
VISIBILITY_SCENES = ",".join(os.path.join(SCENES, s) for s in ("TwoRooms/TwoRoomsDoorway.gltf", "CornellBox/cornellBox.gltf"))
VISIBILITY = {
    "quick": {"scenes": os.path.join(SCENES, "TwoRooms/TwoRoomsDoorway.gltf"), "size": "96x54", "thresholds": "2,8",
              "vpl-sets": "2", "accumulated-frames": "4", "truth-sets": "16"},
    "full": {"scenes": VISIBILITY_SCENES, "size": "160x90", "thresholds": "0.5,1,2,4,8", "vpl-sets": "4",
             "accumulated-frames": "64", "truth-sets": "256"},
    "check": {"scenes": os.path.join(SCENES, "TwoRooms/TwoRoomsDoorway.gltf"), "size": "48x27", "thresholds": "4",
              "vpl-sets": "1", "accumulated-frames": "0", "truth-sets": "2"},
}


def study(bench, out, mode, name, flags, commit):
    """Runs one of slc_bench's studies (`mode`: --temporal, --visibility-curve) into DIR/data/<name>.jsonl,
    its truths cached beside the sweeps' targets; returns its rows."""
    data = os.path.join(out, "data")
    os.makedirs(data, exist_ok=True)
    results = os.path.join(data, f"{name}.jsonl")
    args = [bench, mode, "--results", results, "--cache", os.path.join(data, "cache"), "--commit", commit]
    for k, v in flags.items():
        args += [f"--{k}", v]
    return bench_rows(args, results)


def temporal(bench, out, flags, commit):
    return study(bench, out, "--temporal", "temporal", flags, commit)


def visibility(bench, out, flags, commit):
    return study(bench, out, "--visibility-curve", "visibility", flags, commit)


# Every row has these (the scaling benchmark's fields among them); rows with errors also ERROR_FIELDS, and
# rows with every target (error_targets a, a1, b) also TARGET_FIELDS.
FIELDS = ["id", "name", "scene", "size", "pixels", "sites", "method", "bound", "delta", "interleave", "tile",
          "filter", "cull_mode", "roughness_scale", "rsm_size", "frames", "positives", "true_positives",
          "false_positives", "evaluations", "cull_ms", "shade_ms", "cull_shade_ms", "module_ms", "module_ms_min",
          "module_ms_max", "frame_ms", "passes", "gl_renderer", "gl_version", "cpu", "timing_clock",
          "build_type", "commit", "errors", "error_targets"]
METRICS = ("rmse", "relmse", "rmse_robust", "relmse_robust", "worst_share")
ERROR_FIELDS = ["bias_E", "bias_E_stderr", "bias_seeds", "robust_excluded_pixels", "image_E", "image_final",
                "error_map"] + [f"err_a_{i}_{m}" for i in ("E", "final") for m in METRICS]
TARGET_FIELDS = [f"err_{t}_{i}_{m}" for t in ("a1", "b") for i in ("E", "final") for m in METRICS]


# Student's t, two-sided 1 % points, by degrees of freedom (beyond the table: its last, a looser limit).
T_99 = {1: 63.66, 2: 9.925, 3: 5.841, 4: 4.604, 5: 4.032, 6: 3.707, 7: 3.499}


def bench_rows(args, results):
    """Runs slc_bench with `args` (a list) and returns the rows it wrote to `results`."""
    print("bench:", " ".join(args), flush=True)
    subprocess.run(args, check=True)
    with open(results) as f:
        return [json.loads(line) for line in f if line.strip()]


def sweep(bench, out, tag, flags, commit, extra=None):
    data = os.path.join(out, "data")
    os.makedirs(data, exist_ok=True)
    results = os.path.join(data, f"{tag}.jsonl")
    args = [bench, "--sweep", "--tag", tag, "--results", results, "--out", data, "--commit", commit]
    merged = dict(flags)  # the converged image: slc_bench's defaults (sweep.h) unless a sweep names its own
    merged.update(extra or {})
    for k, v in merged.items():
        args += [f"--{k}", v]
    return bench_rows(args, results)


def run(args):
    rows = []
    for tag, flags in SWEEPS["quick" if args.quick else "full"]:
        rows += sweep(args.bench, args.out, tag, flags, args.commit)
    results = os.path.join(args.out, "data", "results.jsonl")
    write_rows(results, rows)
    print(f"bench: {len(rows)} rows in {results}")
    temporal(args.bench, args.out, TEMPORAL["quick" if args.quick else "full"], args.commit)
    visibility(args.bench, args.out, VISIBILITY["quick" if args.quick else "full"], args.commit)


def check(args):
    # The smallest version of the quick set: one timed frame, a converged image of 4,096 sites. Its targets
    # are cached under the commit "check", which every build shares: start without them.
    shutil.rmtree(os.path.join(args.out, "data", "cache"), ignore_errors=True)
    rows = []
    for tag, flags in SWEEPS["quick"]:
        rows += sweep(args.bench, args.out, tag, flags, "check", {"frames": "1", "converged-sites": "4096"})
    failures = []
    # --errors a: (a) and the bias, no (a′) or (b); --errors-up-to-sites: no errors beyond.
    for r in (r for r in rows if r["tag"] == "quick_scaling"):
        want = ["a"] if r["sites"] <= 1024 else []
        if r["error_targets"] != want or r["errors"] != bool(want):
            failures.append(f"{r['id']}: error_targets {r['error_targets']} at {r['sites']} sites, expected {want}")
        extra = [k for k in TARGET_FIELDS + (ERROR_FIELDS if not want else []) if k in r]
        if extra:
            failures.append(f"{r['id']}: fields of targets it does not get: {extra}")
    for r in rows:
        missing = [k for k in FIELDS + (ERROR_FIELDS if r.get("errors") else []) +
                   (TARGET_FIELDS if "b" in r.get("error_targets", []) else []) if k not in r]
        if missing:
            failures.append(f"{r.get('id')}: missing {missing}")
        for k, v in r.items():
            if isinstance(v, float) and not math.isfinite(v):
                failures.append(f"{r.get('id')}: {k} = {v}")
    # Error falls as delta falls: (a), the roulette's own noise, for the same method, K and filter. Its
    # variance grows about in proportion to delta (measured: 7.4x from delta 0.01 to 0.04 on this
    # configuration); asking for a factor of 2 across the factor of 4 in delta leaves room for the noise of
    # one seed's image while still failing if delta stopped mattering.
    by_delta = {}
    for r in rows:
        if r["delta"] is not None and r["tag"] == "quick":
            by_delta.setdefault((r["method"], r["interleave"], r["filter"]), []).append((r["delta"], r["err_a_E_relmse"]))
    if not by_delta:
        failures.append("no rows with a delta")
    for key, points in by_delta.items():
        points.sort()
        if len({d for d, _ in points}) < 2:
            failures.append(f"{key}: fewer than two deltas")
        for (d0, e0), (d1, e1) in zip(points, points[1:]):
            if not e0 * 2.0 < e1:
                failures.append(f"{key}: err_a_E_relmse {e0} at delta {d0} is not below half of {e1} at delta {d1}")
    # The bias check: |bias| / stderr below the two-sided 1 % point of Student's t with S - 1 degrees of
    # freedom (S seeds: 4 in the quick set, 5.84); the seeds are fixed, so the outcome is too.
    for r in rows:
        if r.get("errors") and r["bias_E_stderr"] > 0:
            limit = T_99[min(r["bias_seeds"] - 1, max(T_99))]
            if abs(r["bias_E"] / r["bias_E_stderr"]) > limit:
                failures.append(f"{r['id']}: bias {r['bias_E']} is {r['bias_E'] / r['bias_E_stderr']:.2f} standard errors "
                                f"(limit {limit} at {r['bias_seeds']} seeds)")
    # The temporal study at its smallest: its rows' schema, and that the report draws them.
    for r in temporal(args.bench, args.out, TEMPORAL["check"], "check"):
        keys = ["kind", "scene", "mode", "mad", "relmse"] + (["frames"] if r.get("kind") == "temporal_static" else ["path", "frame"])
        missing = [k for k in keys if k not in r]
        if missing or not all(math.isfinite(r[k]) for k in ("mad", "relmse")):
            failures.append(f"temporal row {r}: missing {missing} or not finite")
    # The visibility curve at its smallest: its rows' schema, and that the report lists them.
    for r in visibility(args.bench, args.out, VISIBILITY["check"], "check"):
        missing = [k for k in ("kind", "scene", "mode", "frame_ms", "mad") if k not in r]
        if missing or not all(math.isfinite(r[k]) for k in ("frame_ms", "mad")):
            failures.append(f"visibility row {r}: missing {missing} or not finite")
    results = os.path.join(args.out, "data", "results.jsonl")
    write_rows(results, rows)
    subprocess.run([sys.executable, os.path.join(HERE, "bench_report.py"), results, args.out, "--no-flip"], check=True)
    with open(os.path.join(args.out, "BENCHMARKS.md")) as f:
        text = f.read()
    for heading in ("## Every configuration", "## Equal error", "## Plots"):
        if heading not in text:
            failures.append(f"BENCHMARKS.md has no '{heading}'")
    for table in ("(only one bound swept)", "(only one culling method swept)"):
        if table in text:
            failures.append(f"BENCHMARKS.md lacks a paper table: {table}")
    for heading in ("## Temporal accumulation", "## Visibility"):
        if heading not in text:
            failures.append(f"BENCHMARKS.md has no '{heading}'")
    for plot in ("time_vs_error_caustic.png", "passes.png", "bias.png", "temporal_room.png"):
        if not os.path.getsize(os.path.join(args.out, "plots", plot)):
            failures.append(f"plots/{plot} is empty")
    if failures:
        print("bench check FAILED:\n  " + "\n  ".join(failures))
        sys.exit(1)
    print(f"bench check: {len(rows)} rows, schema and properties hold")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mode", choices=("run", "check"))
    ap.add_argument("--bench", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--commit", default="unknown")
    args = ap.parse_args()
    args.out = os.path.abspath(args.out)
    (run if args.mode == "run" else check)(args)


if __name__ == "__main__":
    try:
        main()
    except (OSError, ValueError, KeyError, subprocess.CalledProcessError) as e:
        # A missing benchmark binary, a run that failed (its own message is above), a broken results file.
        sys.exit(f"bench.py: error: {e}")
