# SPDX-License-Identifier: GPL-3.0-or-later
# The divsep command line: the installed product.
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)

add_executable(divsep_cli divsep/divsep.cpp)
set_target_properties(divsep_cli PROPERTIES OUTPUT_NAME divsep RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(divsep_cli PRIVATE divsep::divsep Boost::program_options divsep_warnings)
install(TARGETS divsep_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
