# SPDX-License-Identifier: GPL-3.0-or-later
# Runs one divsep command twice, each writing its JSON, and requires the two files to be
# byte-identical once the timing fields ("timing_s": {...}) are taken out. Invoked by CTest as
#   cmake -DCOMMAND=<@@-list> -DJSON=path -P check_deterministic.cmake
# (COMMAND without --json: this script adds "--json <JSON>.1" and "--json <JSON>.2"); optional
# -DEXTRA_1=<@@-list> and -DEXTRA_2=<@@-list> are added to the first and the second run only
# (the same result with other options, e.g. --threads 1 and --threads 2).
string(REPLACE "@@" ";" COMMAND "${COMMAND}")
string(REPLACE "@@" ";" EXTRA_1 "${EXTRA_1}")
string(REPLACE "@@" ";" EXTRA_2 "${EXTRA_2}")
set(texts)
foreach(run 1 2)
  file(REMOVE ${JSON}.${run})
  execute_process(COMMAND ${COMMAND} ${EXTRA_${run}} --json ${JSON}.${run} RESULT_VARIABLE code OUTPUT_QUIET ERROR_VARIABLE err)
  if(code)
    string(REPLACE ";" " " shown "${COMMAND}")
    message(FATAL_ERROR "'${shown}' exited with ${code}: ${err}")
  endif()
  file(READ ${JSON}.${run} text)
  string(REGEX REPLACE "\"timing_s\": {[^}]*}" "\"timing_s\": {}" text "${text}")
  list(APPEND texts "${text}")
endforeach()
list(GET texts 0 first)
list(GET texts 1 second)
string(LENGTH "${first}" n)
if(n EQUAL 0)
  message(FATAL_ERROR "the JSON is empty")
endif()
if(NOT first STREQUAL second)
  message(FATAL_ERROR "two runs wrote different JSON (timings aside): diff ${JSON}.1 ${JSON}.2")
endif()
