#pragma once
// The base class of every function block (the paper's CBlock).

#include <atomic>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "logicnet/BlockInfo.h"
#include "logicnet/Error.h"
#include "logicnet/Events.h"
#include "logicnet/Ports.h"
#include "logicnet/Types.h"
#include "logicnet/Value.h"

namespace inet {

class Block;
class BlockRegistry;
class Net;
struct RunState;

/// What process() sees: its inputs, its output slots, the run it belongs to.
/// Created by the executor on the stack for each execution; never stored.
class ProcessContext {
 public:
  ProcessContext(Block& block, const Value* const* inputs, Value* outputs, RunState* run)
      : block_(block), inputs_(inputs), outputs_(outputs), run_(run) {}

  Block& block() const { return block_; }

  /// True when input `i` is linked and carries a value.
  bool has(int i) const { return inputs_[i] && !inputs_[i]->empty(); }
  bool has(std::string_view port) const;
  /// Repeated inputs (Ports.h): how many the group has, the k-th one's index (throws an Error
  /// naming the port when k is outside the group), and the accessors by group member.
  int count(InGroup g) const;
  int index(InGroup::Item port) const;
  bool has(InGroup::Item port) const;
  const Value& value(InGroup::Item port) const { return value(index(port)); }
  template <class T>
  const T& in(InGroup::Item port) const { return in<T>(index(port)); }
  double number(InGroup::Item port) const { return number(index(port)); }
  /// The value at input `i`; throws an Error naming block and port when it is missing.
  const Value& value(int i) const;
  const Value& value(std::string_view port) const;
  /// The payload at input `i` as a T; throws an Error naming block, port and types when the
  /// value is missing or of another type.
  template <class T>
  const T& in(int i) const {
    const Value& v = value(i);
    if (!v.is<T>()) wrongType(i, v);
    return v.get<T>();
  }
  template <class T>
  const T& in(std::string_view port) const { return in<T>(inputIndex(port)); }
  /// A numeric input (int, double or bool) as double.
  double number(int i) const;
  double number(std::string_view port) const { return number(inputIndex(port)); }

  /// Sets output `i`. The value's data type must be accepted by the port.
  void setOutput(int i, Value v);
  void setOutput(std::string_view port, Value v) { setOutput(outputIndex(port), std::move(v)); }
  /// Wraps `payload` as a value of the output port's data type.
  template <class T>
  void out(int i, T payload) { setOutput(i, Value::make<T>(outputType(i), std::move(payload))); }
  template <class T>
  void out(std::string_view port, T payload) { out<T>(outputIndex(port), std::move(payload)); }

  /// The stamp this execution's outputs carry (Value.h): the one set with setStamp(), else the
  /// latest stamp of the inputs (invalid when no input is stamped). An output value that has a
  /// stamp of its own keeps it.
  Stamp stamp() const;
  /// Stream and hardware sources stamp what they capture; call it before setting the outputs.
  void setStamp(const Stamp& s);
  /// Ends this execution without outputs and without an error (a synchroniser with no pair
  /// this pass): the block's dependants are skipped quietly, the next pass runs it again.
  void skipPass() { skipped_ = true; }
  bool skipped() const { return skipped_; }

  /// True once the run is being cancelled; long computations should poll it and return.
  bool cancelled() const;
  /// A Stream source calls this in the pass that outputs its last value: that pass completes,
  /// then the runner stops. (A source with no data at all throws instead.)
  void endOfStream();
  /// The index of the current pass (frame), from 0.
  std::uint64_t pass() const;
  /// Adds an event for this block to the run's log.
  void log(LogLevel level, std::string text) const;
  /// For blocks that run nested executions (sub-nets): the run's cancel flag and log.
  std::atomic<bool>* cancelFlag() const;
  EventLog* eventLog() const;

  int inputIndex(std::string_view port) const;
  int outputIndex(std::string_view port) const;

 private:
  [[noreturn]] void wrongType(int i, const Value& v) const;
  const char* outputType(int i) const;

  Block& block_;
  const Value* const* inputs_;
  Value* outputs_;
  RunState* run_;
  mutable Stamp stamp_;
  mutable bool stampKnown_ = false;
  bool skipped_ = false;
};

/// A function block. Derive, give the class a `static BlockInfo describe()`, implement
/// process(), and register it with BlockRegistry::add<T>() in a plug-in.
///
///   class Invert : public inet::Block {
///    public:
///     static inet::BlockInfo describe() {
///       return inet::BlockInfo("Arithmetic/Invert", "255 - pixel.")
///           .in("image", inet::type::Image, "8-bit image")
///           .out("image", inet::type::Image, "Inverted image");
///     }
///     void process(inet::ProcessContext& c) override {
///       cv::Mat o; cv::bitwise_not(c.in<cv::Mat>(0), o); c.out(0, o);
///     }
///   };
///
/// Thread-safety: the executor calls process() of one block from one thread at a time;
/// different blocks run concurrently. Parameters must not be changed while the net runs.
class Block {
 public:
  Block() = default;
  virtual ~Block();
  Block(const Block&) = delete;
  Block& operator=(const Block&) = delete;

  /// Reads inputs, computes, writes outputs. Throw (any std::exception) to fail the block
  /// with that message; its dependants are skipped, other branches go on.
  virtual void process(ProcessContext& ctx) = 0;
  /// Forgets state kept across passes (sequence position, counters, history).
  virtual void reset() {}
  /// Adds what keeps this block from running (a sub-net that cannot be loaded, say) to
  /// `problems`, one sentence each; called by Net::validate().
  virtual void validate(std::vector<std::string>& /*problems*/) const {}

  const BlockInfo& info() const { return *info_; }
  const std::string& type() const { return info_->type; }
  int id() const { return id_; }
  const std::string& name() const { return name_; }

  /// Instance ports and parameters: the static ones, unless the block derives them from its
  /// configuration (a sub-net block takes them from its inner net).
  virtual const std::vector<PortSpec>& inputs() const {
    return info_->inputGroups.empty() ? info_->inputs : groupedInputs_;
  }
  virtual const std::vector<PortSpec>& outputs() const { return info_->outputs; }
  virtual const std::vector<ParamSpec>& params() const { return info_->params; }
  int inputIndex(std::string_view port) const;
  int outputIndex(std::string_view port) const;
  int paramIndex(std::string_view name) const;
  /// Repeated inputs (BlockInfo::repeatedIn): the number of ports group `g` has now, and the
  /// index of its first port (0 and -1 for a group the block does not have).
  int groupCount(int g) const;
  int groupStart(int g) const;
  /// Why the repeated inputs could not follow their parameter (a bad name in a list), or "".
  const std::string& portsProblem() const { return portsProblem_; }
  const ParamSpec* findParam(std::string_view name) const;

  /// The current value; throws ParamError for an unknown name.
  const ParamValue& paramValue(std::string_view name) const;
  /// Typed access: int / std::int64_t / double / bool / std::string. An Enum parameter read
  /// as an integer gives the index of its choice.
  template <class T>
  T param(std::string_view name) const;
  /// Sets a parameter. An unknown name, a wrong type or a value out of range throws
  /// ParamError("threshold.value: 300 is outside [0, 255]"); the value is never clamped.
  /// Marks the block dirty.
  void setParam(std::string_view name, const ParamValue& v);
  /// Parses `text` as the parameter's kind, then setParam().
  void setParamText(std::string_view name, std::string_view text);
  /// True when the parameter was set explicitly (it is then written to .inet files).
  bool isParamSet(std::string_view name) const;
  /// Takes a parameter back to its default, as if it had never been set (files then leave it
  /// out). Throws ParamError for an unknown name.
  void resetParam(std::string_view name);

  /// The outputs of the last execution.
  const std::vector<Value>& outputValues() const { return outputs_; }
  const Value& output(std::string_view port) const;

  /// Dirty blocks are recomputed by the next incremental run.
  bool isDirty() const { return dirty_.load(std::memory_order_acquire); }
  void markDirty() { dirty_.store(true, std::memory_order_release); }
  /// Changes whenever the instance's ports or parameters change (see refreshInstance()).
  unsigned shapeVersion() const { return shapeVersion_; }
  /// Changes whenever any block's ports or parameters change; executors recompile then.
  static std::uint64_t shapeEpoch();

 protected:
  /// Called after a parameter took a new valid value.
  virtual void paramChanged(std::string_view /*name*/) {}
  /// Blocks whose params()/inputs()/outputs() change call this afterwards: values of
  /// parameters that still exist are kept, new ones take their defaults.
  void refreshInstance();
  /// The directory relative paths in parameters are resolved against (the .inet's folder).
  const std::string& baseDir() const { return baseDir_; }

 public:
  /// Sets the directory relative paths are resolved against (the loader sets the .inet's).
  void setBaseDir(std::string dir) { baseDir_ = std::move(dir); }

 protected:

 private:
  friend class BlockRegistry;
  friend class Net;
  friend class Executor;
  friend class ProcessContext;
  friend struct BlockAccess;
  friend void initBlock(Block&, const BlockInfo&, const BlockRegistry*);
  friend const BlockRegistry* registryOf(const Block&);
  void setParamUnchecked(int index, ParamValue v);
  // Tells the net's observers (NetChange::ParamChanged) what the parameter was before.
  void notifyParam(std::string_view name, const ParamValue& before, bool beforeSet);
  // Parameter values and output slots for the current params()/outputs(); `dropped` receives
  // the values set for parameters that are gone.
  void rebuildSlots(std::vector<std::pair<std::string, ParamValue>>* dropped = nullptr);
  bool rebuildGroups();  // the repeated inputs for the current counts; true when they changed

  const BlockInfo* info_ = nullptr;
  int id_ = 0;
  std::string name_;
  std::string baseDir_;
  std::vector<ParamValue> values_;
  std::vector<char> set_;
  std::vector<Value> outputs_;
  std::vector<const char*> outputTypes_;  // interned output type ids
  std::vector<std::string> oldNames_;     // parameter names values_ belongs to
  std::vector<PortSpec> groupedInputs_;   // fixed and repeated inputs, when the class has groups
  std::vector<int> groupCounts_;
  std::string portsProblem_;
  const BlockRegistry* registry_ = nullptr;
  Net* net_ = nullptr;  // the net the block is in (set by Net), for its observers
  unsigned shapeVersion_ = 0;
  std::atomic<bool> dirty_{true};
};

/// Resolves `path` against `base` unless it is absolute or base is empty.
std::string resolvePath(const std::string& base, const std::string& path);
/// resolvePath() for a file a block is about to write: also creates its missing folders (when
/// that fails, writing the file fails and the block reports it).
std::string resolveOutputPath(const std::string& base, const std::string& path);

template <>
std::int64_t Block::param<std::int64_t>(std::string_view name) const;
template <>
int Block::param<int>(std::string_view name) const;
template <>
double Block::param<double>(std::string_view name) const;
template <>
bool Block::param<bool>(std::string_view name) const;
template <>
std::string Block::param<std::string>(std::string_view name) const;

}  // namespace inet
