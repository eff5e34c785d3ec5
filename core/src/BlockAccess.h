#pragma once
// Internal: the executor's access to a block's slots, hidden from block authors.
#include "logicnet/Block.h"
#include "logicnet/Net.h"

namespace inet {

struct BlockAccess {
  static Value* outputs(Block& b) { return b.outputs_.data(); }
  static void clearOutputs(Block& b) {
    for (auto& v : b.outputs_) v = Value();
  }
  static void clean(Block& b) { b.dirty_.store(false, std::memory_order_release); }
  static void setParam(Block& b, int index, ParamValue v) {
    const auto k = static_cast<std::size_t>(index);
    const bool observed = b.net_ && b.net_->observed();  // (a feedback iteration: usually not)
    ParamValue before;
    bool beforeSet = false;
    if (observed) {
      before = b.values_[k];
      beforeSet = b.set_[k] != 0;
    }
    b.setParamUnchecked(index, std::move(v));
    const std::string name = b.params()[k].name;  // (paramChanged() may change params())
    b.paramChanged(name);
    if (observed) b.notifyParam(name, before, beforeSet);
  }
  static const ParamValue& value(const Block& b, int index) { return b.values_[static_cast<std::size_t>(index)]; }
  static const std::string& baseDir(const Block& b) { return b.baseDir_; }
  /// Sets a parameter the way a run left it, without making the block dirty: a feedback
  /// loop's chosen value handed back to the net the run copied.
  static void setQuietly(Block& b, int index, ParamValue v) {
    const bool wasDirty = b.isDirty();
    setParam(b, index, std::move(v));
    if (!wasDirty) clean(b);
  }
};

}  // namespace inet
