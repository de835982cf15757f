#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The figures of the lower-bound manual (doc/figures/), made by divsep itself. The upper-bound
# figures are made by benchmark/run_upper_bound.sh, the float-failure figure by
# benchmark/run_exactness.sh. Run from the root of the repository after building divsep_cli.
set -euo pipefail
cd "$(dirname "$0")/.."
D=build/bin/divsep
$D info examples/data/mammoth.wkt --svg doc/figures/mammoth-instance.svg > /dev/null
$D lower-bound examples/data/mammoth.wkt --svg doc/figures/mammoth-lower-bound.svg > /dev/null
$D lower-bound examples/data/four_notch.wkt --method algebraic --sphere-svg doc/figures/four_notch-sphere.svg > /dev/null
echo "figures: doc/figures/mammoth-instance.svg, doc/figures/mammoth-lower-bound.svg, doc/figures/four_notch-sphere.svg"
