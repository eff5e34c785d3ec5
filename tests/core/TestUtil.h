#pragma once
// Helpers shared by the core test suites.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <algorithm>
#include <map>
#include <mutex>
#include <unistd.h>

#include "logicnet/Executor.h"
#include "logicnet/Net.h"
#include "logicnet/NetFile.h"

namespace inet::test {

inline const std::string kData = "/usr/share/doc/opencv-doc/examples/data";
inline std::string sourceDir() { return INET_SOURCE_DIR; }

/// A fresh, empty folder under the system temp dir, removed when the object goes away.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    static int n = 0;
    path = std::filesystem::temp_directory_path() /
           ("inet-test-" + std::to_string(::getpid()) + "-" + std::to_string(++n));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name, std::ios::binary) << text;
    return file(name);
  }
};

/// Adds a link and fails the test with the refusal's reason.
inline void link(Net& net, int from, const char* out, int to, const char* in, bool feedback = false) {
  std::string why = net.connect({from, out, to, in, feedback});
  ASSERT_EQ(why, "") << "link " << from << "." << out << " -> " << to << "." << in;
}

inline bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

inline std::string allProblems(const std::vector<Problem>& ps) {
  std::string s;
  for (const auto& p : ps) s += p.text + "\n";
  return s;
}

inline double number(const Block& b, const char* port) {
  double d = 0;
  EXPECT_TRUE(b.output(port).toDouble(d)) << b.name() << "." << port << " is " << b.output(port).describe();
  return d;
}

/// Records when each block started and finished (for wave and parallelism checks).
class TraceObserver : public ExecutionObserver {
 public:
  using Clock = std::chrono::steady_clock;
  struct Span {
    int id;
    Clock::time_point start, end;
    BlockStatus status;
  };
  void blockStarted(const Block& b) override {
    std::lock_guard lock(m_);
    open_[b.id()] = Clock::now();
  }
  void blockFinished(const Block& b, BlockStatus s, std::chrono::nanoseconds) override {
    std::lock_guard lock(m_);
    spans_.push_back({b.id(), open_[b.id()], Clock::now(), s});
  }
  std::vector<Span> spans() const {
    std::lock_guard lock(m_);
    return spans_;
  }
  /// Groups blocks into waves: a block joins the current wave if it started before every block
  /// of that wave finished (they ran at the same time).
  std::vector<std::vector<int>> waves() const {
    auto s = spans();
    std::sort(s.begin(), s.end(), [](auto& a, auto& b) { return a.start < b.start; });
    std::vector<std::vector<int>> w;
    Clock::time_point firstEnd{};
    for (const auto& x : s) {
      if (w.empty() || x.start >= firstEnd) {
        w.push_back({x.id});
        firstEnd = x.end;
      } else {
        w.back().push_back(x.id);
        firstEnd = std::min(firstEnd, x.end);
      }
    }
    for (auto& v : w) std::sort(v.begin(), v.end());
    return w;
  }

 private:
  mutable std::mutex m_;
  std::map<int, Clock::time_point> open_;
  std::vector<Span> spans_;
};

}  // namespace inet::test
