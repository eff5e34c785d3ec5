#include <gtest/gtest.h>

#include <iostream>

#include "logicnet/BlockRegistry.h"
#include "logicnet/PluginManager.h"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // The product's plug-ins come from beside the core library, the test blocks from
  // INET_PLUGIN_PATH (set by CTest); fall back to the build tree when run by hand.
  if (!std::getenv("INET_PLUGIN_PATH")) setenv("INET_PLUGIN_PATH", INET_TEST_PLUGIN_DIR, 1);
  inet::PluginManager& pm = inet::PluginManager::loadGlobalOnce();
  for (const auto& f : pm.failures()) std::cerr << "plug-in not loaded: " << f.path << ": " << f.error << "\n";
  if (!inet::BlockRegistry::global().find("Test/Pass")) {
    std::cerr << "the testblocks plug-in did not load; is INET_PLUGIN_PATH right?\n";
    return 1;
  }
  return RUN_ALL_TESTS();
}
