#include "logicnet/Session.h"

#include "CoreBlocks.h"
#include "logicnet/NetFile.h"
#include "logicnet/PluginManager.h"

namespace inet {

std::pair<std::string, std::string> splitBlockDot(std::string_view text) {
  auto dot = text.find('.');
  if (dot == std::string_view::npos || dot == 0 || dot + 1 == text.size())
    throw Error("'" + std::string(text) + "' must be BLOCK.NAME (a block's name, a dot, a port or parameter)");
  return {std::string(text.substr(0, dot)), std::string(text.substr(dot + 1))};
}

void injectInput(Block& netInput, Value v) {
  auto* in = dynamic_cast<NetInputBlock*>(&netInput);
  if (!in) throw Error("block '" + netInput.name() + "' is a " + netInput.type() + ", not a " + NetInputType);
  in->inject(std::move(v));
}

Session::Session(const std::string& netFile, RunOptions options) {
  PluginManager::loadGlobalOnce();
  net_ = loadNet(netFile, BlockRegistry::global());
  executor_ = std::make_unique<Executor>(*net_, options);
}

Session::Session(std::unique_ptr<Net> net, RunOptions options) : net_(std::move(net)) {
  executor_ = std::make_unique<Executor>(*net_, options);
}

Session::~Session() = default;

void Session::set(std::string_view blockDotParam, std::string_view value) { net_->setParamText(blockDotParam, value); }

void Session::setInput(std::string_view input, Value value) {
  std::string names;
  for (int id : net_->blockIds())
    if (auto* in = dynamic_cast<NetInputBlock*>(net_->block(id))) {
      if (in->portName() == input) {
        in->inject(std::move(value));
        return;
      }
      names += (names.empty() ? "" : ", ") + in->portName();
    }
  throw Error("the net has no input named '" + std::string(input) + "'" +
              (names.empty() ? std::string(" (it has no Net/Input blocks)") : " (its inputs: " + names + ")"));
}

RunResult Session::run() { return executor_->run(); }
RunResult Session::run(const Passes& passes, PassObserver* observer) { return executor_->run(passes, observer); }

const Value& Session::output(std::string_view blockDotPort) const {
  auto [name, port] = splitBlockDot(blockDotPort);
  Block* b = net_->blockByName(name);
  if (!b) throw Error("no block named '" + name + "' in the net");
  if (port == HistoryOutput && net_->feedback(b->id()) && b->outputIndex(port) < 0) {
    if (const Value* h = executor_->history(b->id())) return *h;
  }
  return b->output(port);
}

}  // namespace inet
