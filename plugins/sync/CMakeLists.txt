inet_add_plugin(inet_sync
  SOURCES SyncPlugin.cpp SyncBlocks.cpp
  LIBRARIES LogicNet)
