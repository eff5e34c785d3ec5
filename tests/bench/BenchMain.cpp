#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>

#include "logicnet/OpenCvThreads.h"
#include "logicnet/BlockRegistry.h"
#include "logicnet/PluginManager.h"

void registerBlockBenchmarks();

int main(int argc, char** argv) {
  if (!std::getenv("INET_PLUGIN_PATH")) setenv("INET_PLUGIN_PATH", INET_TEST_PLUGIN_DIR, 1);
  inet::shareOpenCvThreads();  // as inet-run and the Designer do
  inet::PluginManager::loadGlobalOnce();
  if (!inet::BlockRegistry::global().find("Test/Pass")) {
    std::cerr << "the testblocks plug-in did not load\n";
    return 1;
  }
  registerBlockBenchmarks();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
