#include "SyncBlocks.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "logicnet/Clock.h"

namespace inet::sync {

namespace {

const Value& stamped(ProcessContext& ctx, int port, const char* name) {
  const Value& v = ctx.value(port);
  if (!v.stamp().valid())
    throw Error(std::string("input '") + name + "' (" + v.type() +
                ") has no time stamp: Sync/Nearest pairs values of stamped streams (cameras, videos, "
                "recordings, and what is computed from them)");
  return v;
}

std::int64_t distance(std::int64_t x, std::int64_t y) { return x > y ? x - y : y - x; }

}  // namespace

// ---- Sync/Nearest -------------------------------------------------------------------------

BlockInfo Nearest::describe() {
  return BlockInfo("Sync/Nearest",
                   "Pairs two streams by their capture stamps: each value of 'a' with the value of 'b' nearest to "
                   "it in time, when the two are also each other's nearest and no later value can come nearer, "
                   "and they are at most 'tolerance' apart. Values wait in a queue for their partner, so a pair "
                   "comes out a pass after the later of the two arrived; a pass with no new pair skips the "
                   "blocks that depend on it. Values that find no partner are dropped and counted.")
      .in(kA, type::Any, "A stamped stream (e.g. the left camera)")
      .in(kB, type::Any, "A second stamped stream (e.g. the right camera)")
      .out(kOutA, type::Any, "The value of 'a' of the pair")
      .out(kOutB, type::Any, "The value of 'b' of the pair")
      .out(kDt, type::Double, "The pair's stamp of 'b' minus that of 'a', in seconds")
      .out(kDropped, type::Int, "Values of either stream dropped without a partner since the start")
      .param(ParamSpec::real("tolerance", 0.010, 0, 3600, 0.001)
                 .withDoc("Largest time between the two values of a pair, in seconds"))
      .param(ParamSpec::integer("queue", 16, 1, 10000)
                 .withDoc("Values of each stream kept while they wait for a partner; older ones are dropped"));
}

void Nearest::reset() {
  a_.clear();
  b_.clear();
  lastA_ = lastB_ = Stamp();
  pairA_ = pairB_ = Value();
  dropped_ = 0;
}

void Nearest::push(std::deque<Waiting>& q, const Value& v, Stamp& last) {
  if (v.stamp() == last) return;  // the same value again (a re-run within the pass)
  if (last.valid() && v.stamp().ns < last.ns)
    throw Error("input stamps go back in time (" + v.stamp().text() + " after " + last.text() +
                "): reset the net to start the streams again");
  last = v.stamp();
  q.push_back({v, v.stamp().ns});
  const auto cap = static_cast<std::size_t>(param<std::int64_t>("queue"));
  while (q.size() > cap) {
    q.pop_front();
    ++dropped_;
  }
}

void Nearest::process(ProcessContext& ctx) {
  const Value& a = stamped(ctx, kA, "a");
  const Value& b = stamped(ctx, kB, "b");
  const Stamp beforeA = lastA_, beforeB = lastB_;
  push(a_, a, lastA_);
  push(b_, b, lastB_);
  const bool fresh = !(lastA_ == beforeA) || !(lastB_ == beforeB);
  const auto tol = static_cast<std::int64_t>(std::llround(param<double>("tolerance") * 1e9));

  auto emit = [&] {
    ctx.setStamp(pairA_.stamp().ns >= pairB_.stamp().ns ? pairA_.stamp() : pairB_.stamp());
    ctx.setOutput(kOutA, pairA_);
    ctx.setOutput(kOutB, pairB_);
    ctx.out(kDt, static_cast<double>(pairB_.stamp().ns - pairA_.stamp().ns) * 1e-9);
    ctx.out(kDropped, dropped_);
  };
  if (!fresh) {  // nothing new arrived: the pass is run again (a feedback loop), so is its pair
    if (pairA_.empty()) {
      ctx.skipPass();
      return;
    }
    emit();
    return;
  }

  // The nearest value in `q` to time t: its index (or -1) and distance.
  auto nearestIn = [](const std::deque<Waiting>& q, std::int64_t t, std::int64_t& best) {
    int at = -1;
    best = std::numeric_limits<std::int64_t>::max();
    for (std::size_t k = 0; k < q.size(); ++k) {
      const std::int64_t d = distance(q[k].ns, t);
      if (d < best) {  // the earlier of two equally near values wins
        best = d;
        at = static_cast<int>(k);
      }
    }
    return at;
  };

  // The oldest decided pair: mutual nearest neighbours, within the tolerance, and final (a later
  // value of either stream comes at or after the newest one queued, so no nearer one can come).
  int pa = -1, pb = -1;
  for (std::size_t i = 0; i < a_.size() && pa < 0; ++i) {
    std::int64_t d = 0, back = 0;
    const int j = nearestIn(b_, a_[i].ns, d);
    if (j < 0 || d > tol) continue;
    if (nearestIn(a_, b_[static_cast<std::size_t>(j)].ns, back) != static_cast<int>(i)) continue;
    const bool finalForA = lastB_.ns - a_[i].ns >= d;
    const bool finalForB = lastA_.ns - b_[static_cast<std::size_t>(j)].ns >= d;
    if (finalForA && finalForB) {
      pa = static_cast<int>(i);
      pb = j;
    }
  }

  // Values that can no longer be paired: nothing queued is within the tolerance and every later
  // value of the other stream will be further away.
  auto prune = [&](std::deque<Waiting>& q, const std::deque<Waiting>& other, const Stamp& otherLast) {
    while (!q.empty()) {
      std::int64_t d = 0;
      const bool near = nearestIn(other, q.front().ns, d) >= 0 && d <= tol;
      if (near || otherLast.ns - q.front().ns <= tol) break;
      q.pop_front();
      ++dropped_;
    }
  };

  if (pa < 0) {
    prune(a_, b_, lastB_);
    prune(b_, a_, lastA_);
    ctx.skipPass();
    return;
  }
  // What waited before the pair in either queue never found a partner.
  dropped_ += pa + pb;
  pairA_ = a_[static_cast<std::size_t>(pa)].value;
  pairB_ = b_[static_cast<std::size_t>(pb)].value;
  a_.erase(a_.begin(), a_.begin() + pa + 1);
  b_.erase(b_.begin(), b_.begin() + pb + 1);
  emit();
}

// ---- Sync/Stamp ---------------------------------------------------------------------------

BlockInfo StampOf::describe() {
  return BlockInfo("Sync/Stamp",
                   "The capture stamp a value carries, as numbers: when its data was captured, its frame number "
                   "in the source, and how long ago that was (the latency of a live source up to here).")
      .in(kValue, type::Any, "Any stamped value (from a camera, a video, a recording, or computed from them)")
      .out(kTime, type::Double, "Capture time in seconds (from the Unix epoch for live sources)")
      .out(kSeq, type::Int, "Frame number within its source, from 0")
      .out(kAge, type::Double, "Seconds from the capture to now by the system clock (meaningful for live sources)");
}

void StampOf::process(ProcessContext& ctx) {
  const Value& v = ctx.value(kValue);
  const Stamp s = v.stamp();
  if (!s.valid())
    throw Error(std::string("input 'value' (") + v.type() + ") has no time stamp: it does not come from a stream source");
  const std::int64_t now = wallClockNs();
  ctx.out(kTime, s.seconds());
  ctx.out(kSeq, static_cast<std::int64_t>(s.seq));
  ctx.out(kAge, static_cast<double>(now - s.ns) * 1e-9);
}

}  // namespace inet::sync
