# SPDX-License-Identifier: GPL-3.0-or-later
# Fuzz targets (libFuzzer entry points) and the deterministic replay of their corpora.
#
# CTest replays every file of corpus/<target>/ through its target with replay_corpus (a plain
# main(), no random fuzzing), built with the sanitizers when the compiler has them. To fuzz for
# real, configure with clang and -DDIVSEP_BUILD_FUZZERS=ON, then e.g.
#   build/test/fuzz/fuzz_plan -dict=test/fuzz/plan.dict test/fuzz/corpus/plan
# and add every input that ever failed to the corpus.

add_executable(replay_corpus replay_corpus.cpp)
target_link_libraries(replay_corpus PRIVATE divsep::divsep divsep_warnings)
divsep_sanitize(replay_corpus)
foreach(target wkt number plan)
  add_test(NAME fuzz_replay_${target} COMMAND replay_corpus ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  set_tests_properties(fuzz_replay_${target} PROPERTIES PASS_REGULAR_EXPRESSION "inputs of ${target} replayed")
endforeach()

option(DIVSEP_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
if(DIVSEP_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DIVSEP_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  foreach(target wkt number plan)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE divsep::divsep)
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()
