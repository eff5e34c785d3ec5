# Use ccache when it is installed: rebuilds of an unchanged tree take seconds.
find_program(INET_CCACHE ccache)
if(INET_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${INET_CCACHE})
endif()
