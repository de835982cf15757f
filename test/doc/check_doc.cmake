# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the manual (Doxygen, WARN_IF_UNDOCUMENTED) and fails on any warning.
#   cmake -DDOXYGEN=... -DDOXYFILE=... -DLOG=... -DOUT_DIR=... -P check_doc.cmake
file(MAKE_DIRECTORY ${OUT_DIR})
file(REMOVE ${LOG})
execute_process(COMMAND ${DOXYGEN} ${DOXYFILE} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "doxygen failed (${code}): ${err}")
endif()
if(NOT EXISTS ${LOG})
  message(FATAL_ERROR "doxygen wrote no warning log ${LOG}: ${err}")
endif()
file(READ ${LOG} warnings)
if(NOT warnings STREQUAL "")
  message(FATAL_ERROR "the manual has warnings:\n${warnings}")
endif()
