#!/usr/bin/env bash
# Builds and runs the package-2 benchmarks; writes benchmark/RESULTS-upper-bound.md.
#   bash benchmark/run_upper_bound.sh
set -euo pipefail
cd "$(dirname "$0")/.."
source benchmark/common.sh
build_target upper_bound_benchmark
build_target divsep_cli
out=benchmark/RESULTS-upper-bound.md
{
  results_header "Upper bound benchmarks (package 2, exact)" "bash benchmark/run_upper_bound.sh"
  echo "## Convex decomposition of box - A (constrained triangulation, then the Hertel-Mehlhorn merge)"
  echo
  echo "The box: the plan's square around A and B (\`planning_box_2\`, margin 0; the ice block itself for POLYGON input). Grid width w (the manual, \"Transit squares and the grid\"): half the"
  echo "smallest axis-aligned transit square on the spanning tree that maximises it, relative to the box side, for the"
  echo "triangles alone and for the merged cells; seconds: decomposition, transit squares and grid (merged)."
  echo
  echo "| shape | edges of A | triangles | convex cells | full | empty | w / side (triangles) | w / side (merged) | gain | seconds |"
  echo "|---|---|---|---|---|---|---|---|---|---|"
  build/bin/upper_bound_benchmark decomposition examples/data/{cavity,spiral,dumbbell,four_notch,mammoth}.wkt examples/data/real/*.wkt
  echo
  build/bin/upper_bound_benchmark figure examples/data/mammoth.wkt doc/figures/mammoth-decomposition.svg
  echo
  echo "## The complete plan (upper_bound_2: the paper's Algorithm 1, exact, verified)"
  echo
  echo "\`build/bin/upper_bound_benchmark plan FILE...\`: convex polygons of box - A; grid widths relative to the box side"
  echo "(each polygon's grid: the smallest axis-aligned transit square on its way to the exit; smallest - largest);"
  echo "components (= pieces here, one per grid cell and full polygon, cut along the transit square); moves; seconds:"
  echo "decomposition, planning (transit squares, grid, components, moves), exact verification (verify_plan_2, which"
  echo "must accept the plan), total; the paper's Table II (components; decomposition + planning seconds) where it"
  echo "has the shape. Our reconstructions of the paper's shapes are not its exact coordinates."
  echo
  echo "| shape | convex polygons | w / side | components | pieces | moves | decomposition s | planning s | verification s | total s | verified | paper: components | paper: seconds | peak MiB |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
  for n in 3 4 5 6 7 8; do build/bin/divsep generate leaves $n -o build/leaves$n.wkt > /dev/null; done
  for f in examples/data/{cavity,spiral,dumbbell,four_notch,mammoth}.wkt examples/data/real/*.wkt build/leaves{3,4,5,6,7,8}.wkt; do
    build/bin/upper_bound_benchmark plan "$f" # one process each: the peak memory is the shape's own
  done
  echo
  echo "## Fewer pieces: grouped grid cells (the paper's Algorithm 2) and directional peeling"
  echo
  echo "\`build/bin/upper_bound_benchmark grouping FILE\`: pieces without grouping (the grid plan above); with the paper's"
  echo "Algorithm 2 (\`--grouping paper\`: cells of the paper's single grid moved in 4-connected groups, out along a cardinal"
  echo "direction or into cleared cells and on as what cleared them; pieces = grouped pieces in rounds + grid components of"
  echo "the cells never moved); with peeling (\`--grouping peel\`: connected regions that leave along one direction at once,"
  echo "greedily over the 16 cardinal, diagonal and (2, 1) directions and up to 64 of A's edge directions and normals (where"
  echo "that takes all of B, again from the 8 next best first peels: the run of fewest pieces, before and after merging), then"
  echo "grouped cells with multi-step paths if that makes fewer pieces, then the grid plan: regions in peels + grouped"
  echo "pieces + grid components); both followed by merging (a piece merges into an adjacent one it can follow, or the two leave together by a new way: one of 16 straight directions, the later one's moves, or at the later one's time, the earlier waiting; or along their union's escape path among A; the"
  echo "counts before merging, then how many pieces merged away; pieces = connected regions after merging);"
  echo "with path peeling (\`--grouping paths\`, path peeling for at most 5 s after the same peels, then cell escapes for at most 5 s, on 2 threads (where the path pieces became smaller than the cells, the cell escapes also from there, the plan of fewer pieces kept): the \`paths\` plan's own"
  echo "count; where it has fewer pieces than \`peel\`: peel regions + pieces along paths + cell escapes + grouped + grid components;"
  echo "\"stopped\": the 5 s ended path peeling or the cell escapes, the plan then depends on the machine's speed);"
  echo "the best (what \`--grouping best\`, the default, keeps); the paper's Table II; our exact lower bound (package 1, strong model, K = 3); best / lower; seconds of"
  echo "each plan including its exact verification (the grouped ones include the plan without grouping they start from; \`paths\` the \`peel\` plan it makes too); all verified."
  echo
  echo "| shape | none | paper | peel | paths | best | paper's Table II | lower bound | best / lower | none s | paper s | peel s | paths s | verified |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
  for f in examples/data/{cavity,spiral,dumbbell,four_notch,mammoth}.wkt examples/data/real/*.wkt build/leaves{3,4,5,6,7,8}.wkt; do
    build/bin/upper_bound_benchmark grouping "$f"
  done
  echo
  build/bin/divsep upper-bound examples/data/mammoth.wkt --grouping none --svg doc/figures/mammoth-pieces.svg > /dev/null 2>&1
  build/bin/divsep upper-bound examples/data/mammoth.wkt --grouping peel --svg doc/figures/mammoth-peeled.svg > /dev/null 2>&1
  build/bin/divsep upper-bound examples/data/mammoth.wkt --grouping paper --svg doc/figures/mammoth-grouped.svg > /dev/null 2>&1
  build/bin/divsep upper-bound examples/data/spiral.wkt --grouping paper --svg doc/figures/spiral-grouped.svg --animate doc/figures/spiral-grouped-plan.svg > /dev/null 2>&1
  build/bin/divsep upper-bound examples/data/cavity.wkt --grouping none --svg doc/figures/cavity-pieces.svg --animate doc/figures/cavity-plan.svg > /dev/null 2>&1
  build/bin/divsep upper-bound examples/data/spiral.wkt --grouping peel --animate doc/figures/spiral-peeled-plan.svg > /dev/null 2>&1
  echo "figures: doc/figures/mammoth-pieces.svg, doc/figures/mammoth-peeled.svg, doc/figures/mammoth-grouped.svg,"
  echo "doc/figures/spiral-grouped.svg, doc/figures/cavity-pieces.svg, doc/figures/cavity-plan.svg,"
  echo "doc/figures/spiral-peeled-plan.svg and doc/figures/spiral-grouped-plan.svg (animations)"
  echo
  echo "## The exact plan verifier on large synthetic plans"
  echo
  echo "Synthetic valid plans (\`build/bin/upper_bound_benchmark verify W H S\`): A = [0, W] x [0, 1] on a slab of ice"
  echo "[0, W] x [-H, 0] cut into W x H unit squares, each leaving downwards in S steps, row by row from the"
  echo "bottom. Every check of verify_plan_2 runs (tiling, every swept region against A and the pieces still"
  echo "present, every piece gone); neighbouring squares touch along edges, so the exact predicates meet"
  echo "degenerate (zero) orientations all the time. The reversed plan lets the top row leave first, through"
  echo "the squares below: the verifier must reject its first move."
  echo
  echo "| plan | pieces | moves | build s | verify s | valid | peak MiB |"
  echo "|---|---|---|---|---|---|---|"
  for args in "10 10 1" "30 30 3" "100 100 1" "100 100 10" "100 100 10 reversed"; do
    build/bin/upper_bound_benchmark verify $args
  done
} | tee "$out"
