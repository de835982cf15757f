#!/usr/bin/env bash
# Builds and runs the exactness benchmark; writes benchmark/RESULTS-exactness.md and the figure
# doc/figures/float-failure.svg (the first float set that claims a contact it cannot free).
#   bash benchmark/run_exactness.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build --target exactness_benchmark > /dev/null
out=benchmark/RESULTS-exactness.md
start=$(date +%s)
{
  echo "# Exactness benchmark: the paper's floating-point lower bound against the exact one"
  echo
  echo "Produced by \`bash benchmark/run_exactness.sh\` on $(nproc) cores, $(date -u +%Y-%m-%d)."
  echo "CPU: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')."
  echo
  build/bin/exactness_benchmark examples/data --figure doc/figures/float-failure.svg
} | tee "$out"
echo >> "$out"
echo "Wall time of the whole run: $(( $(date +%s) - start )) s." | tee -a "$out"
