// Every file in tests/malformed must fail to load with its own clear error: the message starts
// with "file:line: " and says what is wrong. None may crash or hang.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "TestUtil.h"

using namespace inet;
using namespace inet::test;
namespace fs = std::filesystem;

namespace {
struct Case {
  std::string file;
  int line;
  std::string text;
};
std::vector<Case> cases() {
  std::vector<Case> v;
  std::ifstream in(sourceDir() + "/tests/malformed/EXPECTED");
  std::string row;
  while (std::getline(in, row)) {
    if (row.empty() || row[0] == '#') continue;
    auto a = row.find('|'), b = row.find('|', a + 1);
    v.push_back({row.substr(0, a), std::stoi(row.substr(a + 1, b - a - 1)), row.substr(b + 1)});
  }
  return v;
}
}  // namespace

TEST(Malformed, EveryFileHasAnExpectationAndThereAreAtLeastThirty) {
  std::set<std::string> listed;
  for (const auto& c : cases()) listed.insert(c.file);
  int files = 0;
  for (const auto& e : fs::directory_iterator(sourceDir() + "/tests/malformed"))
    if (e.path().extension() == ".inet") {
      ++files;
      EXPECT_TRUE(listed.count(e.path().filename().string())) << e.path() << " has no line in EXPECTED";
    }
  EXPECT_GE(files, 30);
  EXPECT_EQ(static_cast<std::size_t>(files), listed.size());
}

TEST(Malformed, EachFileGivesItsOwnClearError) {
  std::set<std::string> messages;
  for (const auto& c : cases()) {
    std::string path = sourceDir() + "/tests/malformed/" + c.file;
    std::string msg;
    try {
      auto net = loadNet(path);
      ADD_FAILURE() << c.file << " loaded without error";
      continue;
    } catch (const LoadError& e) {
      msg = e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << c.file << ": not a LoadError: " << e.what();
      continue;
    }
    std::string first = msg.substr(0, msg.find('\n'));
    std::string prefix = path + ":" + std::to_string(c.line) + ": ";
    EXPECT_EQ(first.rfind(prefix, 0), 0u) << c.file << ": expected the message to start with '" << prefix << "', got: " << first;
    EXPECT_TRUE(contains(first, c.text)) << c.file << ": expected '" << c.text << "' in: " << first;
    EXPECT_TRUE(messages.insert(first.substr(first.find(": ") + 2)).second) << c.file << ": same message as another file";
  }
}

TEST(Malformed, LimitsOnSizeAndBlockCount) {
  TempDir t;
  std::string many = "<?xml version=\"1.0\"?>\n<inet version=\"1\">\n";
  for (int i = 1; i <= 20; ++i) many += "  <block id=\"" + std::to_string(i) + "\" type=\"Test/Constant\"/>\n";
  many += "</inet>\n";
  LoadLimits lim;
  lim.maxBlocks = 10;
  try {
    loadNetFromString(many, "many.inet", "", BlockRegistry::global(), lim);
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_TRUE(contains(e.what(), "many.inet:13: more than 10 blocks")) << e.what();
  }
  lim = {};
  lim.maxFileBytes = 100;
  std::string f = t.write("big.inet", many);
  try {
    loadNet(f, BlockRegistry::global(), lim);
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_TRUE(contains(e.what(), "larger than the limit of 100 bytes")) << e.what();
  }
}

TEST(Malformed, DeeplyNestedXmlIsRefusedNotACrash) {
  std::string deep = "<?xml version=\"1.0\"?>\n<inet version=\"1\">";
  for (int i = 0; i < 100000; ++i) deep += "<a>";
  EXPECT_THROW(loadNetFromString(deep, "deep.inet", ""), LoadError);
}

TEST(Malformed, MissingFileAndFolderAreNamed) {
  try {
    loadNet("/no/such/net.inet");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_STREQ(e.what(), "/no/such/net.inet: no such file");
  }
  EXPECT_THROW(loadNet("/tmp"), LoadError);
}
