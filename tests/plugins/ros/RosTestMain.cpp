// main() of the ROS tests: the process enters network and process namespaces of its own
// (RosNamespace.h), then loads the plug-ins as every block suite does. A process that cannot
// have namespaces of its own (no privilege for them) runs no ROS test: they fail, saying why.

#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <string>

#include "RosNamespace.h"
#include "logicnet/PluginManager.h"

int main(int argc, char** argv) {
  std::string home;
  const std::string why = inet::test::enterRosNamespaces(home);
  ::testing::InitGoogleTest(&argc, argv);
  if (!why.empty()) {
    std::cerr << "ROS tests: " << why << "\n";
    setenv("INET_ROS_TEST_NO_NETNS", why.c_str(), 1);
  }
  if (!std::getenv("INET_PLUGIN_PATH")) setenv("INET_PLUGIN_PATH", INET_TEST_PLUGIN_DIR, 1);
  inet::PluginManager& pm = inet::PluginManager::loadGlobalOnce();
  for (const auto& f : pm.failures()) std::cerr << "plug-in not loaded: " << f.path << ": " << f.error << "\n";
  const int rc = RUN_ALL_TESTS();
  if (!home.empty()) std::system(("rm -rf '" + home + "'").c_str());
  return rc;
}
