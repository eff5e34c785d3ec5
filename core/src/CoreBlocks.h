#pragma once
// Internal: the blocks the core itself provides: sub-net execution and its input/output.

#include <memory>

#include "logicnet/Block.h"
#include "logicnet/Executor.h"
#include "logicnet/Net.h"

namespace inet {

inline constexpr const char* SubNetType = "Net/SubNet";
inline constexpr const char* NetInputType = "Net/Input";
inline constexpr const char* NetOutputType = "Net/Output";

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

/// Net/SubNet: runs another .inet file as one block (the paper's CImageNetExecutor).
class SubNetBlock : public Block {
 public:
  static BlockInfo describe();
  SubNetBlock();
  ~SubNetBlock() override;
  const std::vector<PortSpec>& inputs() const override { return ins_; }
  const std::vector<PortSpec>& outputs() const override { return outs_; }
  const std::vector<ParamSpec>& params() const override { return params_; }
  void process(ProcessContext& ctx) override;
  void reset() override;
  void validate(std::vector<std::string>& problems) const override;
  Net* inner() const { return inner_.get(); }
  /// Feedback results of the inner net's last run.
  const std::vector<FeedbackResult>& innerFeedback() const { return lastFeedback_; }

 protected:
  void paramChanged(std::string_view name) override;

 private:
  void load();
  std::unique_ptr<Net> inner_;
  std::unique_ptr<Executor> exec_;
  std::string loadError_;
  std::vector<PortSpec> ins_, outs_;
  std::vector<ParamSpec> params_;
  std::vector<NetInputBlock*> inBlocks_;
  std::vector<NetOutputBlock*> outBlocks_;
  std::vector<std::pair<Block*, std::string>> exposedTargets_;  // per params_[1..]
  std::vector<const void*> lastInputs_;
  std::vector<FeedbackResult> lastFeedback_;
};

}  // namespace inet
