#pragma once
// Blocks about time: streams paired by their capture stamps (Value.h's Stamp).

#include <cstdint>
#include <deque>

#include "logicnet/Block.h"

namespace inet::sync {

/// Sync/Nearest: pairs each value of stream 'a' with the value of stream 'b' nearest in time.
class Nearest : public Block {
  static constexpr In kA{0, "a"}, kB{1, "b"};
  static constexpr Out kOutA{0, "a"}, kOutB{1, "b"}, kDt{2, "dt"}, kDropped{3, "dropped"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
  void reset() override;

 private:
  struct Waiting {
    Value value;
    std::int64_t ns;
  };
  void push(std::deque<Waiting>& q, const Value& v, Stamp& last);
  std::deque<Waiting> a_, b_;
  Stamp lastA_, lastB_;          // the newest stamp queued of each stream
  Value pairA_, pairB_;          // the last pair put out, repeated while no new value comes
  std::int64_t dropped_ = 0;
};

/// Sync/Stamp: a value's capture stamp as numbers.
class StampOf : public Block {
  static constexpr In kValue{0, "value"};
  static constexpr Out kTime{0, "time"}, kSeq{1, "seq"}, kAge{2, "age"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::sync
