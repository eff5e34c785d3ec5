# cmake -D EXECUTABLE=program -D OUTPUT=file -P InetQtTestFunctions.cmake
#
# Asks a QTest program built on tests/gui/GuiTestMain for its test functions and writes them to
# OUTPUT as INET_QTEST_FUNCTIONS (all) and INET_QTEST_SERIAL (those tagged INET_RUN_SERIAL), for
# the ctest file of inet_discover_qtests() (InetQtTests.cmake). Listing creates no window, so the
# offscreen platform does; a program that cannot list its functions fails the build, saying why.
if(NOT EXECUTABLE OR NOT OUTPUT)
  message(FATAL_ERROR "usage: cmake -D EXECUTABLE=program -D OUTPUT=file -P ${CMAKE_CURRENT_LIST_FILE}")
endif()
set(ENV{QT_QPA_PLATFORM} offscreen)
# In a sanitizer build, what a listing leaks at exit (Qt's start) is no reason to fail the build.
if(DEFINED ENV{ASAN_OPTIONS} AND NOT "$ENV{ASAN_OPTIONS}" STREQUAL "")
  set(ENV{ASAN_OPTIONS} "$ENV{ASAN_OPTIONS}:detect_leaks=0")
else()
  set(ENV{ASAN_OPTIONS} "detect_leaks=0")
endif()

# The functions `EXECUTABLE option` prints, one "name()" a line, into the variable `out`.
function(inet_list_functions option out)
  execute_process(COMMAND ${EXECUTABLE} ${option}
    RESULT_VARIABLE rc OUTPUT_VARIABLE text ERROR_VARIABLE err TIMEOUT 60)
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "${EXECUTABLE} ${option} failed (${rc}), so its tests cannot be listed:\n${err}${text}")
  endif()
  string(REGEX MATCHALL "[^\n]+" lines "${text}")
  set(names "")
  foreach(line IN LISTS lines)
    if(line MATCHES "^([A-Za-z_][A-Za-z0-9_]*)\\(\\)$")
      list(APPEND names ${CMAKE_MATCH_1})
    else()
      message(FATAL_ERROR "${EXECUTABLE} ${option} printed a line that is no test function: '${line}'")
    endif()
  endforeach()
  set(${out} "${names}" PARENT_SCOPE)
endfunction()

inet_list_functions(-functions all)
if(NOT all)
  message(FATAL_ERROR "${EXECUTABLE} -functions lists no test function")
endif()
inet_list_functions(-serial-functions serial)
file(WRITE ${OUTPUT}.tmp "# The test functions of ${EXECUTABLE}, listed by it after its link.\n"
  "set(INET_QTEST_FUNCTIONS \"${all}\")\nset(INET_QTEST_SERIAL \"${serial}\")\n")
file(RENAME ${OUTPUT}.tmp ${OUTPUT})
