set(INET_TEST_PLUGIN_DIR ${PROJECT_BINARY_DIR}/tests/plugins PARENT_SCOPE)
inet_add_plugin(inet_testblocks SOURCES TestBlocks.cpp OUTPUT_DIR ${PROJECT_BINARY_DIR}/tests/plugins NO_INSTALL
  LIBRARIES LogicNetVision opencv_core)
