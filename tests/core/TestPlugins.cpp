#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include "TestUtil.h"
#include "logicnet/FeedbackStrategyRegistry.h"
#include "logicnet/PluginManager.h"

using namespace inet;
using namespace inet::test;

namespace {
std::optional<PluginRecord> find(const PluginManager& pm, const std::string& fileStem) {
  for (const auto& r : pm.records())
    if (std::filesystem::path(r.path).stem() == fileStem) return r;
  return std::nullopt;
}
}  // namespace

TEST(Plugins, BrokenPluginsAreReportedWithPathAndReasonAndOthersStillLoad) {
  BlockRegistry reg;
  PluginManager pm(reg);
  pm.loadDirectory(INET_BROKEN_PLUGIN_DIR);
  pm.loadDirectory(INET_TEST_PLUGIN_DIR);

  const auto notPlugin = find(pm, "libinet_broken_notaplugin");
  ASSERT_TRUE(notPlugin);
  EXPECT_FALSE(notPlugin->loaded);
  EXPECT_EQ(notPlugin->error, "not an ImageNets plug-in: the file has no Qt plug-in metadata");
  EXPECT_TRUE(contains(notPlugin->path, INET_BROKEN_PLUGIN_DIR));

  const auto wrong = find(pm, "libinet_broken_wrongiid");
  ASSERT_TRUE(wrong);
  EXPECT_FALSE(wrong->loaded);
  EXPECT_EQ(wrong->error, "built for plug-in interface version 0, this ImageNets loads version 1: rebuild the plug-in");

  const auto missing = find(pm, "libinet_broken_missingsymbol");
  ASSERT_TRUE(missing);
  EXPECT_FALSE(missing->loaded);
  EXPECT_TRUE(contains(missing->error, "cannot be loaded")) << missing->error;
  EXPECT_TRUE(contains(missing->error, "undefined symbol")) << missing->error;

  const auto throws = find(pm, "libinet_broken_throws");
  ASSERT_TRUE(throws);
  EXPECT_FALSE(throws->loaded);
  EXPECT_EQ(throws->error, "threw while registering its blocks: the calibration table is missing");
  EXPECT_FALSE(reg.find("Broken/Half")) << "a plug-in that throws leaves no half-registered blocks";
  EXPECT_FALSE(FeedbackStrategyRegistry::global().find("broken-half")) << "nor feedback strategies";

  const auto good = find(pm, "libinet_testblocks");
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
      EXPECT_TRUE(r.loaded || r.deferred) << r.error;
      EXPECT_FALSE(r.description.empty());
      EXPECT_EQ(r.version, "0.1.0");
    }
  EXPECT_TRUE(sawIo);
}

namespace {
// Runs `cmd` with the shell; its standard output and error, and its exit status.
std::pair<int, std::string> capture(const std::string& cmd) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return {-1, out};
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  int rc = pclose(p);
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, out};
}

std::string readAll(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}
}  // namespace

// With a warm cache, a net of one block loads that block's plug-in alone: it must register
// without any other plug-in loaded first (the data types it names come with the libraries it
// links, not with whichever plug-in happened to load before it), also in a program that links
// LogicNet alone.
TEST(Plugins, EveryPluginRegistersWhenItLoadsAlone) {
  TempDir t;
  const std::string cache = t.file("plugins.json");
  std::vector<std::pair<std::string, std::string>> firstBlock;  // plug-in, one of its block types
  for (const PluginRecord& r : PluginManager::loadGlobalOnce().records())
    if (!r.blocks.empty()) firstBlock.emplace_back(r.name, r.blocks.front());
  ASSERT_GE(firstBlock.size(), 10u);
  const std::string warm = "INET_PLUGIN_CACHE=" + cache + " " + INET_RUN + " " + sourceDir() +
                           "/nets/gray-threshold.inet --quiet";
  auto [rc0, out0] = capture(warm);
  ASSERT_EQ(rc0, 0) << out0;
  for (const auto& [plugin, type] : firstBlock) {
    const std::string net = t.write(plugin + ".inet", "<inet version=\"1\">\n  <block id=\"1\" type=\"" + type +
                                                        "\" name=\"only\"/>\n</inet>\n");
    auto [rc, out] = capture("INET_PLUGIN_CACHE=" + cache + " " + INET_CORE_ONLY_RUN + " " + net);
    // The block may fail, or the net be refused, for want of inputs or files; the block must
    // exist and its plug-in must have loaded.
    EXPECT_TRUE(rc == 0 || rc == 1 || rc == 2) << plugin << " (" << type << "): " << out;
    EXPECT_TRUE(contains(out, "ran: ") || contains(out, "not linked") || contains(out, "no value"))
        << plugin << " (" << type << "): " << out;
    EXPECT_FALSE(contains(out, "unknown block type")) << plugin << " (" << type << "): " << out;
    EXPECT_FALSE(contains(out, "not loaded")) << plugin << ": " << out;
    EXPECT_FALSE(contains(out, "unknown data type")) << plugin << ": " << out;
  }
}

// A one-shot run loads only the plug-ins the net uses: the others are described by the cache,
// or, when it does not know them, each by a process of its own (inet-plugin-scan). A stale or
// broken cache costs time, never a block.
TEST(Plugins, OneShotRunsLoadOnlyThePluginsTheNetUses) {
  TempDir t;
  const std::string cache = t.file("plugins.json");
  const std::string run = "INET_PLUGIN_CACHE=" + cache + " " + INET_RUN + " " + sourceDir() +
                          "/nets/gray-threshold.inet --profile --save threshold.image=";
  // With no scanner, every plug-in the cache does not know loads in the process, as it must to
  // be described; the cache is written.
  auto [rc0, out0] = capture("INET_PLUGIN_SCANNER=off " + run + t.file("zero.pgm"));
  ASSERT_EQ(rc0, 0) << out0;
  ASSERT_TRUE(std::filesystem::exists(cache)) << out0;
  const std::string all = out0.substr(out0.find("plug-ins loaded: "));
  int loaded = 0, found = 0;
  ASSERT_EQ(std::sscanf(all.c_str(), "plug-ins loaded: %d of %d", &loaded, &found), 2) << all;
  EXPECT_EQ(loaded, found) << all;
  EXPECT_GE(found, 10) << all;
  const std::string described = readAll(cache);
  std::filesystem::remove(cache);

  // No cache yet, with the scanner: every plug-in is described by a process of its own, the
  // same way, and only the three of the net's blocks load here.
  auto [rc1, out1] = capture(run + t.file("first.pgm"));
  ASSERT_EQ(rc1, 0) << out1;
  EXPECT_TRUE(contains(out1, "plug-ins loaded: 3 of " + std::to_string(found) + " (")) << out1;
  ASSERT_TRUE(std::filesystem::exists(cache)) << out1;
  for (const char* block : {"Segmentation/Threshold", "PointCloud/VoxelGrid", "Stereo/Disparity"})
    EXPECT_EQ(contains(readAll(cache), block), contains(described, block)) << block;
  EXPECT_EQ(readAll(t.file("zero.pgm")), readAll(t.file("first.pgm")));

  // With the cache: the same three plug-ins, and the same image.
  auto [rc2, out2] = capture(run + t.file("second.pgm"));
  ASSERT_EQ(rc2, 0) << out2;
  EXPECT_TRUE(contains(out2, "plug-ins loaded: 3 of " + std::to_string(found) + " (")) << out2;
  for (const char* p : {"io", "imgproc", "segmentation"}) EXPECT_TRUE(contains(out2, p)) << out2;
  EXPECT_FALSE(contains(out2, "pointcloud")) << out2;
  EXPECT_EQ(readAll(t.file("first.pgm")), readAll(t.file("second.pgm")));

  // A cache entry that no longer matches its file (size or time) is not believed: that plug-in
  // is described again (not loaded here) and the entry is written again.
  std::string text = readAll(cache);
  const std::string key = "libinet_pointcloud.so";
  auto at = text.find(key);
  ASSERT_NE(at, std::string::npos) << text;
  auto size = text.find("\"size\": \"", at);
  ASSERT_NE(size, std::string::npos);
  const std::string right = text.substr(size, text.find('"', size + 9) + 1 - size);
  text.insert(size + 9, "9");
  { std::ofstream(cache) << text; }
  auto [rc3, out3] = capture(run + t.file("third.pgm"));
  ASSERT_EQ(rc3, 0) << out3;
  EXPECT_TRUE(contains(out3, "plug-ins loaded: 3 of ")) << out3;
  EXPECT_FALSE(contains(out3, "pointcloud")) << out3;
  EXPECT_TRUE(contains(readAll(cache), right)) << "the entry was written again";
  auto [rc4, out4] = capture(run + t.file("fourth.pgm"));
  EXPECT_TRUE(contains(out4, "plug-ins loaded: 3 of ")) << out4;

  // A cache that is not JSON is ignored (and replaced).
  { std::ofstream(cache) << "{ not json"; }
  auto [rc5, out5] = capture(run + t.file("fifth.pgm"));
  ASSERT_EQ(rc5, 0) << out5;
  EXPECT_TRUE(contains(out5, "plug-ins loaded: 3 of " + std::to_string(found))) << out5;
  EXPECT_TRUE(contains(readAll(cache), "\"iid\"")) << readAll(cache);
  EXPECT_EQ(readAll(t.file("first.pgm")), readAll(t.file("fifth.pgm")));

  // A block no plug-in has is reported as before, by name.
  { std::ofstream(t.file("unknown.inet")) << "<inet version=\"1\"><block id=\"1\" type=\"Nowhere/Block\" name=\"x\"/></inet>"; }
  auto [rc6, out6] = capture("INET_PLUGIN_CACHE=" + cache + " " + INET_RUN + " " + t.file("unknown.inet"));
  EXPECT_EQ(rc6, 2) << out6;
  EXPECT_TRUE(contains(out6, "Nowhere/Block")) << out6;
}

// Lists of everything load every deferred plug-in first: the palette and the reference see all.
TEST(Plugins, InspectListsEveryPluginWithACache) {
  TempDir t;
  const std::string cache = t.file("plugins.json");
  const std::string inspect = std::string(INET_BINARY_DIR) + "/bin/inet-inspect";
  auto [rc1, first] = capture("INET_PLUGIN_CACHE=" + cache + " " + inspect);
  auto [rc2, second] = capture("INET_PLUGIN_CACHE=" + cache + " " + inspect);
  ASSERT_EQ(rc1, 0) << first;
  ASSERT_EQ(rc2, 0) << second;
  EXPECT_EQ(first, second);
  EXPECT_FALSE(contains(second, "NOT LOADED: \n"));
  EXPECT_TRUE(contains(second, "PointCloud/VoxelGrid")) << second;
}

// Plug-ins the cache does not know are described by a process of their own each: one that
// crashes, ends its process or hangs while it loads is reported with its path and why, the
// program goes on with every other plug-in, and the cache remembers it, so that the next start
// neither waits for it again nor loads it.
TEST(Plugins, APluginThatCrashesExitsOrHangsWhileLoadingIsReportedAndSkipped) {
  TempDir t;
  const std::string cache = t.file("plugins.json");
  const std::string inspect = std::string(INET_BINARY_DIR) + "/bin/inet-inspect";
  const std::string env = "INET_PLUGIN_CACHE=" + cache + " INET_PLUGIN_SCAN_TIMEOUT=2 INET_PLUGIN_PATH=" +
                          INET_HOSTILE_PLUGIN_DIR + ":" + INET_TEST_PLUGIN_DIR + " ";
  const std::string dir = std::filesystem::weakly_canonical(INET_HOSTILE_PLUGIN_DIR).string();
  auto expectReported = [&](const std::string& out) {
    EXPECT_TRUE(contains(out, "path: " + dir + "/libinet_hostile_crash.so\n")) << out;
    EXPECT_TRUE(contains(out, "NOT LOADED: crashed while loading: SIGSEGV")) << out;
    EXPECT_TRUE(contains(out, "path: " + dir + "/libinet_hostile_exit.so\n")) << out;
    EXPECT_TRUE(contains(out, "NOT LOADED: ended the process while loading (exit code 3)")) << out;
    EXPECT_TRUE(contains(out, "path: " + dir + "/libinet_hostile_hang.so\n")) << out;
    EXPECT_TRUE(contains(out, "NOT LOADED: did not finish loading within 2 s: it hangs while it loads")) << out;
    EXPECT_FALSE(contains(out, "Hostile/Never")) << out;
  };
  auto [rc1, first] = capture("timeout 120 env " + env + inspect + " --plugins");
  ASSERT_EQ(rc1, 0) << first;
  expectReported(first);
  // Every other plug-in is there: the test blocks and the product's.
  auto [rcb, blocks] = capture("timeout 120 env " + env + inspect);
  ASSERT_EQ(rcb, 0) << blocks;
  EXPECT_TRUE(contains(blocks, "Test/Crash")) << blocks;
  EXPECT_TRUE(contains(blocks, "Segmentation/Threshold")) << blocks;

  // The next start takes the verdicts from the cache: with no scanner at all (a plug-in not
  // described would be loaded in the process, and take it down), the process lives and says
  // the same.
  auto [rc2, second] = capture("timeout 120 env " + env + "INET_PLUGIN_SCANNER=/no/such/scanner " + inspect + " --plugins");
  ASSERT_EQ(rc2, 0) << second;
  expectReported(second);
  EXPECT_TRUE(contains(readAll(cache), "crashed while loading: SIGSEGV"));

  // A net runs beside them.
  auto [rc3, run] = capture("timeout 120 env " + env + INET_RUN + " " + sourceDir() + "/tests/nets/counter.inet --print n.count");
  EXPECT_EQ(rc3, 0) << run;
}
