inet_add_block_tests(inet_scalar_tests
  SOURCES TestScalar.cpp
  LIBRARIES opencv_core)
add_dependencies(inet_scalar_tests inet_scalar)
