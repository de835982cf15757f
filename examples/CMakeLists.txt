# SPDX-License-Identifier: GPL-3.0-or-later
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)

add_executable(divsep_cli divsep/divsep.cpp)
set_target_properties(divsep_cli PROPERTIES OUTPUT_NAME divsep RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(divsep_cli PRIVATE divsep::divsep Boost::program_options divsep_warnings)
install(TARGETS divsep_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Small CGAL-style example programs, one call each; CTest runs them on the bundled data.
foreach(example contacts_2 lower_bound_2 algebraic_lower_bound_2)
  add_executable(${example} Separation_lower_bound_2/${example}.cpp)
  set_target_properties(${example} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  target_link_libraries(${example} PRIVATE divsep::divsep divsep_warnings)
  target_compile_definitions(${example} PRIVATE DIVSEP_DATA_DIR="${DIVSEP_DATA_DIR}")
endforeach()
add_executable(upper_bound_2 Disassembly_planning_2/upper_bound_2.cpp)
set_target_properties(upper_bound_2 PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(upper_bound_2 PRIVATE divsep::divsep divsep_warnings)
target_compile_definitions(upper_bound_2 PRIVATE DIVSEP_DATA_DIR="${DIVSEP_DATA_DIR}")
