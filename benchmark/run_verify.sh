#!/usr/bin/env bash
# Builds and runs the verifier benchmark; writes benchmark/RESULTS-verify.md.
#   bash benchmark/run_verify.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build --target verify_benchmark > /dev/null
out=benchmark/RESULTS-verify.md
{
  echo "# Plan verifier benchmark (package 2, exact)"
  echo
  echo "Produced by \`bash benchmark/run_verify.sh\` on $(nproc) cores, $(date -u +%Y-%m-%d)."
  echo "CPU: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')."
  echo
  echo "Synthetic valid plans (\`build/bin/verify_benchmark W H S\`): A = [0, W] x [0, 1] on a slab of ice"
  echo "[0, W] x [-H, 0] cut into W x H unit squares, each leaving downwards in S steps, row by row from the"
  echo "bottom. Every check of verify_plan_2 runs (tiling, every swept region against A and the pieces still"
  echo "present, every piece gone); neighbouring squares touch along edges, so the exact predicates meet"
  echo "degenerate (zero) orientations all the time. The reversed plan lets the top row leave first, through"
  echo "the squares below: the verifier must reject its first move."
  echo
  echo "| plan | pieces | moves | build s | verify s | valid | peak MiB |"
  echo "|---|---|---|---|---|---|---|"
  for args in "10 10 1" "30 30 3" "100 100 1" "100 100 10" "100 100 10 reversed"; do
    build/bin/verify_benchmark $args
  done
} | tee "$out"
