#!/usr/bin/env bash
# Builds and runs the lower-bound benchmark; writes benchmark/RESULTS-lower-bound.md.
#   bash benchmark/run_lower_bound.sh [MAX_EDGES]      (default 1024)
set -euo pipefail
cd "$(dirname "$0")/.."
max=${1:-1024}
source benchmark/common.sh
build_target lower_bound_benchmark
out=benchmark/RESULTS-lower-bound.md
{
  results_header "Lower bound benchmark (graphical and linear-algebraic methods, exact)" "bash benchmark/run_lower_bound.sh $max"
  echo "Columns up to 'seconds': the graphical method (Normal_line_walk_2). The 'algebraic' columns: the same"
  echo "instance by the linear-algebraic method (Twist_cone_arrangement_2, vertices on the sphere), and whether"
  echo "both found the same maximal sets and the same bound. Seconds: whole computation to the certified bound."
  echo "'distinct sets': of all candidate motions, from a run without the line walk's local dominance test"
  echo "(which drops most non-maximal sets before they are counted)."
  echo
  build/bin/lower_bound_benchmark table examples/data
  echo
  echo "## Graphical against algebraic by size: random star-shaped polygons in ice (seed 1), strong model, K = 3"
  echo
  echo "Seconds of each candidate engine from the contact points to the maximal sets (arrangement construction"
  echo "included): lines (the default: the line walk with its local dominance test), lines with the global"
  echo "dominance filter instead, and arrangement are the graphical method, cones and pairs (the paper's"
  echo "Algorithm 2, only up to 128 edges) the algebraic one. The set cover does not depend on the engine: solved"
  echo "once (cover s, time limit 60 s), total s is the whole run with the default engine (lines)."
  echo
  echo "| edges | contacts | maximal sets | lower bound | lines s | lines, global filter s | arrangement s | cones s | pairs s | plane vertices | sphere vertices | same sets | cover s | total s |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
  for n in 16 32 64 128 256; do
    build/bin/lower_bound_benchmark methods "$n" 1
  done
  echo
  echo "## Set cover: our branch and bound against GLPK's MIP solver (CGAL::GLPK_mixed_integer_program_traits)"
  echo
  build/bin/lower_bound_benchmark cover-compare examples/data/mammoth.wkt examples/data/four_notch.wkt \
    examples/data/real/mammoth.wkt examples/data/real/canada_mainland.wkt examples/data/real/scorpion.wkt examples/data/real/italy.wkt
  echo
  echo "## Scaling: random star-shaped polygons in ice (seed 1), strong model, K = 3, cover time limit 60 s"
  echo
  echo "Each size runs in its own process, so the peak memory is that of one instance. 'best cover': the"
  echo "smallest cover found (the minimum when exact). 'bound proven at s': from the start until the lower"
  echo "bound had its final value (the search may go on to the time limit for a smaller cover or a proof)."
  echo
  echo "| edges | contacts | normal lines | arrangement vertices | candidate motions | maximal sets | lower bound | best cover | proven by | cover timed out | candidates s | LP s | bound proven at s | cover s | total s | peak MiB |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
  n=16
  while [ "$n" -le "$max" ]; do
    build/bin/lower_bound_benchmark scaling "$n" 1 60
    n=$((n * 2))
  done
  if [ "$max" -ge 1024 ]; then
    echo
    echo "The 1024-edge star again with a cover time limit of 45 s, so that the whole run stays within 60 s:"
    echo
    echo "| edges | contacts | normal lines | arrangement vertices | candidate motions | maximal sets | lower bound | best cover | proven by | cover timed out | candidates s | LP s | bound proven at s | cover s | total s | peak MiB |"
    echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
    build/bin/lower_bound_benchmark scaling 1024 1 45
  fi
} | tee "$out"
