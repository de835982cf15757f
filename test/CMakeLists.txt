# SPDX-License-Identifier: GPL-3.0-or-later
find_package(Catch2 2 REQUIRED)

# Catch2's main is compiled once; each test program is one translation unit (CGAL on Epeck is
# expensive to compile: keep their number small).
add_library(divsep_catch_main OBJECT catch_main.cpp)
target_link_libraries(divsep_catch_main PUBLIC Catch2::Catch2)

set(DIVSEP_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

function(divsep_add_test name source)
  add_executable(${name} ${source} $<TARGET_OBJECTS:divsep_catch_main>)
  target_link_libraries(${name} PRIVATE divsep::divsep Catch2::Catch2 divsep_warnings)
  target_compile_definitions(${name} PRIVATE DIVSEP_DATA_DIR="${DIVSEP_DATA_DIR}" DIVSEP_TEST_DATA="${DIVSEP_TEST_DATA}")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

# AddressSanitizer and UndefinedBehaviorSanitizer (float-to-integer overflow included), for the
# programs that take hostile input: the fuzz corpora's replay and the hostile-plan tests. Every
# report is fatal. The vptr check is off: CGAL 5.5's arrangement iterators downcast their DCEL
# records (Arrangement_2_iterators.h, line 340), which it reports on every Boolean set operation.
include(CheckCXXSourceCompiles)
set(DIVSEP_SANITIZER_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize=vptr -fno-sanitize-recover=all -fno-omit-frame-pointer)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=address,undefined,float-cast-overflow")
set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=address,undefined,float-cast-overflow")
check_cxx_source_compiles("int main() { return 0; }" DIVSEP_HAS_SANITIZERS)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
option(DIVSEP_SANITIZE "Build the hostile-input tests with the sanitizers" ${DIVSEP_HAS_SANITIZERS})
function(divsep_sanitize target)
  if(DIVSEP_SANITIZE)
    # (-Wmaybe-uninitialized: false alarms inside CGAL that only the instrumented build shows)
    target_compile_options(${target} PRIVATE ${DIVSEP_SANITIZER_FLAGS} -Wno-maybe-uninitialized)
    target_link_options(${target} PRIVATE ${DIVSEP_SANITIZER_FLAGS})
  endif()
endfunction()

divsep_add_test(test_input_model Separation_lower_bound_2/test_input_model.cpp)
divsep_add_test(test_lower_bound Separation_lower_bound_2/test_lower_bound.cpp)
target_link_libraries(test_lower_bound PRIVATE divsep_float_baselines)
divsep_add_test(test_algebraic Separation_lower_bound_2/test_algebraic.cpp)
divsep_add_test(test_verify Disassembly_planning_2/test_verify.cpp)
divsep_add_test(test_verify_hostile Disassembly_planning_2/test_verify_hostile.cpp)
divsep_sanitize(test_verify_hostile)
add_subdirectory(fuzz)

# --- example programs ---
add_test(NAME example_contacts_2 COMMAND contacts_2)
set_tests_properties(example_contacts_2 PROPERTIES
  PASS_REGULAR_EXPRESSION "A has 64 vertices, 64 contact segments, [0-9]+ contact points")

add_test(NAME example_lower_bound_2 COMMAND lower_bound_2)
set_tests_properties(example_lower_bound_2 PROPERTIES PASS_REGULAR_EXPRESSION "needs at least [0-9]+ pieces .*certificate valid")

# the four-notch shape of Fig. 6(a): four pieces (Theorem 3), by the algebraic method
add_test(NAME example_algebraic_lower_bound_2 COMMAND algebraic_lower_bound_2)
set_tests_properties(example_algebraic_lower_bound_2 PROPERTIES
  PASS_REGULAR_EXPRESSION "great circles, [0-9]+ vertices on the sphere; B needs at least [4-9] pieces, certificate valid")

# package 2 on the mammoth: a verified plan (the example exits 1 if the verifier rejects it)
add_test(NAME example_upper_bound_2 COMMAND upper_bound_2)
set_tests_properties(example_upper_bound_2 PROPERTIES
  PASS_REGULAR_EXPRESSION "([0-9]+ convex polygons, [0-9]+ transit squares, grid width [0-9]+(/[0-9]+)?|no grid plan: the stages before it took all of B)\ngrouping (none|paper|peel|paths) .[0-9]+ pieces without.\nupper bound [0-9]+ pieces, [0-9]+ moves, valid: yes")

# one piece of the cavity's pocket: its path out in at least two moves, valid (else exit 1)
add_test(NAME example_escape_path_2 COMMAND escape_path_2)
set_tests_properties(example_escape_path_2 PROPERTIES
  PASS_REGULAR_EXPRESSION "[0-9]+ forbidden convex regions, [0-9]+ free triangles\nescape path: \\(0 0\\)( \\([^)]+\\))( \\([^)]+\\))+\n[2-9] moves, valid: yes")

# --- the package: install, then find_package(divsep) from a project of its own ---
add_test(NAME package_install_and_find COMMAND ${CMAKE_COMMAND}
  -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_check
  "-DGENERATOR=${CMAKE_GENERATOR}" "-DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}" "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
  -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install/consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.cmake)

# --- the manual: Doxygen without a warning (every public entity documented, every \ref resolved) ---
if(TARGET doc)
  add_test(NAME manual_without_warnings COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE}
    -DDOXYFILE=${PROJECT_BINARY_DIR}/Doxyfile -DLOG=${PROJECT_BINARY_DIR}/doc/warnings.log -DOUT_DIR=${PROJECT_BINARY_DIR}/doc
    -P ${CMAKE_CURRENT_SOURCE_DIR}/doc/check_doc.cmake)
  set_tests_properties(manual_without_warnings PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()

# --- the command line: exit codes and messages ---
set(DIVSEP $<TARGET_FILE:divsep_cli>)
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/cli_out)

function(divsep_cli_test name code)
  # remaining arguments: extra -D definitions for check_command.cmake, then "--", then the divsep arguments
  set(defs)
  set(cmd)
  set(seen_sep OFF)
  foreach(a IN LISTS ARGN)
    if(a STREQUAL "--")
      set(seen_sep ON)
    elseif(seen_sep)
      list(APPEND cmd ${a})
    else()
      list(APPEND defs ${a})
    endif()
  endforeach()
  string(REPLACE ";" "@@" cmd_arg "${DIVSEP};${cmd}")
  add_test(NAME cli_${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${cmd_arg}" -DEXPECT_CODE=${code} ${defs}
           -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_command.cmake)
endfunction()

divsep_cli_test(help 0 "-DSTDOUT_MATCH=Commands.*upper-bound IN.wkt.*4 a limit" -- --help)
divsep_cli_test(version 0 -DSTDOUT_MATCH=divsep -- --version)
divsep_cli_test(no_arguments 2 -- )
divsep_cli_test(unknown_command 2 -DONE_LINE_STDERR=ON -DSTDERR_MATCH=unknown -- frobnicate)
divsep_cli_test(info_help 0 -DSTDOUT_MATCH=points-per-edge -- info --help)
divsep_cli_test(info_no_input 2 -DONE_LINE_STDERR=ON -- info)
divsep_cli_test(info_unknown_option 2 -DONE_LINE_STDERR=ON -- info ${DIVSEP_DATA_DIR}/cavity.wkt --bogus)
divsep_cli_test(info_bad_k 2 -DONE_LINE_STDERR=ON -- info ${DIVSEP_DATA_DIR}/cavity.wkt --points-per-edge 1)
divsep_cli_test(info_bad_k_text 2 -DONE_LINE_STDERR=ON -- info ${DIVSEP_DATA_DIR}/cavity.wkt --points-per-edge three)
divsep_cli_test(info_bad_model 2 -DONE_LINE_STDERR=ON -- info ${DIVSEP_DATA_DIR}/cavity.wkt --vertex-model weak)
divsep_cli_test(info_bad_margin 2 -DONE_LINE_STDERR=ON -- info ${DIVSEP_DATA_DIR}/cavity.wkt --margin -1)
divsep_cli_test(info_missing_file 1 -DONE_LINE_STDERR=ON -DSTDERR_MATCH=cannot.open -- info ${DIVSEP_TEST_DATA}/no_such_file.wkt)
divsep_cli_test(info_cavity 0 "-DSTDOUT_MATCH=22 = 20 edge \\+ 0 convex \\+ 2 concave" -- info ${DIVSEP_DATA_DIR}/cavity.wkt)
divsep_cli_test(info_cavity_paper 0 "-DSTDOUT_MATCH=16 = 8 edge \\+ 6 convex \\+ 2 concave" -- info ${DIVSEP_DATA_DIR}/cavity.wkt --vertex-model paper)
divsep_cli_test(info_cavity_k5 0 "-DSTDOUT_MATCH=38 = 36 edge \\+ 0 convex \\+ 2 concave" -- info ${DIVSEP_DATA_DIR}/cavity.wkt -k 5)
divsep_cli_test(info_mammoth_files 0 "-DEXPECT_FILES=${OUT}/mammoth.svg@@${OUT}/mammoth.json"
  -- info ${DIVSEP_DATA_DIR}/mammoth.wkt --svg ${OUT}/mammoth.svg --json ${OUT}/mammoth.json --list)
divsep_cli_test(generate_help 0 -DSTDOUT_MATCH=opening -- generate --help)
divsep_cli_test(generate_leaves 0 -DSTDOUT_MATCH=^POLYGON -- generate leaves 5)
divsep_cli_test(generate_leaves_file 0 "-DEXPECT_FILES=${OUT}/leaves7.wkt" -- generate leaves 7 --opening 20 -o ${OUT}/leaves7.wkt)
divsep_cli_test(generate_unknown_family 2 -DONE_LINE_STDERR=ON -- generate petals 5)
divsep_cli_test(generate_no_n 2 -DONE_LINE_STDERR=ON -- generate leaves)
divsep_cli_test(generate_bad_n 2 -DONE_LINE_STDERR=ON -- generate leaves 1)
divsep_cli_test(generate_too_wide 2 -DONE_LINE_STDERR=ON -DSTDERR_MATCH=opening -- generate leaves 5 --opening 72)
# the generated file is a valid instance with 7 concave notch tips
divsep_cli_test(info_generated 0 "-DSTDOUT_MATCH=\\+ 7 concave" -- info ${OUT}/leaves7.wkt)
set_tests_properties(cli_info_generated PROPERTIES DEPENDS cli_generate_leaves_file)

divsep_cli_test(lower_bound_help 0 -DSTDOUT_MATCH=cover -- lower-bound --help)
divsep_cli_test(lower_bound_no_input 2 -DONE_LINE_STDERR=ON -- lower-bound)
divsep_cli_test(lower_bound_bad_cover 2 -DONE_LINE_STDERR=ON -- lower-bound ${DIVSEP_DATA_DIR}/cavity.wkt --cover best)
divsep_cli_test(lower_bound_bad_method 2 -DONE_LINE_STDERR=ON -- lower-bound ${DIVSEP_DATA_DIR}/cavity.wkt --method magic)
divsep_cli_test(lower_bound_bad_time 2 -DONE_LINE_STDERR=ON -- lower-bound ${DIVSEP_DATA_DIR}/cavity.wkt --time-limit -1)
divsep_cli_test(lower_bound_bad_input 1 -DSTDERR_MATCH=overlap -- lower-bound ${DIVSEP_TEST_DATA}/bad/overlap.wkt)
# Fig. 6(a): four notches need at least four pieces (Theorem 3)
divsep_cli_test(lower_bound_four_notch 0 "-DSTDOUT_MATCH=lower bound: [4-9]" -- lower-bound ${DIVSEP_DATA_DIR}/four_notch.wkt)
divsep_cli_test(lower_bound_engine_arrangement 0 "-DSTDOUT_MATCH=lower bound: [4-9]" -- lower-bound ${DIVSEP_DATA_DIR}/four_notch.wkt --engine arrangement)
divsep_cli_test(lower_bound_bad_engine 2 -DONE_LINE_STDERR=ON -- lower-bound ${DIVSEP_DATA_DIR}/cavity.wkt --engine magic)
divsep_cli_test(lower_bound_algebraic 0 "-DSTDOUT_MATCH=method: algebraic \\(engine cones\\).*lower bound: [4-9]"
  -- lower-bound ${DIVSEP_DATA_DIR}/four_notch.wkt --method algebraic)
divsep_cli_test(lower_bound_algebraic_pairs 0 "-DSTDOUT_MATCH=engine pairs.*lower bound: [4-9]"
  -- lower-bound ${DIVSEP_DATA_DIR}/four_notch.wkt --method algebraic --engine pairs)
divsep_cli_test(lower_bound_split 0 "-DSTDOUT_MATCH=vertex model split" -- lower-bound ${DIVSEP_DATA_DIR}/cavity.wkt --vertex-model split)
divsep_cli_test(lower_bound_engine_of_other_method 2 -DONE_LINE_STDERR=ON -DSTDERR_MATCH=belongs.to.the.graphical
  -- lower-bound ${DIVSEP_DATA_DIR}/cavity.wkt --method algebraic --engine lines)
divsep_cli_test(lower_bound_engine_of_other_method2 2 -DONE_LINE_STDERR=ON -DSTDERR_MATCH=belongs.to.the.algebraic
  -- lower-bound ${DIVSEP_DATA_DIR}/cavity.wkt --engine cones)
divsep_cli_test(lower_bound_algebraic_files 0 "-DEXPECT_FILES=${OUT}/alg.json@@${OUT}/sphere.svg"
  -- lower-bound ${DIVSEP_DATA_DIR}/mammoth.wkt --method algebraic --json ${OUT}/alg.json --sphere-svg ${OUT}/sphere.svg)
divsep_cli_test(lower_bound_greedy 0 "-DSTDOUT_MATCH=certificate: checked exactly" -- lower-bound ${DIVSEP_DATA_DIR}/spiral.wkt --cover greedy)
# the reduction (the same bound without it) and the scope of the certificate check
divsep_cli_test(lower_bound_reduced 0 "-DSTDOUT_MATCH=reduced: [0-9]+ contacts.*lower bound: 3 .exact minimum cover.*certificate: checked exactly"
  -- lower-bound ${DIVSEP_DATA_DIR}/mammoth.wkt)
divsep_cli_test(lower_bound_no_reduction 0 "-DSTDOUT_MATCH=maximal sets: [0-9]+.lower bound: 3 .exact minimum cover"
  -- lower-bound ${DIVSEP_DATA_DIR}/mammoth.wkt --no-reduction)
divsep_cli_test(lower_bound_check_bound 0 "-DSTDOUT_MATCH=lower bound: 3 .exact minimum cover.*certificate: checked exactly on the [0-9]+ contacts the bound rests on"
  -- lower-bound ${DIVSEP_DATA_DIR}/mammoth.wkt --check bound)
divsep_cli_test(lower_bound_check_word 2 -DONE_LINE_STDERR=ON "-DSTDERR_MATCH=--check must be full, bound or auto"
  -- lower-bound ${DIVSEP_DATA_DIR}/cavity.wkt --check sometimes)
# a subset of the contacts: labelled, checked, and bad counts refused
divsep_cli_test(lower_bound_max_contacts 0
  "-DSTDOUT_MATCH=contact points: 40,.*contact subset: 40 of the [0-9]+ sampled contacts.*lower bound: [1-3] .*certificate: checked exactly"
  -- lower-bound ${DIVSEP_DATA_DIR}/mammoth.wkt --max-contacts 40)
divsep_cli_test(lower_bound_grow_contacts 0
  "-DSTDOUT_MATCH=contact subset: [0-9]+ of the 163 sampled contacts, [0-9]+ rounds? .--grow-contacts.: the cover's motions free all 163, so the bound is the minimum cover of them all.*lower bound: 3 .exact minimum cover.*certificate: checked exactly"
  -- lower-bound ${DIVSEP_DATA_DIR}/mammoth.wkt --grow-contacts --max-contacts 20)
divsep_cli_test(lower_bound_grow_neighbours 0
  "-DSTDOUT_MATCH=contact subset: [0-9]+ of the 163 sampled contacts, [0-9]+ rounds? .--grow-contacts.: the cover's motions free all 163.*lower bound: 3 .exact minimum cover.*certificate: checked exactly"
  -- lower-bound ${DIVSEP_DATA_DIR}/mammoth.wkt --grow-contacts --max-contacts 20 --grow-neighbours 1)
divsep_cli_test(lower_bound_grown_unasked 0
  "-DSTDOUT_MATCH=contact subset: [0-9]+ of the 4957 sampled contacts, [0-9]+ rounds? .grown unasked above 3000 contacts; --all-contacts: all at once.: the cover's motions free all 4957, so the bound is the minimum cover of them all.*lower bound: 3 .exact minimum cover.*certificate: checked exactly"
  -- lower-bound ${DIVSEP_DATA_DIR}/real-hires/dolphin.wkt)
divsep_cli_test(lower_bound_all_contacts 0 "-DSTDOUT_MATCH=contact points: 22,.*lower bound: 2 .exact minimum cover"
  -- lower-bound ${DIVSEP_DATA_DIR}/cavity.wkt --all-contacts)
divsep_cli_test(lower_bound_all_contacts_and_subset 2 -DONE_LINE_STDERR=ON "-DSTDERR_MATCH=--all-contacts excludes --grow-contacts and --max-contacts"
  -- lower-bound ${DIVSEP_DATA_DIR}/cavity.wkt --all-contacts --max-contacts 10)
divsep_cli_test(lower_bound_bad_grow_neighbours 2 -DONE_LINE_STDERR=ON "-DSTDERR_MATCH=--grow-neighbours must be at least 0"
  -- lower-bound ${DIVSEP_DATA_DIR}/cavity.wkt --grow-contacts --grow-neighbours -1)
divsep_cli_test(lower_bound_grow_neighbours_alone 2 -DONE_LINE_STDERR=ON "-DSTDERR_MATCH=--grow-neighbours needs --grow-contacts"
  -- lower-bound ${DIVSEP_DATA_DIR}/cavity.wkt --grow-neighbours 3)
divsep_cli_test(lower_bound_bad_max_contacts 2 -DONE_LINE_STDERR=ON "-DSTDERR_MATCH=--max-contacts must be at least 1"
  -- lower-bound ${DIVSEP_DATA_DIR}/cavity.wkt --max-contacts 0)
divsep_cli_test(lower_bound_bad_max_contacts_text 2 -DONE_LINE_STDERR=ON -- lower-bound ${DIVSEP_DATA_DIR}/cavity.wkt --max-contacts many)
divsep_cli_test(lower_bound_files 0
  "-DEXPECT_FILES=${OUT}/lb.json@@${OUT}/lb.svg@@${OUT}/arr.svg"
  -- lower-bound ${DIVSEP_DATA_DIR}/mammoth.wkt --json ${OUT}/lb.json --all-sets --svg ${OUT}/lb.svg --arrangement-svg ${OUT}/arr.svg)

# verify: a valid plan, a plan whose move clips A, a plan for another instance, bad JSON
set(PLANS ${DIVSEP_TEST_DATA}/plans)
divsep_cli_test(verify_help 0 -DSTDOUT_MATCH=divsep-plan-1 -- verify --help)
divsep_cli_test(verify_valid 0 "-DSTDOUT_MATCH=pieces: 2, parts: 2, moves: 3.valid: yes" -- verify ${PLANS}/slab.wkt ${PLANS}/slab_valid.json)
divsep_cli_test(verify_clips_a 1 -DONE_LINE_STDERR=ON "-DSTDERR_MATCH=move 0 .piece 1 by .0, 10..: part 0 sweeps through A"
  -- verify ${PLANS}/slab.wkt ${PLANS}/slab_clips_a.json)
divsep_cli_test(verify_other_instance 1 -DONE_LINE_STDERR=ON -DSTDERR_MATCH=is.not.for -- verify ${DIVSEP_DATA_DIR}/cavity.wkt ${PLANS}/slab_valid.json)
divsep_cli_test(verify_bad_json 1 -DONE_LINE_STDERR=ON -DSTDERR_MATCH=not.JSON -- verify ${PLANS}/slab.wkt ${PLANS}/bad.json)
divsep_cli_test(verify_missing_plan 2 -DONE_LINE_STDERR=ON -- verify ${PLANS}/slab.wkt)

# upper-bound: the plan, its figures and animation written; then the plan judged by divsep verify
divsep_cli_test(upper_bound_help 0 -DSTDOUT_MATCH=animate -- upper-bound --help)
divsep_cli_test(upper_bound_no_input 2 -DONE_LINE_STDERR=ON -- upper-bound)
divsep_cli_test(upper_bound_bad_margin 2 -DONE_LINE_STDERR=ON -DSTDERR_MATCH=box-margin -- upper-bound ${DIVSEP_DATA_DIR}/cavity.wkt --box-margin -1)
divsep_cli_test(upper_bound_bad_margin_text 2 -DONE_LINE_STDERR=ON -DSTDERR_MATCH=box-margin -- upper-bound ${DIVSEP_DATA_DIR}/cavity.wkt --box-margin 1/0)
divsep_cli_test(upper_bound_bad_input 1 -DONE_LINE_STDERR=ON -DSTDERR_MATCH=not.simple -- upper-bound ${DIVSEP_TEST_DATA}/bad/bowtie.wkt)
divsep_cli_test(upper_bound_cavity 0 "-DSTDOUT_MATCH=upper bound: [0-9]+ pieces, [0-9]+ moves.verified: yes"
  "-DEXPECT_FILES=${OUT}/ub.json@@${OUT}/ub.svg@@${OUT}/ub_decomposition.svg@@${OUT}/ub_animation.svg"
  -- upper-bound ${DIVSEP_DATA_DIR}/cavity.wkt --json ${OUT}/ub.json --svg ${OUT}/ub.svg
     --decomposition-svg ${OUT}/ub_decomposition.svg --animate ${OUT}/ub_animation.svg)
divsep_cli_test(verify_planned 0 "-DSTDOUT_MATCH=valid: yes" -- verify ${DIVSEP_DATA_DIR}/cavity.wkt ${OUT}/ub.json)
set_tests_properties(cli_verify_planned PROPERTIES DEPENDS cli_upper_bound_cavity)
divsep_cli_test(verify_planned_other 1 -DONE_LINE_STDERR=ON -DSTDERR_MATCH=is.not.for -- verify ${DIVSEP_DATA_DIR}/spiral.wkt ${OUT}/ub.json)
set_tests_properties(cli_verify_planned_other PROPERTIES DEPENDS cli_upper_bound_cavity)
divsep_cli_test(upper_bound_bad_grouping 2 -DONE_LINE_STDERR=ON -DSTDERR_MATCH=grouping -- upper-bound ${DIVSEP_DATA_DIR}/cavity.wkt --grouping greedy)
divsep_cli_test(upper_bound_peel 0 "-DSTDOUT_MATCH=pieces per stage: peeling [0-9]+ .in [0-9]+ peels.*grouping: peel .pieces: none [0-9]+ peel [0-9]+..upper bound: [0-9]+ pieces, [0-9]+ moves.verified: yes"
  "-DEXPECT_FILES=${OUT}/peel.json" -- upper-bound ${DIVSEP_DATA_DIR}/dumbbell.wkt --grouping peel --json ${OUT}/peel.json)
divsep_cli_test(verify_peeled 0 "-DSTDOUT_MATCH=valid: yes" -- verify ${DIVSEP_DATA_DIR}/dumbbell.wkt ${OUT}/peel.json)
set_tests_properties(cli_verify_peeled PROPERTIES DEPENDS cli_upper_bound_peel)
divsep_cli_test(upper_bound_paths 0 "-DSTDOUT_MATCH=pieces per stage: peeling [0-9]+ .in [0-9]+ peels.* path peeling [0-9]+, cell escapes [0-9]+, grid components [0-9]+.*grouping: paths .pieces: none [0-9]+ peel [0-9]+ paths [0-9]+..upper bound: [0-9]+ pieces, [0-9]+ moves.verified: yes"
  "-DEXPECT_FILES=${OUT}/paths.json" -- upper-bound ${DIVSEP_DATA_DIR}/spiral.wkt --grouping paths --json ${OUT}/paths.json)
divsep_cli_test(verify_paths 0 "-DSTDOUT_MATCH=valid: yes" -- verify ${DIVSEP_DATA_DIR}/spiral.wkt ${OUT}/paths.json)
set_tests_properties(cli_verify_paths PROPERTIES DEPENDS cli_upper_bound_paths)
# real outlines where the paths plan is kept (on chile the merged peel plan has fewer pieces):
# pieces along paths, verified
foreach(shape camel kangaroo)
  divsep_cli_test(upper_bound_paths_${shape} 0 "-DSTDOUT_MATCH=path peeling [1-9][0-9]*, .*grouping: paths .*verified: yes"
    -- upper-bound ${DIVSEP_DATA_DIR}/real/${shape}.wkt --grouping paths)
endforeach()
# the snail's spiral corridor: convex cells, halved, leave along it (fewer than 1000 pieces; 5,475
# without paths)
divsep_cli_test(upper_bound_cells_snail 0 "-DSTDOUT_MATCH=cell escapes [1-9][0-9]*, .*grouping: paths .*upper bound: [0-9][0-9]?[0-9]? pieces.*verified: yes"
  -- upper-bound ${DIVSEP_DATA_DIR}/real/snail.wkt --grouping paths)
# a chamber behind a slot (test/data/shapes/chamber_slot.wkt): with bands beside the peels, the
# slot's strip goes up, then the chamber in bands 2 wide beside it: 1 + 9 + 1 pieces
divsep_cli_test(upper_bound_bands_beside_peels 0 "-DSTDOUT_MATCH=grouping: [a-z]+ .pieces: none [0-9]+ peel [0-9]+ paths 11.\nupper bound: 11 pieces.*verified: yes"
  -- upper-bound ${DIVSEP_TEST_DATA}/shapes/chamber_slot.wkt --grouping paths --bands-beside-peels)
divsep_cli_test(upper_bound_path_seconds_zero 0 "-DSTDOUT_MATCH=grouping: peel .pieces: none [0-9]+ peel [0-9]+ paths [0-9]+.; path peeling ended at --path-seconds"
  -- upper-bound ${DIVSEP_DATA_DIR}/mammoth.wkt --grouping paths --path-seconds 0)
divsep_cli_test(upper_bound_simplified 0 "-DSTDOUT_MATCH=simplified A: 64 -> [0-9]+ vertices .*upper bound: [0-9]+ pieces.*verified: yes"
  -- upper-bound ${DIVSEP_DATA_DIR}/mammoth.wkt --grouping peel --simplify-above 10 --simplify 0.01)
divsep_cli_test(upper_bound_bad_simplify 2 -DONE_LINE_STDERR=ON -DSTDERR_MATCH=simplify -- upper-bound ${DIVSEP_DATA_DIR}/cavity.wkt --simplify 0)
divsep_cli_test(upper_bound_bad_simplify_above 2 -DONE_LINE_STDERR=ON -DSTDERR_MATCH=simplify-above -- upper-bound ${DIVSEP_DATA_DIR}/cavity.wkt --simplify-above -3)
divsep_cli_test(upper_bound_bad_path_seconds 2 -DONE_LINE_STDERR=ON -DSTDERR_MATCH=path-seconds -- upper-bound ${DIVSEP_DATA_DIR}/cavity.wkt --path-seconds -1)
divsep_cli_test(upper_bound_bad_peel_restarts 2 -DONE_LINE_STDERR=ON -DSTDERR_MATCH=peel-restarts -- upper-bound ${DIVSEP_DATA_DIR}/cavity.wkt --peel-restarts -1)
divsep_cli_test(upper_bound_peel_restarts_none 0 "-DSTDOUT_MATCH=upper bound: 4 pieces"
  -- upper-bound ${DIVSEP_DATA_DIR}/cavity.wkt --grouping peel --peel-restarts 0)
divsep_cli_test(upper_bound_paper 0 "-DSTDOUT_MATCH=pieces per stage: grouped cells [0-9]+ .[0-9]+ cells in [0-9]+ rounds: .*grouping: paper .pieces: none [0-9]+ paper [0-9]+..upper bound: [0-9]+ pieces, [0-9]+ moves.verified: yes"
  "-DEXPECT_FILES=${OUT}/paper.json" -- upper-bound ${DIVSEP_DATA_DIR}/spiral.wkt --grouping paper --json ${OUT}/paper.json)
divsep_cli_test(verify_paper 0 "-DSTDOUT_MATCH=valid: yes" -- verify ${DIVSEP_DATA_DIR}/spiral.wkt ${OUT}/paper.json)
set_tests_properties(cli_verify_paper PROPERTIES DEPENDS cli_upper_bound_paper)
divsep_cli_test(upper_bound_leaves 0 "-DSTDOUT_MATCH=verified: yes" -- upper-bound ${OUT}/leaves7.wkt --no-merge --box-margin 0.1)
divsep_cli_test(upper_bound_lattice 0 "-DSTDOUT_MATCH=verified: yes" -- upper-bound ${DIVSEP_DATA_DIR}/mammoth.wkt --lattice 32)
divsep_cli_test(upper_bound_bad_lattice 2 -DONE_LINE_STDERR=ON -DSTDERR_MATCH=lattice -- upper-bound ${DIVSEP_DATA_DIR}/cavity.wkt --lattice -1)
divsep_cli_test(upper_bound_big_lattice 2 -DONE_LINE_STDERR=ON -DSTDERR_MATCH=lattice -- upper-bound ${DIVSEP_DATA_DIR}/cavity.wkt --lattice 4096)
set_tests_properties(cli_upper_bound_leaves PROPERTIES DEPENDS cli_generate_leaves_file)

# every bad input: exit code 1 and a one-line message naming the problem
foreach(bad touching_self:not.simple bowtie:not.simple two_vertices:fewer.than.3 zero_area:zero.area
            nan:not.a.finite inf:not.a.finite huge_exponent:absurd.exponent malformed:expected
            truncated:truncated binary:not.WKT.text empty:empty.input overlap:overlap
            not_touching:does.not.touch atomic_with_hole:has.holes three_polygons:3.polygons
            linestring:expected.POLYGON polygon_z:not.supported polygon_empty:EMPTY
            trailing_text:unexpected.text hole_outside:outside)
  string(REPLACE ":" ";" parts ${bad})
  list(GET parts 0 file)
  list(GET parts 1 pattern)
  divsep_cli_test(bad_${file} 1 -DONE_LINE_STDERR=ON -DSTDERR_MATCH=${pattern} -- info ${DIVSEP_TEST_DATA}/bad/${file}.wkt)
endforeach()

# limits: the whole run bounded, nothing proven is exit 4 in one line; long covers summarised
divsep_cli_test(lower_bound_time_limit_zero 4 "-DSTDERR_MATCH=limit reached: the time limit .--time-limit. stopped the contacts phase.*nothing is proven"
  -- lower-bound ${DIVSEP_DATA_DIR}/mammoth.wkt --time-limit 0)
divsep_cli_test(lower_bound_max_memory_tiny 4 "-DSTDERR_MATCH=the memory limit .--max-memory. stopped"
  -- lower-bound ${DIVSEP_DATA_DIR}/mammoth.wkt --max-memory 1)
divsep_cli_test(lower_bound_bad_max_memory 2 -DONE_LINE_STDERR=ON -DSTDERR_MATCH=max-memory -- lower-bound ${DIVSEP_DATA_DIR}/cavity.wkt --max-memory 0)
divsep_cli_test(lower_bound_time_limit_ample 0 "-DSTDOUT_MATCH=lower bound: 3 .exact minimum cover.*certificate: checked exactly"
  -- lower-bound ${DIVSEP_DATA_DIR}/mammoth.wkt --time-limit 60 --max-memory 4000 --quiet)
divsep_cli_test(generate_leaves14 0 "-DEXPECT_FILES=${OUT}/leaves14.wkt" -- generate leaves 14 -o ${OUT}/leaves14.wkt)
divsep_cli_test(lower_bound_long_cover 0 "-DSTDOUT_MATCH=lower bound: 1[4-9].*  set 10: [^\n]*\n  ... and [0-9]+ more sets .--json lists them all."
  -- lower-bound ${OUT}/leaves14.wkt)
set_tests_properties(cli_lower_bound_long_cover PROPERTIES DEPENDS cli_generate_leaves14)
divsep_cli_test(upper_bound_time_limit_zero 4 "-DSTDERR_MATCH=limit reached: the time limit stopped the grid plan .after the convex decomposition. .--time-limit."
  -- upper-bound ${DIVSEP_DATA_DIR}/cavity.wkt --time-limit 0)
divsep_cli_test(upper_bound_time_limit_ample 0 "-DSTDOUT_MATCH=grouping: [a-z]+ .pieces: none [0-9]+ paper [0-9]+ peel [0-9]+ paths [0-9]+.\nupper bound: [0-9]+ pieces.*verified: yes"
  -- upper-bound ${DIVSEP_DATA_DIR}/cavity.wkt --time-limit 600)
divsep_cli_test(upper_bound_bad_time_limit 2 -DONE_LINE_STDERR=ON -DSTDERR_MATCH=time-limit -- upper-bound ${DIVSEP_DATA_DIR}/cavity.wkt --time-limit -3)

# hostile numbers: coordinates beyond a double's range work or are refused in one line
set(CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)
divsep_cli_test(verify_box_1e400 1 -DONE_LINE_STDERR=ON "-DSTDERR_MATCH=do not tile B"
  -- verify ${PLANS}/triangle_on_triangle.wkt ${CORPUS}/plan/box_corner_1e400.json)
divsep_cli_test(verify_move_1e30 0 "-DSTDOUT_MATCH=valid: yes" -- verify ${PLANS}/square_under_triangle.wkt ${CORPUS}/plan/move_1e30.json)
divsep_cli_test(verify_move_1e400 0 "-DSTDOUT_MATCH=valid: yes" -- verify ${PLANS}/square_under_triangle.wkt ${CORPUS}/plan/move_1e400.json)
divsep_cli_test(verify_part_1e400 1 -DONE_LINE_STDERR=ON "-DSTDERR_MATCH=not inside B"
  -- verify ${PLANS}/square_under_triangle.wkt ${CORPUS}/plan/part_1e400.json)
divsep_cli_test(info_1e400 0 "-DSTDOUT_MATCH=22 = 20 edge" -- info ${CORPUS}/wkt/cavity_times_1e400.wkt)
divsep_cli_test(lower_bound_1e400 0 "-DSTDOUT_MATCH=lower bound: 2 .exact" -- lower-bound ${CORPUS}/wkt/cavity_times_1e400.wkt)
divsep_cli_test(lower_bound_1e-400 0 "-DSTDOUT_MATCH=lower bound: 2 .exact" -- lower-bound ${CORPUS}/wkt/cavity_times_1e-400.wkt)
divsep_cli_test(upper_bound_1e400 1 -DONE_LINE_STDERR=ON "-DSTDERR_MATCH=up to 2.500"
  -- upper-bound ${CORPUS}/wkt/cavity_times_1e400.wkt)
divsep_cli_test(upper_bound_mixed_scales 1 -DONE_LINE_STDERR=ON "-DSTDERR_MATCH=up to 2.500"
  -- upper-bound ${CORPUS}/wkt/mixed_scales.wkt)
divsep_cli_test(upper_bound_1e-400 0 "-DSTDOUT_MATCH=verified: yes" -- upper-bound ${CORPUS}/wkt/cavity_times_1e-400.wkt)

# determinism: two runs write byte-identical JSON, timing fields aside
foreach(shape cavity dumbbell four_notch spiral mammoth)
  foreach(command lower-bound upper-bound)
    add_test(NAME cli_deterministic_${command}_${shape} COMMAND ${CMAKE_COMMAND}
      "-DCOMMAND=${DIVSEP}@@${command}@@${DIVSEP_DATA_DIR}/${shape}.wkt" -DJSON=${OUT}/deterministic_${command}_${shape}.json
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_deterministic.cmake)
  endforeach()
endforeach()
# the path peeling and --grouping best on threads: the same plan with one thread and with two
# (--path-seconds 1e8: the stage's end does not depend on the machine's speed)
foreach(shape spiral mammoth real/kangaroo real/camel real/scorpion)
  string(REPLACE "/" "_" name ${shape})
  add_test(NAME cli_threads_upper-bound_${name} COMMAND ${CMAKE_COMMAND}
    "-DCOMMAND=${DIVSEP}@@upper-bound@@${DIVSEP_DATA_DIR}/${shape}.wkt@@--path-seconds@@1e8" -DEXTRA_1=--threads@@1 -DEXTRA_2=--threads@@2
    -DJSON=${OUT}/threads_upper_${name}.json -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_deterministic.cmake)
endforeach()
# the line walk on threads: the same JSON, every maximal set included, with one thread and with three
foreach(shape cavity spiral mammoth real/dolphin real/snail real/camel real/canada_mainland)
  string(REPLACE "/" "_" name ${shape})
  add_test(NAME cli_threads_lower-bound_${name} COMMAND ${CMAKE_COMMAND}
    "-DCOMMAND=${DIVSEP}@@lower-bound@@${DIVSEP_DATA_DIR}/${shape}.wkt@@--all-sets" -DEXTRA_1=--threads@@1 -DEXTRA_2=--threads@@3
    -DJSON=${OUT}/threads_${name}.json -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_deterministic.cmake)
endforeach()
