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

# The exactness benchmark's modes a user runs, as tests: --generate writes the adversarial
# families as WKT files that divsep reads; --input judges the baselines on given files
# (float_pairwise too high on one member, too low on another).
if(DIVSEP_BUILD_TESTS AND TARGET divsep_cli)
  set(check ${PROJECT_SOURCE_DIR}/test/cli/check_command.cmake)
  set(exactness $<TARGET_FILE:exactness_benchmark>)
  set(adv ${CMAKE_CURRENT_BINARY_DIR}/adversarial)
  add_test(NAME exactness_generate COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${exactness}@@--generate@@${adv}" -DEXPECT_CODE=0
           "-DEXPECT_FILES=${adv}/concurrent_slits_2.wkt@@${adv}/near_concurrent_slits_0.wkt@@${adv}/parallel_notches_0.wkt"
           -P ${check})
  set_tests_properties(exactness_generate PROPERTIES FIXTURES_SETUP adversarial_wkt)
  add_test(NAME exactness_input COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=${exactness}@@--input@@${adv}/concurrent_slits_2.wkt@@${adv}/near_concurrent_slits_0.wkt" -DEXPECT_CODE=0
           "-DSTDOUT_MATCH=concurrent_slits_2\\.wkt \\| 33 \\| 2 \\| [0-9]+ \\| [0-9.]+ \\| 3 \\*\\*too high\\*\\*.*near_concurrent_slits_0\\.wkt \\| 33 \\| 3 \\| [0-9]+ \\| [0-9.]+ \\| 2 too low"
           -P ${check})
  add_test(NAME exactness_input_read_by_divsep COMMAND ${CMAKE_COMMAND}
           "-DCOMMAND=$<TARGET_FILE:divsep_cli>@@lower-bound@@${adv}/near_concurrent_slits_0.wkt" -DEXPECT_CODE=0
           "-DSTDOUT_MATCH=lower bound: 3 \\(exact minimum" -P ${check})
  set_tests_properties(exactness_input exactness_input_read_by_divsep PROPERTIES FIXTURES_REQUIRED adversarial_wkt)
  add_test(NAME exactness_input_missing COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${exactness}@@--input@@${adv}/no_such_file.wkt"
           -DEXPECT_CODE=1 -DONE_LINE_STDERR=ON "-DSTDERR_MATCH=cannot open" -P ${check})
  add_test(NAME exactness_usage COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${exactness}@@--bogus" -DEXPECT_CODE=2 -P ${check})
endif()
