// main() of the block test suites: loads the product's plug-ins (and the test blocks).
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>

#include "logicnet/PluginManager.h"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (!std::getenv("INET_PLUGIN_PATH")) setenv("INET_PLUGIN_PATH", INET_TEST_PLUGIN_DIR, 1);
  inet::PluginManager& pm = inet::PluginManager::loadGlobalOnce();
  for (const auto& f : pm.failures()) std::cerr << "plug-in not loaded: " << f.path << ": " << f.error << "\n";
  return RUN_ALL_TESTS();
}
