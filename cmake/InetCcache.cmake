# Use ccache when it is installed: rebuilds of an unchanged tree take seconds. Paths are
# hashed relative to the source tree and the build folder is not hashed (CCACHE_NOHASHDIR),
# so that every build folder and every clone of the tree share the cache; only the build
# folder recorded in the debug information of a cached object may name another clone.
find_program(INET_CCACHE ccache)
if(INET_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1 ${INET_CCACHE})
endif()
