inet_add_plugin(inet_scalar
  SOURCES ScalarPlugin.cpp ScalarBlocks.cpp ControlBlocks.cpp
  LIBRARIES LogicNetVision opencv_core)
