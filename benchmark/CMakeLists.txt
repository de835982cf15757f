# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmarks are programs, not tests: run them with benchmark/run_lower_bound.sh and
# benchmark/run_exactness.sh and
# benchmark/run_upper_bound.sh.
add_executable(lower_bound_benchmark lower_bound_benchmark.cpp)
set_target_properties(lower_bound_benchmark PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(lower_bound_benchmark PRIVATE divsep::divsep divsep_warnings)

# floating-point baselines judged exactly: benchmark/run_exactness.sh
add_executable(exactness_benchmark exactness_benchmark.cpp)
set_target_properties(exactness_benchmark PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(exactness_benchmark PRIVATE divsep::divsep divsep_float_baselines divsep_warnings)

# package 2: the convex decomposition and the exact plan verifier: benchmark/run_upper_bound.sh
add_executable(upper_bound_benchmark upper_bound_benchmark.cpp)
set_target_properties(upper_bound_benchmark PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(upper_bound_benchmark PRIVATE divsep::divsep divsep_warnings)
