# Use ccache when it is installed: rebuilds of an unchanged tree take seconds. Paths are
# hashed relative to the source tree, so that every build folder and every clone of the
# tree share the cache.
find_program(INET_CCACHE ccache)
if(INET_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} ${INET_CCACHE})
endif()
