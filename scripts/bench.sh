#!/usr/bin/env bash
# The benchmark suite, one command: installs what is missing, builds slc_bench, runs the sweeps
# (scripts/bench.py: the full set, 22-24 minutes on a 2-core llvmpipe machine, or --quick, under one)
# and the report (scripts/bench_report.py: HDR-FLIP, plots, BENCHMARKS.md).
#
#   scripts/bench.sh [--quick] [--out DIR] [--help]
#
# DIR defaults to report/ (the full set; its BENCHMARKS.md, plots and data/results.jsonl are committed)
# and to build/bench-quick/ for --quick. FLIP comes from flip-evaluator (PyPI) in a virtual environment
# under build/ that also sees Debian's python3-matplotlib; the first run creates it (needs PyPI).
set -euo pipefail
source "$(dirname "$0")/setup.sh"

quick=0
out=""
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --out) [ $# -ge 2 ] || { echo "bench: --out needs a folder" >&2; exit 2; }; out="$2"; shift ;;
    -h|--help)
      echo "usage: scripts/bench.sh [--quick] [--out DIR]"
      echo "  the benchmark suite: builds slc_bench, runs the sweeps (scripts/bench.py) and the report"
      echo "  (scripts/bench_report.py); --quick: the small set, in under a minute; DIR: report/ by default"
      echo "  (build/bench-quick/ with --quick)"
      exit 0 ;;
    *) echo "bench: unknown option '$1' (expected --quick, --out DIR or --help)" >&2; exit 2 ;;
  esac
  shift
done
if [ -z "$out" ]; then
  if [ "$quick" = 1 ]; then out="$SLC_BUILD_DIR/bench-quick"; else out="$SLC_ROOT/report"; fi
fi

slc_install_packages
slc_build_targets slc_bench

# Debian's Python: its python3-matplotlib is what the report plots with.
venv="$SLC_BUILD_DIR/bench-venv"
if [ ! -x "$venv/bin/python" ] || ! "$venv/bin/python" -c "import flip_evaluator, matplotlib" 2>/dev/null; then
  echo "bench: creating $venv (flip-evaluator from PyPI)"
  rm -rf "$venv"
  /usr/bin/python3 -m venv --system-site-packages "$venv"
  "$venv/bin/pip" install --quiet "flip-evaluator==1.7" || {
    echo "bench: could not install flip-evaluator from PyPI into $venv" >&2; exit 1; }
fi

commit="$(git -C "$SLC_ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown)"
if [ -n "$(git -C "$SLC_ROOT" status --porcelain --untracked-files=no 2>/dev/null)" ]; then commit="$commit-dirty"; fi
mode=()
[ "$quick" = 1 ] && mode=(--quick)
"$venv/bin/python" "$SLC_ROOT/scripts/bench.py" run --bench "$SLC_BUILD_DIR/samples/slc_bench" --out "$out" \
  --commit "$commit" "${mode[@]}"
"$venv/bin/python" "$SLC_ROOT/scripts/bench_report.py" "$out/data/results.jsonl" "$out"
echo "bench: report:  $out/BENCHMARKS.md"
echo "bench: plots:   $out/plots/"
echo "bench: results: $out/data/results.jsonl"
