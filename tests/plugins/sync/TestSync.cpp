// Sync/Nearest against a brute-force pairing of the whole streams, and Sync/Stamp.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "BlockHarness.h"
#include "TestUtil.h"

using namespace inet;
using namespace inet::test;

namespace {

Value stamped(std::int64_t payload, std::int64_t ns, std::uint64_t seq) {
  Value v = Value::make<std::int64_t>(type::Int, payload);
  v.setStamp(Stamp{ns, seq});
  return v;
}

std::int64_t dist(std::int64_t x, std::int64_t y) { return x > y ? x - y : y - x; }

// The index in `t` nearest to `x` (the earlier one of a tie).
std::size_t nearest(const std::vector<std::int64_t>& t, std::int64_t x) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < t.size(); ++k)
    if (dist(t[k], x) < dist(t[best], x)) best = k;
  return best;
}

// Every pair of mutual nearest neighbours of the two whole streams at most `tol` apart.
std::set<std::pair<std::size_t, std::size_t>> referencePairs(const std::vector<std::int64_t>& a,
                                                             const std::vector<std::int64_t>& b, std::int64_t tol) {
  std::set<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::size_t j = nearest(b, a[i]);
    if (dist(a[i], b[j]) <= tol && nearest(a, b[j]) == i) pairs.insert({i, j});
  }
  return pairs;
}

struct Streams {
  std::vector<std::int64_t> a, b;
};

// Two cameras: 30 and 20 frames/s (or both 25), with a clock offset and jitter.
Streams cameras(double periodA, double periodB, double offset, double jitter, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  Streams s;
  for (int k = 0; k < n; ++k) {
    s.a.push_back(std::llround((k * periodA + u(rng)) * 1e9));
    s.b.push_back(std::llround((offset + k * periodB + u(rng)) * 1e9));
  }
  return s;
}

// Feeds the streams value by value, in time order (one of each a pass while both last, so that
// the stream that is ahead in time waits), and records the pairs that come out.
struct Fed {
  std::set<std::pair<std::size_t, std::size_t>> pairs;
  std::vector<std::pair<std::size_t, std::size_t>> order;
  std::int64_t dropped = 0;
  int skipped = 0;
};

Fed feed(const Streams& s, double tolerance, std::int64_t queue = 16) {
  Harness h("Sync/Nearest");
  h.set("tolerance", tolerance).set("queue", queue);
  Fed f;
  std::size_t i = 0, j = 0;
  while (i < s.a.size() && j < s.b.size()) {
    // Whichever stream is behind in time delivers its next value; the other repeats its last.
    const bool nextA = i + 1 < s.a.size() && (j + 1 >= s.b.size() || s.a[i + 1] <= s.b[j + 1]);
    h.inputValue("a", stamped(static_cast<std::int64_t>(i), s.a[i], i));
    h.inputValue("b", stamped(static_cast<std::int64_t>(j), s.b[j], j));
    EXPECT_TRUE(h.run()) << h.error();
    if (h.output("a").empty()) {
      ++f.skipped;
    } else {
      const auto pa = static_cast<std::size_t>(h.out<std::int64_t>("a"));
      const auto pb = static_cast<std::size_t>(h.out<std::int64_t>("b"));
      if (f.order.empty() || f.order.back() != std::make_pair(pa, pb)) {
        f.pairs.insert({pa, pb});
        f.order.emplace_back(pa, pb);
        EXPECT_NEAR(h.number("dt"), static_cast<double>(s.b[pb] - s.a[pa]) * 1e-9, 1e-12);
        // The pair's outputs keep their own stamps.
        EXPECT_EQ(h.output("a").stamp().ns, s.a[pa]);
        EXPECT_EQ(h.output("b").stamp().ns, s.b[pb]);
      }
      f.dropped = static_cast<std::int64_t>(h.number("dropped"));
    }
    if (i + 1 >= s.a.size() && j + 1 >= s.b.size()) break;
    if (nextA) ++i; else ++j;
  }
  return f;
}

}  // namespace

TEST(SyncNearest, PairsTheSameValuesAsMutualNearestNeighboursOfTheWholeStreams) {
  struct Case {
    double pa, pb, offset, jitter, tol;
  };
  const Case cases[] = {
      {1 / 30.0, 1 / 20.0, 0.003, 0.002, 0.010},  // two rates
      {0.040, 0.040, 0.012, 0.003, 0.010},        // one rate, out of phase
      {0.040, 0.040, 0.0, 0.0, 0.0},              // hardware-triggered: equal stamps
      {0.033, 0.1, 0.05, 0.004, 0.02},            // a slow second stream
  };
  unsigned seed = 1;
  for (const auto& c : cases) {
    const Streams s = cameras(c.pa, c.pb, c.offset, c.jitter, 120, seed++);
    const auto tol = static_cast<std::int64_t>(std::llround(c.tol * 1e9));
    const Fed f = feed(s, c.tol, 1000);
    const auto want = referencePairs(s.a, s.b, tol);
    ASSERT_FALSE(want.empty());
    // Pairs at the very end may still wait for later values that never come.
    auto settled = [&](std::set<std::pair<std::size_t, std::size_t>> p) {
      std::erase_if(p, [&](const auto& q) { return q.first + 2 >= s.a.size() || q.second + 2 >= s.b.size(); });
      return p;
    };
    const auto got = settled(f.pairs), expected = settled(want);
    EXPECT_GT(expected.size(), 20u);
    EXPECT_EQ(got, expected) << "periods " << c.pa << " / " << c.pb << ", tolerance " << c.tol;
    for (const auto& [i, j] : f.pairs) EXPECT_LE(dist(s.a[i], s.b[j]), tol);
    // Pairs come out in time order, each value in one pair at most.
    for (std::size_t k = 1; k < f.order.size(); ++k) {
      EXPECT_GT(f.order[k].first, f.order[k - 1].first);
      EXPECT_GT(f.order[k].second, f.order[k - 1].second);
    }
    // Every value that came before the last pair is in a pair or counted as dropped.
    const auto [li, lj] = f.order.back();
    EXPECT_EQ(static_cast<std::int64_t>(li + 1 + lj + 1), static_cast<std::int64_t>(2 * f.order.size()) + f.dropped)
        << "periods " << c.pa << " / " << c.pb;
    EXPECT_GT(f.skipped, 0);
  }
}

TEST(SyncNearest, EqualStampsPairAtOnceAndAReRunRepeatsThePair) {
  Harness h("Sync/Nearest");
  h.set("tolerance", 0.0);
  for (std::int64_t k = 0; k < 5; ++k) {
    h.inputValue("a", stamped(k, k * 40000000, static_cast<std::uint64_t>(k)));
    h.inputValue("b", stamped(100 + k, k * 40000000, static_cast<std::uint64_t>(k)));
    ASSERT_TRUE(h.run()) << h.error();
    ASSERT_FALSE(h.output("a").empty()) << "pass " << k;
    EXPECT_EQ(h.out<std::int64_t>("a"), k);
    EXPECT_EQ(h.out<std::int64_t>("b"), 100 + k);
    EXPECT_EQ(h.number("dt"), 0);
    EXPECT_EQ(h.number("dropped"), 0);
    EXPECT_EQ(h.output("dt").stamp().ns, k * 40000000);
  }
  // The same values again (a feedback loop re-running the pass): the same pair, nothing dropped.
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_EQ(h.out<std::int64_t>("a"), 4);
  EXPECT_EQ(h.number("dropped"), 0);
}

TEST(SyncNearest, ValuesWithoutAPartnerAreDroppedAndCounted) {
  // b is 30 ms behind a; with a 10 ms tolerance nothing pairs, and the queue stays bounded.
  Harness h("Sync/Nearest");
  h.set("tolerance", 0.010).set("queue", std::int64_t{4});
  for (std::int64_t k = 0; k < 20; ++k) {
    h.inputValue("a", stamped(k, k * 100000000, static_cast<std::uint64_t>(k)));
    h.inputValue("b", stamped(k, k * 100000000 + 30000000, static_cast<std::uint64_t>(k)));
    ASSERT_TRUE(h.run()) << h.error();
    EXPECT_TRUE(h.output("a").empty());
  }
  EXPECT_EQ(h.block().output("dropped").empty(), true);
  // Now a partner: a at 2.03 s for b's 2.03 s. What waited is dropped, and says so.
  h.inputValue("a", stamped(99, 2030000000, 20));
  h.inputValue("b", stamped(99, 2030000000, 20));
  ASSERT_TRUE(h.run()) << h.error();
  ASSERT_FALSE(h.output("a").empty());
  EXPECT_EQ(h.out<std::int64_t>("a"), 99);
  // 21 values of each stream, one pair: the other 40 were dropped.
  EXPECT_EQ(h.number("dropped"), 40);
}

TEST(SyncNearest, UnstampedInputsAndTimeGoingBackAreClearErrors) {
  Harness h("Sync/Nearest");
  h.input("a", std::int64_t{1}, type::Int).inputValue("b", stamped(1, 5, 0));
  EXPECT_FALSE(h.run());
  EXPECT_TRUE(contains(h.error(), "input 'a' (int) has no time stamp")) << h.error();
  Harness back("Sync/Nearest");
  back.inputValue("a", stamped(1, 1000, 1)).inputValue("b", stamped(1, 1000, 1));
  ASSERT_TRUE(back.run()) << back.error();
  back.inputValue("a", stamped(2, 500, 2));
  EXPECT_FALSE(back.run());
  EXPECT_TRUE(contains(back.error(), "go back in time")) << back.error();
}

TEST(SyncStamp, GivesTimeSequenceAndAge) {
  Harness h("Sync/Stamp");
  const auto now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                       std::chrono::system_clock::now().time_since_epoch())
                       .count();
  h.inputValue("value", stamped(3, now - 250000000, 17));
  ASSERT_TRUE(h.run()) << h.error();
  EXPECT_NEAR(h.number("time"), static_cast<double>(now) * 1e-9 - 0.25, 1e-6);
  EXPECT_EQ(h.number("seq"), 17);
  EXPECT_GE(h.number("age"), 0.25);
  EXPECT_LT(h.number("age"), 60);  // seconds: even a very slow machine
  Harness u("Sync/Stamp");
  u.input("value", std::int64_t{1}, type::Int);
  EXPECT_FALSE(u.run());
  EXPECT_TRUE(contains(u.error(), "has no time stamp")) << u.error();
}
