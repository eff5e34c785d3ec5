#pragma once
// Internal: the run's own copy of a net. An executor runs the copy's blocks, never the net's,
// so the net can be edited while a pass runs. take() brings the copy up to date with the net
// and give() hands the copy's results back to it; both run on the thread that edits the net,
// while no pass runs.

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "logicnet/Net.h"

namespace inet {

struct RunData;

class NetMirror {
 public:
  explicit NetMirror(Net& source);
  ~NetMirror();
  NetMirror(const NetMirror&) = delete;
  NetMirror& operator=(const NetMirror&) = delete;

  /// Takes every change of the net since the last take(): blocks added, removed or replaced
  /// (another type, other ports), parameters, links, feedback rules, exposed parameters,
  /// blocks marked dirty, resets, values fed into Net/Input blocks. A block kept keeps its
  /// state (a video's position, a camera). Returns the net's problems when it does not
  /// validate; the copy is left as it was then.
  std::vector<Problem> take();
  /// Gives the net the results of the last pass: the outputs of the blocks that ran (or lost
  /// their outputs), the parameters feedback loops chose (unless the parameter was edited
  /// meanwhile), and what the blocks of sub-nets computed inside.
  void give(const RunData& run);

  /// The copy the executor compiles and runs.
  Net& copy() { return *copy_; }
  const Net& source() const { return source_; }

 private:
  struct Synced {
    unsigned shape = 0;             // the source block's shapeVersion() when copied
    std::vector<ParamValue> taken;  // its parameter values copied last (give() compares)
  };
  /// Blocks added, removed or replaced; true when the copy's structure changed.
  bool takeBlocks();
  void takeStructure();
  bool sameStructure() const;
  void takeParams(const Block& from, Block& to, Synced& synced, bool fresh);

  Net& source_;
  std::unique_ptr<Net> copy_;
  std::map<int, Synced> synced_;
  std::uint64_t structure_ = 0;  // source structureVersion() copied; 0: never
  std::uint64_t shapes_ = 0;     // Block::shapeEpoch() when the source was last validated
};

}  // namespace inet
