#!/usr/bin/env python3
"""The benchmark report: HDR-FLIP for every configuration, plots, and BENCHMARKS.md, from the results file.

    scripts/bench_report.py RESULTS.jsonl REPORT_DIR [--no-flip]

Reads the JSON lines `slc_bench --sweep` writes (samples/slc_bench/sweep.h: one configuration per line),
adds HDR-FLIP (NVIDIA FLIP, the `flip_evaluator` package, default viewing conditions) of E and of the
final image against the (a), (a') and (b) targets from the saved EXRs, rewrites the results file with
those fields (err_a_E_flip, err_a_final_flip, err_a1_E_flip, ..., err_b_final_flip), and writes into
REPORT_DIR:

    plots/time_vs_error_<scene>.png|svg   module time against (b) FLIP of the final image and (b) relMSE
                                          of E, per method, log-log, each method's Pareto front drawn
    plots/false_positives.png|svg         false positives per pixel per bound and method
    plots/passes.png|svg                  per-pass medians, stacked, one bar per method (the paper's table)
    plots/scaling_sites.png|svg           module time and positives per pixel against the VPL count
    plots/scaling_resolution.png|svg      module time against the pixel count
    plots/bias.png|svg                    (c): bias over its standard error, per configuration
    plots/min_distance.png|svg            the distance clamp: its relative bias against the (a) and (b)
                                          errors, per clamp distance
    BENCHMARKS.md                         the tables, generated from the results (never typed), with the
                                          paper's numbers beside ours

--no-flip skips FLIP (the CTest check runs without the virtual environment); the FLIP columns then read
"n/a". Needs matplotlib (Debian's python3-matplotlib); scripts/bench.sh runs this in a virtual
environment under build/ that sees the system's packages and has flip-evaluator from PyPI.
"""
import argparse
import json
import math
import os
import statistics
import sys

# The paper's numbers (Tokuyoshi & Harada, EGSR 2017 talk slides; GTX 970, 1920x1080, 65,536 VPLs, K = 8),
# as recorded in docs/derivations.md §6. Its scenes are not named in the slides.
PAPER_BOUNDS = {  # bound: (cull + shade ms, positive VPLs / px, false positives / px)
    "sphere": (32.5, 207.9, 206.1),
    "tight-sphere": (21.8, 101.8, 100.0),
    "ellipsoid": (11.2, 18.3, 16.5),
}
PAPER_METHODS = {  # method: ms per configuration c1..c7 (ellipsoids, glossy VPLs only)
    "splat": (10.12, 8.91, 17.67, 5.93, 58.81, 14.68, 13.02),
    "clustered": (5.92, 4.99, 8.13, 3.92, 15.66, 10.99, 5.40),
    "tiled": (3.73, 2.87, 3.94, 2.15, 7.28, 5.14, 2.47),
}
PAPER_PASSES = {  # pass: ms in the slides' three columns
    "G-buffer": (0.986, 0.618, 0.628),
    "reflective shadow map": (0.610, 0.270, 0.121),
    "VPL generation & range determination": (0.136, 0.140, 0.140),
    "culling & shading": (7.398, 6.960, 9.745),
    "cross bilateral filtering": (1.320, 1.328, 1.320),
}
# Our passes in the same rows (engine passes first, then the module's).
OUR_PASSES = {
    "G-buffer": ["gbuffer"],
    "reflective shadow map": ["rsm"],
    "VPL generation & range determination": ["vpl_generation"],
    "culling & shading": ["cull_shade"],
    "cross bilateral filtering": ["filter"],
}
# (target, image, the test image's field): (a) compares the unfiltered image, (a′) and (b) the output.
FLIP_FIELDS = [("a", "E", "image_unfiltered_E"), ("a", "final", "image_unfiltered_final"), ("a1", "E", "image_E"),
               ("a1", "final", "image_final"), ("b", "E", "image_E"), ("b", "final", "image_final")]
MARKERS = {1: "^", 4: "s", 8: "o", 16: "v"}  # by interleave K


def culls(r):
    """Whether a row's method culls VPLs by a bound: slc_bench writes a bound only for those
    (slc::methodTraits), so a new culling method needs no list here."""
    return r.get("bound") is not None


def load(path):
    rows = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            if not line.strip():
                continue
            try:
                rows.append(json.loads(line))
            except ValueError as e:
                raise ValueError(f"{path}:{number}: not a JSON line ({e})") from None
    return rows


def save(path, rows):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        for r in rows:
            f.write(json.dumps(r, sort_keys=True) + "\n")
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def add_flip(rows, base):
    import flip_evaluator
    for r in rows:
        if "image_E" not in r:
            continue  # timed without errors
        for target, image, test_field in FLIP_FIELDS:
            if f"err_{target}_{image}_flip" in r or f"image_{target}_{image}" not in r:
                continue  # computed by an earlier report of this results file, or a target the row lacks
            reference = os.path.join(base, r[f"image_{target}_{image}"])
            test = os.path.join(base, r[test_field])
            _, mean, _ = flip_evaluator.evaluate(reference, test, "HDR", applyMagma=False)
            r[f"err_{target}_{image}_flip"] = float(mean)


def geomean(values):
    values = [v for v in values if v > 0]
    return math.exp(sum(math.log(v) for v in values) / len(values)) if values else float("nan")


def fmt(v, digits=3):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "n/a"
    if isinstance(v, str):
        return v
    if v == 0:
        return "0"
    if abs(v) >= 1000 or abs(v) < 1e-3:
        return f"{v:.{digits - 1}e}"
    return f"{v:.{digits}g}"


def label(r):
    parts = [r["method"]]
    if r.get("bound"):
        parts.append(r["bound"])
    if r.get("delta") is not None:
        parts.append(f"δ={r['delta']:g}")
    parts.append(f"K={r['interleave']}")
    parts.append("filter" if r["filter"] else "no filter")
    if r.get("cull_mode") == "flat":
        parts.append("flat")
    if r.get("min_distance"):
        parts.append(f"l_min={r['min_distance']:g}")
    return " ".join(parts)


def pareto(points):
    """The points no other point beats in both time and error (both lower is better), by time."""
    front, best = [], float("inf")
    for t, e, r in sorted(points, key=lambda p: (p[0], p[1])):
        if e < best:
            front.append((t, e, r))
            best = e
    return front


def log_panels(axes, titles, xlabel, x_base=10):
    """Log-log panels with their titles and a shared x label; the legend on the first."""
    for ax, title in zip(axes, titles):
        ax.set_xscale("log", base=x_base)
        ax.set_yscale("log")
        ax.set_xlabel(xlabel)
        ax.set_title(title, fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=7)


def comparable(rows):
    """The rows whose (b) errors share a target per scene: roughness scale 1 and, per scene, the resolution
    most of its (b) rows have (the converged image is per scene, resolution and roughness)."""
    out = []
    for scene in sorted({r["scene"] for r in rows}):
        sub = [r for r in rows if r["scene"] == scene and "err_b_E_relmse" in r and r["roughness_scale"] == 1]
        if sub:
            size = statistics.mode(tuple(r["size"]) for r in sub)
            out += [r for r in sub if tuple(r["size"]) == size]
    return out


def tagged(rows, *tags):
    """The rows of some of scripts/bench.py's sweeps, or all rows when the results have none of them."""
    return [r for r in rows if r.get("tag") in tags] or rows


def plots(rows, out, flip):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    os.makedirs(os.path.join(out, "plots"), exist_ok=True)
    written = []

    def save_fig(fig, name):
        for ext in ("png", "svg"):
            fig.savefig(os.path.join(out, "plots", f"{name}.{ext}"), dpi=120, bbox_inches="tight")
        plt.close(fig)
        written.append(f"plots/{name}.png")

    methods = sorted({r["method"] for r in rows})
    colours = {m: f"C{i}" for i, m in enumerate(methods)}
    against = comparable(rows)
    for scene in sorted({r["scene"] for r in against}):
        sub = [r for r in against if r["scene"] == scene]
        panels = [("(b) HDR-FLIP, final image", "err_b_final_flip")] if flip else []
        panels += [("(b) relMSE of E", "err_b_E_relmse"), ("(b) relMSE of E, worst 0.01 % left out", "err_b_E_relmse_robust")]
        fig, axes = plt.subplots(1, len(panels), figsize=(5.2 * len(panels), 4.2), squeeze=False)
        for ax, (title, key) in zip(axes[0], panels):
            for m in methods:
                pts = [(r["module_ms"], r[key], r) for r in sub if r["method"] == m and r.get(key, 0) > 0]
                if not pts:
                    continue
                # The knobs on the same plot: colour = method, marker = K, filled = filter on, size = sites,
                # a cross = the distance clamp on.
                for t, e, r in pts:
                    marker = "x" if r.get("min_distance") else MARKERS.get(r["interleave"], "D")
                    size = 10 + 30 * math.log2(max(r["sites"], 4096) / 4096) / 4
                    filled = r["filter"] or marker == "x"
                    if marker == "x":  # an unfilled marker: its colour is its line
                        ax.scatter([t], [e], marker=marker, s=size, color=colours[m], linewidths=0.8)
                    else:
                        ax.scatter([t], [e], marker=marker, s=size, color=colours[m] if filled else "none",
                                   edgecolors=colours[m], linewidths=0.8)
                ax.plot([], [], "o", color=colours[m], label=m)
                front = pareto(pts)
                ax.plot([p[0] for p in front], [p[1] for p in front], color=colours[m], lw=1)
            every = [(r["module_ms"], r[key], r) for r in sub if r.get(key, 0) > 0]
            for t, e, _ in pareto(every):
                ax.scatter([t], [e], facecolors="none", edgecolors="k", s=70, lw=1)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel("module time per frame, ms (llvmpipe)")
            ax.set_title(title, fontsize=10)
            ax.grid(True, which="both", alpha=0.3)
        axes[0][0].set_ylabel("error")
        for k, marker in MARKERS.items():
            axes[0][0].plot([], [], marker, color="grey", label=f"K = {k}", ls="none")
        axes[0][0].plot([], [], "o", color="none", markeredgecolor="grey", label="filter off (hollow)", ls="none")
        axes[0][0].plot([], [], "x", color="grey", label="distance clamp", ls="none")
        axes[0][0].legend(fontsize=7)
        fig.suptitle(f"{scene} at {sub[0]['size'][0]}x{sub[0]['size'][1]}: time against error (lines: each method's "
                     "Pareto front; circled: the front over all; marker size: sites)", fontsize=10)
        save_fig(fig, f"time_vs_error_{os.path.splitext(os.path.basename(scene))[0]}")

    culled = [r for r in tagged(rows, "bounds", "methods") if culls(r)]
    if culled:
        keys = sorted({(r["scene"], r["method"], r["bound"]) for r in culled})
        fig, ax = plt.subplots(figsize=(max(6, 0.55 * len(keys)), 4))
        fps = [statistics.median([r["false_positives"] for r in culled if (r["scene"], r["method"], r["bound"]) == k]) for k in keys]
        ax.bar(range(len(keys)), fps, color=[colours[k[1]] for k in keys])
        ax.set_xticks(range(len(keys)))
        ax.set_xticklabels([f"{os.path.basename(k[0])}\n{k[1]}\n{k[2]}" for k in keys], fontsize=7)
        ax.set_ylabel("false positives per pixel (median over configurations)")
        ax.set_yscale("log")
        ax.set_title("False positives per pixel per bound", fontsize=11)
        save_fig(fig, "false_positives")

    # Per-pass medians: for each scene and method, the configuration at the default δ and K with the filter on.
    chosen = default_rows(tagged(rows, "bounds", "methods", "quality_reference"))
    if chosen:
        names = sorted({p for r in chosen for p in r["passes"] if "." not in p and "(reused)" not in p},
                       key=lambda p: -max(r["passes"].get(p, {"median": 0})["median"] for r in chosen))
        fig, ax = plt.subplots(figsize=(max(6, 0.8 * len(chosen)), 4.5))
        bottom = [0.0] * len(chosen)
        for i, p in enumerate(names):
            v = [r["passes"].get(p, {"median": 0.0})["median"] for r in chosen]
            ax.bar(range(len(chosen)), v, bottom=bottom, label=p, color=f"C{i % 10}")
            bottom = [b + x for b, x in zip(bottom, v)]
        ax.set_xticks(range(len(chosen)))
        ax.set_xticklabels([f"{os.path.basename(r['scene'])}\n{r['method']}" for r in chosen], fontsize=7)
        ax.set_ylabel("ms per frame (median, llvmpipe)")
        ax.legend(fontsize=7, ncol=2)
        ax.set_title("Per-pass time, default δ and K, filter on", fontsize=11)
        save_fig(fig, "passes")

    scaling = tagged(rows, "scaling")
    for axis, name, xlabel in (("sites", "scaling_sites", "VPL sites"), ("pixels", "scaling_resolution", "pixels")):
        series = {}
        for r in scaling:
            if len({x[axis] for x in scaling}) < 2:
                break
            key = (r["scene"], r["method"], r.get("bound"), r.get("delta"), r["interleave"], r["filter"],
                   r["pixels"] if axis == "sites" else r["sites"])
            series.setdefault(key, []).append((r[axis], r["module_ms"], r["positives"]))
        series = {k: sorted(v) for k, v in series.items() if len(v) >= 2}
        if not series:
            continue
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
        for i, (k, v) in enumerate(sorted(series.items(), key=lambda kv: str(kv[0]))):
            # the other axis's value, held fixed along the line
            fixed = f"{k[6]} px" if axis == "sites" else f"{k[6]} sites"
            lbl = f"{os.path.basename(k[0])} {k[1]}" + (f" {k[2]}" if k[2] else "") + f", {fixed}"
            axes[0].plot([p[0] for p in v], [p[1] for p in v], "o-", label=lbl, color=f"C{i % 10}", alpha=0.8)
            axes[1].plot([p[0] for p in v], [p[2] for p in v], "o-", label=lbl, color=f"C{i % 10}", alpha=0.8)
        for ax, ylabel in zip(axes, ("module ms (llvmpipe)", "positives per pixel")):
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel(xlabel)
            ax.set_ylabel(ylabel)
            ax.grid(True, which="both", alpha=0.3)
        axes[0].legend(fontsize=7)
        fig.suptitle(f"Scaling with {xlabel}", fontsize=11)
        save_fig(fig, name)

    # The roughness scale: time and error against it (each scale has its own targets).
    rough = [r for r in tagged(rows, "roughness") if "bias_E" in r]
    rough_keys = sorted({(r["scene"], r["method"], r["sites"], tuple(r["size"])) for r in rough})
    if rough_keys and len({r["roughness_scale"] for r in rough}) > 1:
        fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
        for i, key in enumerate(rough_keys):
            pts = sorted(((r["roughness_scale"], r) for r in rough
                          if (r["scene"], r["method"], r["sites"], tuple(r["size"])) == key), key=lambda p: p[0])
            lbl = f"{os.path.basename(key[0])} {key[1]}"
            xs = [x for x, _ in pts]
            axes[0].plot(xs, [r["module_ms"] for _, r in pts], "o-", label=lbl, color=f"C{i}")
            axes[1].plot(xs, [r["err_a_E_relmse"] for _, r in pts], "o-", label=lbl, color=f"C{i}")
            axes[2].plot(xs, [r.get("err_b_final_flip", r.get("err_b_E_relmse_robust", float("nan"))) for _, r in pts], "o-",
                         label=lbl, color=f"C{i}")
        log_panels(axes, ("module ms (llvmpipe)", "(a) relMSE of E (the roulette's noise)",
                          "(b) HDR-FLIP, final" if flip else "(b) relMSE of E, robust"),
                   "roughness scale (× every material's roughness)", x_base=2)
        fig.suptitle("The roughness scale: time and error (each scale has its own reference and converged image)", fontsize=11)
        save_fig(fig, "roughness")

    clamp = [r for r in tagged(rows, "clamp") if "bias_E" in r and any(x.get("min_distance", 0) > 0 for x in rows)]
    clamp_keys = sorted({(r["scene"], r["method"], r["filter"]) for r in clamp
                         if len({x["min_distance"] for x in clamp if (x["scene"], x["method"], x["filter"]) ==
                                 (r["scene"], r["method"], r["filter"])}) > 1})
    if clamp_keys:
        fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
        for i, key in enumerate(clamp_keys):
            pts = sorted(((r["min_distance"], r) for r in clamp if (r["scene"], r["method"], r["filter"]) == key),
                         key=lambda p: p[0])
            # 0 (off) is drawn at a tenth of the smallest clamp, so that the log axis has room for it
            smallest = min(d for d, _ in pts if d > 0)
            xs = [d if d > 0 else smallest / 10 for d, _ in pts]
            lbl = f"{os.path.basename(key[0])} {key[1]}" + (" filter" if key[2] else "")
            axes[0].plot(xs, [abs(r["bias_E_relative"]) for _, r in pts], "o-", label=lbl, color=f"C{i}")
            axes[1].plot(xs, [r["err_a_E_relmse"] for _, r in pts], "o-", label=lbl, color=f"C{i}")
            axes[2].plot(xs, [r.get("err_b_final_flip", r["err_b_E_relmse_robust"]) for _, r in pts], "o-", label=lbl, color=f"C{i}")
        log_panels(axes, ("|bias| of E / mean E (c): the energy removed", "(a) relMSE of E (bias² + variance)",
                          "(b) HDR-FLIP, final" if flip else "(b) relMSE of E, robust"),
                   "--min-distance (world units; leftmost point: off)")
        fig.suptitle("The distance clamp: bias against variance", fontsize=11)
        save_fig(fig, "min_distance")

    fig, ax = plt.subplots(figsize=(max(6, 0.12 * len(rows)), 3.5))
    rows = [r for r in rows if "bias_E" in r]
    z = [r["bias_E"] / r["bias_E_stderr"] if r["bias_E_stderr"] > 0 else 0.0 for r in rows]
    # The clamp's rows (biased by design) in grey; bars beyond the axis are cut there and labelled.
    clip = 25.0
    ax.bar(range(len(rows)), [max(-clip, min(clip, v)) for v in z],
           color=["0.6" if r.get("min_distance") else colours[r["method"]] for r in rows])
    for i, v in enumerate(z):
        if abs(v) > clip:
            ax.annotate(f"{v:.0f}", (i, math.copysign(clip, v)), ha="center", va="top" if v < 0 else "bottom", fontsize=6)
    ax.set_ylim(-clip * 1.15, clip * 1.15)
    from matplotlib.patches import Patch
    ax.legend(handles=[Patch(color=colours[m], label=m) for m in sorted({r["method"] for r in rows})] +
              [Patch(color="0.6", label="distance clamp on")], fontsize=7, ncol=6)
    ax.axhline(3, color="k", lw=0.8, ls="--")
    ax.axhline(-3, color="k", lw=0.8, ls="--")
    ax.set_xlabel("configuration (results file order)")
    ax.set_ylabel("bias / standard error")
    ax.set_title("(c) Bias of E over the roulette seeds, in standard errors (dashed: ±3; the distance clamp is biased "
                 "by design; a few seeds underestimate a heavy-tailed estimator's spread)", fontsize=9)
    save_fig(fig, "bias")
    return written


def default_score(r):
    """Lower is closer to the module's defaults: filter on, K = 8, the ellipsoid, the hierarchical cull, the
    default delta and tile, no distance clamp; then the most sites and pixels."""
    return (not r["filter"], abs(r["interleave"] - 8), r.get("bound") not in (None, "ellipsoid"),
            r.get("cull_mode") == "flat", r["method"] != "reference" and not r.get("default_delta", False),
            r.get("tile") is not None and not r.get("default_tile", False), bool(r.get("min_distance")),
            -r["sites"], -r["pixels"])


def default_rows(rows):
    """Per scene and method, the configuration closest to the module's defaults (default_score)."""
    out = []
    for scene in sorted({r["scene"] for r in rows}):
        for m in sorted({r["method"] for r in rows if r["scene"] == scene}):
            out.append(min((r for r in rows if r["scene"] == scene and r["method"] == m), key=default_score))
    return out


def span(values):
    """"3" or "2–4": the values a column takes over the rows."""
    v = sorted(set(values))
    return f"{v[0]:g}" if len(v) == 1 else f"{v[0]:g}–{v[-1]:g}" if v else "n/a"


def markdown(rows, flip, plot_files):
    m = rows[0]
    e = next((r for r in rows if "converged_sites" in r), m)  # a row with every target
    lines = ["# Benchmarks: run time against error", "",
             "Generated by `scripts/bench_report.py` from `results.jsonl` (one row per configuration, written by "
             "`slc_bench --sweep`; schema in `samples/slc_bench/sweep.h`). Do not edit by hand: rerun "
             "`./scripts/bench.sh`.", "",
             f"- GL renderer: {m['gl_renderer']} ({m['gl_version']}), timing clock: {m['timing_clock']}",
             f"- CPU: {m['cpu']}; build: {m['build_type']}; commit: {m['commit']}",
             f"- {len(rows)} configurations, {span(r['frames'] for r in rows)} timed frames each, interleaved; times are medians "
             "of whole module frames (VPL generation, culling, shading, filter) with the light invalidated.",
             "- A llvmpipe millisecond is not a GPU millisecond: read the ratios. The paper's numbers are from a "
             "GTX 970 at 1920x1080 with 65,536 VPLs; ours are at the sizes in each row.", "",
             "Errors: (a) the unfiltered image against `reference` at the same K and seeds (the roulette's "
             "noise); (a′) the output against `reference` at K = 1, same sites (roulette + interleaving + "
             "filter); (b) the output against the converged image (`reference`, K = 1, "
             f"{e.get('converged_sites', 'n/a')} sites, {e.get('converged_rsm_size', 'n/a')}² RSM, same resolution and "
             "roughness); (c) the mean "
             f"over the row's roulette seeds ({span(r['bias_seeds'] for r in rows if r.get('bias_seeds'))}) of the unfiltered image's mean minus (a)'s reference, "
             "over its standard error. relMSE uses ε = "
             f"({e.get('relmse_epsilon_share')} × mean of the target)²; \"robust\" leaves out the worst "
             f"{e.get('robust_share', 0) * 100:g} % of the pixels ({e.get('robust_excluded_pixels')} pixels at "
             f"{e['size'][0]}x{e['size'][1]}); \"worst share\" is the part of the squared error those pixels "
             "hold. FLIP is HDR-FLIP (flip-evaluator, default viewing conditions). The bias's standard error comes "
             "from the spread of the seeds' means; the estimate is heavy-tailed (a receiver next to a VPL that the "
             "roulette rarely passes adds a huge 1/(p l²)), so a few seeds underestimate that spread: |bias| above "
             "3 standard errors at 2–4 seeds is not evidence of bias (measured at commit f67dbeb: nocull, room, "
             "δ 0.01, K 8, 65,536 sites: −18.4 at 2 seeds, +2.4 at 32; tiled, caustic, δ 0.01, K 4: −10.2 at 4 "
             "seeds, +0.8 at 32; SlcSceneGLTest shows the convergence over 64 seeds)." + ("" if flip else
             " FLIP was not computed for this report (--no-flip)."), ""]

    lines += ["## Every configuration with errors", "",
              "n/a: a target the row does not get (`--errors a`: (a) and the bias only, where the K = 1 reference "
              "and the converged image cost minutes: the scaling sweep's larger frames).", "",
              "| scene | size | sites | roughness × | configuration | module ms (min–max) | positives / px | true pos. / px | "
              "(a) relMSE E | (a) FLIP final | (a′) FLIP final | (b) FLIP final | (b) relMSE E | (b) relMSE E robust | "
              "(b) worst share | bias / stderr |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    timed = [r for r in rows if "bias_E" not in r]
    for r in (r for r in rows if "bias_E" in r):
        z = r["bias_E"] / r["bias_E_stderr"] if r["bias_E_stderr"] > 0 else 0.0
        lines.append(f"| {os.path.basename(r['scene'])} | {r['size'][0]}x{r['size'][1]} | {r['sites']} | "
                     f"{r['roughness_scale']:g} | {label(r)} | "
                     f"{fmt(r['module_ms'])} ({fmt(r['module_ms_min'])}–{fmt(r['module_ms_max'])}) | "
                     f"{fmt(r['positives'])} | {fmt(r['true_positives'])} | {fmt(r['err_a_E_relmse'])} | "
                     f"{fmt(r.get('err_a_final_flip'))} | {fmt(r.get('err_a1_final_flip'))} | {fmt(r.get('err_b_final_flip'))} | "
                     f"{fmt(r.get('err_b_E_relmse'))} | {fmt(r.get('err_b_E_relmse_robust'))} | "
                     f"{fmt(r.get('err_b_E_worst_share'))} | {z:+.2f} |")
    lines.append("")
    if timed:
        lines += ["## Configurations timed without errors", "",
                  "The scaling axis beyond 65,536 sites (`--errors-up-to-sites`): even (a)'s reference costs minutes "
                  "there. Times and counters only.", "",
                  "| scene | size | sites | configuration | tile | roughness × | module ms (min–max) | cull ms | shade ms | "
                  "positives / px | true pos. / px | evaluations / px |", "|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in timed:
            lines.append(f"| {os.path.basename(r['scene'])} | {r['size'][0]}x{r['size'][1]} | {r['sites']} | {label(r)} | "
                         f"{r['tile']} | {r['roughness_scale']:g} | {fmt(r['module_ms'])} ({fmt(r['module_ms_min'])}–"
                         f"{fmt(r['module_ms_max'])}) | {fmt(r['cull_ms'])} | {fmt(r['shade_ms'])} | {fmt(r['positives'])} | "
                         f"{fmt(r['true_positives'])} | {fmt(r['evaluations'])} |")
        lines.append("")
    rows_all, rows = rows, tagged(rows, "bounds", "methods", "quality_reference")

    # The paper's bound table: tiled per bound at the defaults.
    lines += ["## Bounds: sphere, tight sphere, ellipsoid (`tiled`), beside the paper", ""]
    tiled = [r for r in rows if r["method"] == "tiled"]
    bounds = sorted({r["bound"] for r in tiled}, key=list(PAPER_BOUNDS).index) if tiled else []
    if len(bounds) > 1:
        lines += ["Counts per pixel are of glossy VPLs, as the paper's; the time is cull + shade of both kinds.", "",
                  "| scene | bound | cull + shade ms | glossy positives / px | false pos. / px | true pos. / px | ms / ellipsoid's | "
                  "paper ms | paper positives / px | paper false pos. / px | paper ms / ellipsoid's |",
                  "|---|---|---|---|---|---|---|---|---|---|---|"]
        for scene in sorted({r["scene"] for r in tiled}):
            per = {}
            for b in bounds:
                cands = [r for r in tiled if r["scene"] == scene and r["bound"] == b]
                per[b] = min(cands, key=default_score)
            for b in bounds:
                r, p = per[b], PAPER_BOUNDS[b]
                ell = per.get("ellipsoid")
                lines.append(f"| {os.path.basename(scene)} | {b} | {fmt(r['cull_shade_ms'])} | {fmt(r['glossy_positives'])} | "
                             f"{fmt(r['glossy_false_positives'])} | {fmt(r['glossy_true_positives'])} | "
                             f"{fmt(r['cull_shade_ms'] / ell['cull_shade_ms']) if ell else 'n/a'} | {p[0]} | {p[1]} | {p[2]} | "
                             f"{fmt(p[0] / PAPER_BOUNDS['ellipsoid'][0])} |")
        lines += ["", "The paper's 1.8 true positives per pixel are the same for every bound; so are ours, per scene "
                  "(the bound changes the lists, never the roulette).", ""]
    else:
        lines += ["(only one bound swept)", ""]

    lines += ["## Methods: splat, clustered, tiled (ellipsoids), beside the paper", ""]
    culled = [r for r in rows if culls(r) and r["bound"] == "ellipsoid"]
    if len({r["method"] for r in culled}) > 1:
        paper_ratio = {m: geomean([a / b for a, b in zip(PAPER_METHODS[m], PAPER_METHODS["tiled"])]) for m in PAPER_METHODS}
        lines += ["| scene | method | module ms | cull + shade ms | positives / px | ms / tiled's | paper: ms / tiled's (geomean of c1–c7) |",
                  "|---|---|---|---|---|---|---|"]
        for scene in sorted({r["scene"] for r in culled}):
            per = {}
            for meth in sorted({r["method"] for r in culled}):
                cands = [r for r in culled if r["scene"] == scene and r["method"] == meth]
                if cands:
                    per[meth] = min(cands, key=default_score)
            for meth, r in per.items():
                t = per.get("tiled")
                lines.append(f"| {os.path.basename(scene)} | {meth} | {fmt(r['module_ms'])} | {fmt(r['cull_shade_ms'])} | "
                             f"{fmt(r['positives'])} | {fmt(r['cull_shade_ms'] / t['cull_shade_ms']) if t else 'n/a'} | "
                             f"{fmt(paper_ratio[meth])} |")
        lines.append("")
    else:
        lines += ["(only one culling method swept)", ""]

    lines += ["## Per-pass times beside the paper's", "",
              "| pass | " + " | ".join(f"{os.path.basename(r['scene'])} {r['method']}" for r in default_rows(rows)) +
              " | paper col 1 | col 2 | col 3 |",
              "|---|" + "---|" * (len(default_rows(rows)) + 3)]
    for name, ours in OUR_PASSES.items():
        vals = [sum(r["passes"].get(p, {"median": 0.0})["median"] for p in ours) for r in default_rows(rows)]
        lines.append(f"| {name} | " + " | ".join(fmt(v) for v in vals) + " | " + " | ".join(str(v) for v in PAPER_PASSES[name]) + " |")
    lines.append("")

    lines += ["## Equal error: the fastest configuration of each method at an error", "",
              headline(comparable(rows_all), flip), ""]
    if plot_files:
        lines += ["## Plots", ""] + [f"![{p}]({p})" for p in plot_files] + [""]
    return "\n".join(lines)


def temporal_plots(trows, out):
    """slc_bench --temporal's rows: per scene, error against accumulated frames (still views) and, on the
    light and camera paths, each frame's error against the truth at its position and its change from the
    frame before, without and with accumulation."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    for scene in sorted({r["scene"] for r in trows}):
        fig, axes = plt.subplots(1, 3, figsize=(15.6, 4.2))
        still = [r for r in trows if r["scene"] == scene and r["kind"] == "temporal_static"]
        for mode, style in (("off", "o--"), ("accumulate", "o-")):
            pts = sorted((r["frames"], r["relmse"]) for r in still if r["mode"] == mode)
            if pts:
                axes[0].plot(*zip(*pts), style, label=f"{mode}")
        acc = sorted((r["frames"], r["relmse"]) for r in still if r["mode"] == "accumulate")
        if acc:
            n0, e0 = acc[0]
            axes[0].plot([n for n, _ in acc], [e0 * n0 / n for n, _ in acc], ":", color="grey", label="1/n from 1 frame")
        axes[0].set_xscale("log", base=2)
        axes[0].set_yscale("log")
        axes[0].set_xlabel("frames")
        axes[0].set_title("still view: relMSE against the truth")
        axes[0].legend(fontsize=8)
        for ax, key, title in ((axes[1], "mad", "paths: error of each frame (MAD)"), (axes[2], "change", "paths: change from the frame before")):
            for path, colour in (("light", "C0"), ("camera", "C1")):
                for mode, style in (("off", "--"), ("accumulate", "-")):
                    pts = [(r["frame"], r[key]) for r in trows if r["scene"] == scene and r["kind"] == "temporal_path"
                           and r["path"] == path and r["mode"] == mode and key in r]
                    if pts:
                        ax.plot(*zip(*sorted(pts)), style, color=colour, label=f"{path}, {mode}")
            ax.set_xlabel("frame (the path moves 1 cm a frame after the still frames)")
            ax.set_title(title)
            ax.legend(fontsize=8)
        fig.suptitle(f"{scene}: temporal accumulation against the converged truth")
        name = f"temporal_{scene}"
        os.makedirs(os.path.join(out, "plots"), exist_ok=True)
        for ext in ("png", "svg"):
            fig.savefig(os.path.join(out, "plots", f"{name}.{ext}"), dpi=120, bbox_inches="tight")
        plt.close(fig)
        written.append(f"plots/{name}.png")
    return written


def temporal_markdown(trows, plot_files):
    """The temporal study's section of BENCHMARKS.md."""
    first = trows[0]
    lines = ["## Temporal accumulation", "",
             f"`slc_bench --temporal` (samples/slc_bench/temporal.h), commit {first.get('commit')}: errors of the indirect "
             "image against a converged truth, the mean of "
             f"{next((r['truth_sets'] for r in trows if 'truth_sets' in r), '?')} `reference` frames of "
             f"{next((r['truth_sites'] for r in trows if 'truth_sites' in r), '?')} sites (K = 1, filter off) at each "
             "frame's position. MAD = sum |x − t| / sum t.", "",
             "| scene | mode | frames | MAD | relMSE |", "|---|---|---|---|---|"]
    for r in sorted((r for r in trows if r["kind"] == "temporal_static"), key=lambda r: (r["scene"], r["mode"], r["frames"])):
        lines.append(f"| {r['scene']} | {r['mode']} | {r['frames']} | {fmt(r['mad'])} | {fmt(r['relmse'])} |")
    lines += ["", "| scene | path | mode | mean change a moving frame | last frame's MAD |", "|---|---|---|---|---|"]
    for scene in sorted({r["scene"] for r in trows}):
        for path in ("light", "camera"):
            for mode in ("off", "accumulate"):
                sub = sorted((r for r in trows if r["kind"] == "temporal_path" and r["scene"] == scene and r["path"] == path
                              and r["mode"] == mode), key=lambda r: r["frame"])
                moving = [r["change"] for r in sub if r.get("moving") and "change" in r]
                if sub and moving:
                    lines.append(f"| {scene} | {path} | {mode} | {fmt(sum(moving) / len(moving))} | {fmt(sub[-1]['mad'])} |")
    lines += [""] + [f"![{p}]({p})" for p in plot_files] + [""]
    return lines


def visibility_markdown(vrows):
    """slc_bench --visibility-curve's section of BENCHMARKS.md: per scene, each mode's rays a pixel, frame time
    against off's and error against exact's."""
    first = vrows[0]
    lines = ["## Visibility: shadow rays' time against error", "",
             f"`slc_bench --visibility-curve` (samples/slc_bench/visibility.h), commit {first.get('commit')}, "
             f"{first['size'][0]}x{first['size'][1]}: errors of the indirect image against the visible truth, the mean "
             f"of {first.get('truth_sets', '?')} `exact` frames (filter off); each mode at the default settings over "
             f"{first.get('vpl_sets', '?')} VPL sets. MAD = sum |x − t| / sum t; frame: the median whole frame.", "",
             "| scene | mode | τ / δ | rays / px | nodes / ray | frame ms | × off | MAD | × exact | MAD accumulated | × exact |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for scene in sorted({r["scene"] for r in vrows}):
        sub = [r for r in vrows if r["scene"] == scene]
        off = next((r for r in sub if r["mode"] == "off"), None)
        exact = next((r for r in sub if r["mode"] == "exact"), None)
        ratio = lambda a, b, k: fmt(a[k] / b[k]) if b and k in a and k in b and b[k] > 0 else "n/a"
        for r in sub:
            lines.append(f"| {os.path.basename(scene)} | {r['mode']} | {fmt(r['ray_threshold']) if 'ray_threshold' in r else ''} | "
                         f"{fmt(r['rays_per_pixel']) if 'rays_per_pixel' in r else ''} | "
                         f"{fmt(r['nodes_per_ray']) if 'nodes_per_ray' in r else ''} | {fmt(r['frame_ms'])} | "
                         f"{ratio(r, off, 'frame_ms')} | {fmt(r['mad'])} | {ratio(r, exact, 'mad')} | "
                         f"{fmt(r['mad_accumulated']) if 'mad_accumulated' in r else ''} | {ratio(r, exact, 'mad_accumulated')} |")
    return lines + [""]


def headline(rows, flip):
    """At the default configuration's error and at the lowest error nocull reaches: each method family's
    fastest configuration with at most that error."""
    key = "err_b_final_flip" if flip else "err_b_E_relmse_robust"
    out = [f"Error: (b) {'HDR-FLIP of the final image' if flip else 'robust relMSE of E'}. Time: the whole frame's ms "
           "(module ms in brackets), medians, llvmpipe. Fastest: the configuration with the lowest frame time whose "
           "error is at most the target.", "",
           "| scene | target | target error | fastest SLC (tiled / splat / clustered) | ms | fastest nocull | ms | "
           "fastest reference | ms | nocull / SLC | reference / SLC |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for scene in sorted({r["scene"] for r in rows}):
        sub = [r for r in rows if r["scene"] == scene and r.get(key) is not None]
        default = [r for r in default_rows(sub) if r["method"] == "tiled"]
        nocull = [r for r in sub if r["method"] == "nocull"]
        targets = []
        if default:
            targets.append(("default tiled configuration", default[0][key]))
        if nocull:
            targets.append(("lowest error nocull reaches", min(r[key] for r in nocull)))
        for name, target in targets:
            def fastest(methods):
                c = [r for r in sub if (culls(r) if methods is None else r["method"] in methods) and r[key] <= target * (1 + 1e-9)]
                return min(c, key=lambda r: r["frame_ms"]) if c else None
            s, n, ref = fastest(None), fastest(("nocull",)), fastest(("reference",))  # None: every culling method
            cell = lambda r: (f"{label(r)}, {r['sites']} sites, error {fmt(r[key])}",
                              f"{fmt(r['frame_ms'])} ({fmt(r['module_ms'])})") if r else ("none at this error", "n/a")
            ratio = lambda a, b: fmt(a["frame_ms"] / b["frame_ms"]) if a and b else "n/a"
            out.append(f"| {os.path.basename(scene)} | {name} | {fmt(target)} | {cell(s)[0]} | {cell(s)[1]} | {cell(n)[0]} | "
                       f"{cell(n)[1]} | {cell(ref)[0]} | {cell(ref)[1]} | {ratio(n, s)} | {ratio(ref, s)} |")
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results")
    ap.add_argument("report")
    ap.add_argument("--no-flip", action="store_true")
    args = ap.parse_args()
    rows = load(args.results)
    if not rows:
        sys.exit(f"bench_report: {args.results}: no rows")
    base = os.path.dirname(os.path.abspath(args.results))
    flip = not args.no_flip
    if flip:
        add_flip(rows, base)
        save(args.results, rows)
    os.makedirs(args.report, exist_ok=True)
    plot_files = plots(rows, args.report, flip)
    text = markdown(rows, flip, plot_files)
    # slc_bench --temporal's rows, where bench.py wrote them beside the results.
    temporal_path = os.path.join(base, "temporal.jsonl")
    if os.path.exists(temporal_path):
        trows = load(temporal_path)
        if trows:
            temporal_files = temporal_plots(trows, args.report)
            plot_files += temporal_files
            text += "\n" + "\n".join(temporal_markdown(trows, temporal_files))
    # slc_bench --visibility-curve's rows, likewise.
    visibility_path = os.path.join(base, "visibility.jsonl")
    if os.path.exists(visibility_path):
        vrows = load(visibility_path)
        if vrows:
            text += "\n" + "\n".join(visibility_markdown(vrows))
    with open(os.path.join(args.report, "BENCHMARKS.md"), "w") as f:
        f.write(text)
    print(f"bench_report: wrote {os.path.join(args.report, 'BENCHMARKS.md')} and {len(plot_files)} plots")


if __name__ == "__main__":
    try:
        main()
    except (OSError, ValueError, KeyError, UnicodeDecodeError) as e:
        # A missing or broken input: one line naming it (argparse's usage errors exit 2 before this).
        sys.exit(f"bench_report: error: {e}")
