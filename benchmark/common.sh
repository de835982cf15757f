# Shared by the benchmark scripts (sourced, from the project root).
# build_target T: configures build/ (Release) and builds target T.
build_target() {
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > /dev/null
  cmake --build build --target "$1" > /dev/null
}
# results_header TITLE COMMAND: the title and provenance lines of a RESULTS file.
results_header() {
  echo "# $1"
  echo
  echo "Produced by \`$2\` on $(nproc) cores, $(date -u +%Y-%m-%d)."
  echo "CPU: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')."
  echo
}
