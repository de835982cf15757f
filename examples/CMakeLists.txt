# SPDX-License-Identifier: GPL-3.0-or-later
# Small CGAL-style example programs, one call each; CTest runs them on the bundled data.
foreach(example contacts_2 lower_bound_2 algebraic_lower_bound_2)
  add_executable(${example} Separation_lower_bound_2/${example}.cpp)
  set_target_properties(${example} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  target_link_libraries(${example} PRIVATE divsep::divsep divsep_warnings)
  target_compile_definitions(${example} PRIVATE DIVSEP_DATA_DIR="${DIVSEP_DATA_DIR}")
endforeach()
foreach(example upper_bound_2 escape_path_2)
  add_executable(${example} Disassembly_planning_2/${example}.cpp)
  set_target_properties(${example} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  target_link_libraries(${example} PRIVATE divsep::divsep divsep_warnings)
  target_compile_definitions(${example} PRIVATE DIVSEP_DATA_DIR="${DIVSEP_DATA_DIR}")
endforeach()
