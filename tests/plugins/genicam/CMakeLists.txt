# IO/GenICamCamera against aravis' own fake GigE Vision camera on 127.0.0.1. The fake camera
# takes the GigE Vision control port, so these tests run one at a time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ARAVIS_TEST REQUIRED IMPORTED_TARGET aravis-0.8)
inet_add_block_tests(inet_genicam_tests SOURCES TestGenICam.cpp LIBRARIES PkgConfig::ARAVIS_TEST
  RESOURCE_LOCK gige_vision_loopback)
add_dependencies(inet_genicam_tests inet_capture)
