#include <gtest/gtest.h>

#include <filesystem>

#include "TestUtil.h"
#include "logicnet/FeedbackStrategyRegistry.h"
#include "logicnet/PluginManager.h"

using namespace inet;
using namespace inet::test;

namespace {
const PluginRecord* find(const PluginManager& pm, const std::string& fileStem) {
  for (const auto& r : pm.records())
    if (std::filesystem::path(r.path).stem() == fileStem) return &r;
  return nullptr;
}
}  // namespace

TEST(Plugins, BrokenPluginsAreReportedWithPathAndReasonAndOthersStillLoad) {
  BlockRegistry reg;
  PluginManager pm(reg);
  pm.loadDirectory(INET_BROKEN_PLUGIN_DIR);
  pm.loadDirectory(INET_TEST_PLUGIN_DIR);

  const PluginRecord* notPlugin = find(pm, "libinet_broken_notaplugin");
  ASSERT_TRUE(notPlugin);
  EXPECT_FALSE(notPlugin->loaded);
  EXPECT_EQ(notPlugin->error, "not an ImageNets plug-in: the file has no Qt plug-in metadata");
  EXPECT_TRUE(contains(notPlugin->path, INET_BROKEN_PLUGIN_DIR));

  const PluginRecord* wrong = find(pm, "libinet_broken_wrongiid");
  ASSERT_TRUE(wrong);
  EXPECT_FALSE(wrong->loaded);
  EXPECT_EQ(wrong->error, "built for plug-in interface version 0, this ImageNets loads version 1: rebuild the plug-in");

  const PluginRecord* missing = find(pm, "libinet_broken_missingsymbol");
  ASSERT_TRUE(missing);
  EXPECT_FALSE(missing->loaded);
  EXPECT_TRUE(contains(missing->error, "cannot be loaded")) << missing->error;
  EXPECT_TRUE(contains(missing->error, "undefined symbol")) << missing->error;

  const PluginRecord* throws = find(pm, "libinet_broken_throws");
  ASSERT_TRUE(throws);
  EXPECT_FALSE(throws->loaded);
  EXPECT_EQ(throws->error, "threw while registering its blocks: the calibration table is missing");
  EXPECT_FALSE(reg.find("Broken/Half")) << "a plug-in that throws leaves no half-registered blocks";
  EXPECT_FALSE(FeedbackStrategyRegistry::global().find("broken-half")) << "nor feedback strategies";

  const PluginRecord* good = find(pm, "libinet_testblocks");
  ASSERT_TRUE(good);
  EXPECT_TRUE(good->loaded) << good->error;
  EXPECT_EQ(good->name, "testblocks");
  EXPECT_EQ(good->version, "0.1.0");
  EXPECT_GE(good->blocks.size(), 5u);
  EXPECT_TRUE(reg.find("Test/Pass"));
  EXPECT_EQ(reg.find("Test/Pass")->plugin, "testblocks");
  EXPECT_EQ(pm.failures().size(), 4u);
}

TEST(Plugins, AFileIsLoadedOnceAndMissingFilesAreReported) {
  BlockRegistry reg;
  PluginManager pm(reg);
  pm.loadDirectory(INET_TEST_PLUGIN_DIR);
  std::size_t n = reg.size();
  pm.loadDirectory(INET_TEST_PLUGIN_DIR);
  EXPECT_EQ(reg.size(), n);
  const PluginRecord& r = pm.load("/no/such/plugin.so");
  EXPECT_FALSE(r.loaded);
  EXPECT_EQ(r.error, "no such file");
}

TEST(Plugins, DefaultDirectoriesNeedNoEnvironmentAndHonourInetPluginPath) {
  auto dirs = PluginManager::defaultDirectories();
  std::string build = std::filesystem::weakly_canonical(std::string(INET_BINARY_DIR) + "/lib/imagenets/plugins").string();
  EXPECT_NE(std::find(dirs.begin(), dirs.end(), build), dirs.end()) << "the build tree's plug-in folder, found from the core library";
  std::string test = std::filesystem::weakly_canonical(INET_TEST_PLUGIN_DIR).string();
  EXPECT_NE(std::find(dirs.begin(), dirs.end(), test), dirs.end()) << "INET_PLUGIN_PATH";
  // The product's plug-ins are loaded by default.
  EXPECT_TRUE(BlockRegistry::global().find("IO/LoadImage"));
  EXPECT_TRUE(BlockRegistry::global().find("Segmentation/Threshold"));
}

TEST(Plugins, MetadataIsReadable) {
  auto& pm = PluginManager::loadGlobalOnce();
  bool sawIo = false;
  for (const auto& r : pm.records())
    if (r.name == "io") {
      sawIo = true;
      EXPECT_TRUE(r.loaded);
      EXPECT_FALSE(r.description.empty());
      EXPECT_EQ(r.version, "0.1.0");
    }
  EXPECT_TRUE(sawIo);
}
