#pragma once
// Internal: the blocks the core itself provides: sub-net execution and its input/output.

#include <memory>
#include <mutex>

#include "logicnet/Block.h"
#include "logicnet/Executor.h"
#include "logicnet/Net.h"

namespace inet {

inline constexpr const char* SubNetType = "Net/SubNet";
inline constexpr const char* NetInputType = "Net/Input";
inline constexpr const char* NetOutputType = "Net/Output";
inline constexpr const char* ForEachType = "Net/ForEach";

class BlockRegistry;
void registerCoreBlocks(BlockRegistry& r);

/// Net/Input: a port of the net when it runs as a sub-net (or is fed by the Session API).
class NetInputBlock : public Block {
 public:
  static BlockInfo describe();
  const std::vector<PortSpec>& outputs() const override { return outs_; }
  void process(ProcessContext& ctx) override;
  void validate(std::vector<std::string>& problems) const override;
  /// The value the enclosing sub-net block (or the Session) feeds in; empty to clear.
  void inject(Value v);
  const Value& injected() const { return injected_; }
  std::string portName() const { return param<std::string>("name"); }
  std::string portType() const { return param<std::string>("type"); }

 protected:
  void paramChanged(std::string_view name) override;

 private:
  std::vector<PortSpec> outs_{{"out", type::Any, "The value fed in"}};
  Value injected_;
};

/// Net/Output: a result of the net when it runs as a sub-net.
class NetOutputBlock : public Block {
 public:
  static BlockInfo describe();
  const std::vector<PortSpec>& inputs() const override { return ins_; }
  const std::vector<PortSpec>& outputs() const override { return outs_; }
  void process(ProcessContext& ctx) override;
  void validate(std::vector<std::string>& problems) const override;
  std::string portName() const { return param<std::string>("name"); }

 protected:
  void paramChanged(std::string_view name) override;

 private:
  std::vector<PortSpec> ins_{{"in", type::Any, "The result to hand out"}};
  std::vector<PortSpec> outs_{{"out", type::Any, "The same value, for blocks after the output (ignored in a sub-net)"}};
};

/// What a loaded sub-net offers the block that runs it: its input and output blocks and the
/// parameters it exposes (as the outer block's parameters, with the inner values as defaults).
struct SubNetInterface {
  std::vector<NetInputBlock*> ins;
  std::vector<NetOutputBlock*> outs;
  std::vector<ParamSpec> params;                        ///< the exposed parameters
  std::vector<std::pair<Block*, std::string>> targets;  ///< per params: the inner block and its parameter
  explicit SubNetInterface(Net& inner);
};

/// The problems of a block that runs sub-net `file` (loaded as `inner`, or not: `loadError`)
/// with ports `ins` and `outs`.
void validateSubNet(const std::string& file, const Net* inner, const std::string& loadError,
                    const std::vector<PortSpec>& ins, const std::vector<PortSpec>& outs, std::vector<std::string>& problems);

/// A block that runs a net file inside (Net/SubNet, Net/ForEach): its ports and the parameters
/// after its own come from that net.
class RunsSubNet : public Block {
 public:
  const std::vector<PortSpec>& inputs() const override { return ins_; }
  const std::vector<PortSpec>& outputs() const override { return outs_; }
  const std::vector<ParamSpec>& params() const override { return params_; }
  /// The net its last run used (null when none is loaded).
  virtual Net* inner() const = 0;

 protected:
  explicit RunsSubNet(std::vector<ParamSpec> own) : params_(std::move(own)) {}
  std::vector<PortSpec> ins_, outs_;
  std::vector<ParamSpec> params_;
};

/// Net/SubNet: runs another .inet file as one block (the paper's CImageNetExecutor).
class SubNetBlock : public RunsSubNet {
 public:
  static BlockInfo describe();
  SubNetBlock();
  ~SubNetBlock() override;
  void process(ProcessContext& ctx) override;
  void reset() override;
  void validate(std::vector<std::string>& problems) const override;
  Net* inner() const override { return inner_.get(); }
  /// Feedback results of the inner net's last run.
  const std::vector<FeedbackResult>& innerFeedback() const { return lastFeedback_; }

 protected:
  void paramChanged(std::string_view name) override;

 private:
  void load();
  std::unique_ptr<Net> inner_;
  std::unique_ptr<Executor> exec_;
  std::string loadError_;
  std::vector<NetInputBlock*> inBlocks_;
  std::vector<NetOutputBlock*> outBlocks_;
  std::vector<std::pair<Block*, std::string>> exposedTargets_;  // per params_[1..]
  std::vector<const void*> lastInputs_;
  std::vector<FeedbackResult> lastFeedback_;
};

/// Net/ForEach: runs a sub-net once for every element of its list inputs, the elements in
/// parallel on the run's threads, and gathers the outputs into lists in input order.
class ForEachBlock : public RunsSubNet {
 public:
  static BlockInfo describe();
  ForEachBlock();
  ~ForEachBlock() override;
  void process(ProcessContext& ctx) override;
  void reset() override;
  void validate(std::vector<std::string>& problems) const override;
  /// The first copy of the sub-net: it ran the last element it was given.
  Net* inner() const override;

 protected:
  void paramChanged(std::string_view name) override;

 private:
  struct Instance;
  void load();
  std::unique_ptr<Instance> makeInstance() const;
  Instance* acquire();
  void release(Instance* instance);
  std::string file_;  // the sub-net's file, resolved
  std::string loadError_;
  std::vector<std::unique_ptr<Instance>> instances_;
  std::vector<Instance*> free_;
  std::mutex poolMutex_;
  std::vector<bool> mapped_;           // per input: iterated (a list) or the same for every element
  std::vector<std::string> badMap_;    // names in 'map' that are no input of the sub-net
  std::size_t ownParams_ = 0;          // params_[ownParams_..] are the sub-net's exposed ones
};

}  // namespace inet
