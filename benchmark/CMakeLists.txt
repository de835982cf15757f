# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmarks arrive with the lower-bound and upper-bound packages.
