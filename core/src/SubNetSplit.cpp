#include "logicnet/SubNetSplit.h"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

#include "CoreBlocks.h"
#include "logicnet/Error.h"
#include "logicnet/NetFile.h"
#include "logicnet/Types.h"

namespace inet {

namespace {

std::string nameOf(const Net& net, int id) {
  const Block* b = net.block(id);
  return b ? "'" + b->name() + "'" : "block " + std::to_string(id);
}

/// The first of `name`, `alternative`, `alternative_2`, `alternative_3` ... not in `taken`.
std::string freeIn(std::set<std::string>& taken, const std::string& name, const std::string& alternative) {
  std::string n = isValidBlockName(name) ? name : std::string("port");
  if (taken.count(n)) n = isValidBlockName(alternative) ? alternative : n;
  if (taken.count(n))
    for (int k = 2;; ++k)
      if (std::string c = n + "_" + std::to_string(k); !taken.count(c)) {
        n = c;
        break;
      }
  taken.insert(n);
  return n;
}

/// The first of `want`, `alternative`, `alternative_2` ... that no block of `net` has.
std::string freeBlockName(const Net& net, const std::string& want, const std::string& alternative) {
  if (!net.blockByName(want)) return want;
  if (!net.blockByName(alternative)) return alternative;
  for (int k = 2;; ++k)
    if (std::string c = alternative + "_" + std::to_string(k); !net.blockByName(c)) return c;
}

std::string portType(const Net& net, int block, const std::string& port, bool output) {
  const Block* b = net.block(block);
  if (!b) return type::Any;
  for (const PortSpec& p : output ? b->outputs() : b->inputs())
    if (p.name == port) return p.type;
  return type::Any;
}

std::filesystem::path absolute(const std::string& dir) {
  std::error_code ec;
  std::filesystem::path p = std::filesystem::absolute(dir.empty() ? "." : dir, ec);
  return p.lexically_normal();
}

}  // namespace

SubNetSplit splitSubNet(const Net& net, const std::vector<int>& ids, const std::string& baseDir,
                        const std::string& innerDir) {
  if (ids.empty()) throw Error("select the blocks to group into a sub-net first");
  std::set<int> sel;
  for (int id : ids) {
    if (!net.block(id)) throw Error("cannot group block " + std::to_string(id) + ": the net has no such block");
    sel.insert(id);
  }
  auto inside = [&](int id) { return sel.count(id) > 0; };

  // Feedback: a rule goes inside only with its block, every block whose parameter it drives and
  // the evaluator that closes the loop.
  for (const FeedbackRule& r : net.feedbackRules()) {
    std::vector<int> parts{r.block};
    for (const FeedbackParam& p : r.params)
      if (p.block) parts.push_back(p.block);
    if (const Link* back = net.linkInto(r.block, FeedbackInput)) parts.push_back(back->fromBlock);
    bool any = false, all = true;
    for (int id : parts) {
      any = any || inside(id);
      all = all && inside(id);
    }
    if (any && !all) {
      std::string names;
      for (int id : parts) names += (names.empty() ? "" : ", ") + nameOf(net, id) + (inside(id) ? " (selected)" : " (not selected)");
      throw Error("cannot group: the feedback loop of " + nameOf(net, r.block) +
                  " crosses the border of the selection (" + names +
                  "); select the whole loop or none of it");
    }
  }
  for (const Link& l : net.links())
    if (l.feedback && inside(l.fromBlock) != inside(l.toBlock))
      throw Error("cannot group: the feedback link " + nameOf(net, l.fromBlock) + "." + l.fromPort + " -> " +
                  nameOf(net, l.toBlock) + "." + l.toPort + " crosses the border of the selection");
  for (const ExposedParam& e : net.exposedParams())
    if (inside(e.block))
      throw Error("cannot group: the net exposes '" + net.block(e.block)->name() + "." + e.param + "' as '" + e.as +
                  "'; remove that exposure first");
  // A path that leaves the selection and comes back would put the sub-net block in a cycle.
  for (const Link& l : net.links()) {
    if (l.feedback || !inside(l.fromBlock) || inside(l.toBlock)) continue;
    for (int d : net.downstream(l.toBlock))
      if (inside(d))
        throw Error("cannot group: the path " + nameOf(net, l.fromBlock) + " -> " + nameOf(net, l.toBlock) +
                    " -> ... -> " + nameOf(net, d) +
                    " leaves the selection and comes back into it; select the blocks in between too");
  }

  SubNetSplit out;
  out.grouped.assign(sel.begin(), sel.end());
  out.inner = loadNetFromString(saveNetToString(net), net.fileName().empty() ? "grouped.inet" : net.fileName(),
                                baseDir, net.registry());
  Net& in = *out.inner;
  for (int id : in.blockIds())
    if (!inside(id)) in.removeBlock(id);
  in.setDescription({});
  in.setDesignerState({});
  in.setFileName({});

  // Paths that were relative to the outer folder, made relative to the inner one.
  const std::filesystem::path from = absolute(baseDir), to = absolute(innerDir);
  for (int id : in.blockIds()) {
    Block* b = in.block(id);
    b->setBaseDir(innerDir);
    for (const ParamSpec& p : b->params()) {
      if (p.kind != ParamKind::Path) continue;
      std::string v = b->param<std::string>(p.name);
      if (v.empty() || std::filesystem::path(v).is_absolute()) continue;
      std::string moved = (from / v).lexically_normal().lexically_relative(to).generic_string();
      if (!moved.empty() && moved != v) b->setParamText(p.name, moved);
    }
  }

  double minX = std::numeric_limits<double>::max(), minY = minX, maxX = std::numeric_limits<double>::lowest();
  for (int id : out.grouped) {
    auto [x, y] = net.position(id);
    minX = std::min(minX, x);
    minY = std::min(minY, y);
    maxX = std::max(maxX, x);
  }
  out.x = minX;
  out.y = minY;

  std::set<std::string> inNames, outNames;
  std::map<std::pair<int, std::string>, int> inputFor;   // outer source -> inner Net/Input id
  std::map<std::pair<int, std::string>, int> outputFor;  // inner source -> inner Net/Output id
  std::map<int, std::size_t> portOf;                     // Net/Input or Net/Output id -> index in inputs/outputs
  double inY = minY, outY = minY;
  for (const Link& l : net.links()) {
    if (l.feedback || inside(l.fromBlock) == inside(l.toBlock)) continue;
    if (inside(l.toBlock)) {  // from outside into the group
      auto key = std::make_pair(l.fromBlock, l.fromPort);
      auto it = inputFor.find(key);
      if (it == inputFor.end()) {
        std::string t = portType(net, l.fromBlock, l.fromPort, true);
        if (t == type::Any) t = portType(net, l.toBlock, l.toPort, false);
        std::string name = freeIn(inNames, l.toPort, net.block(l.toBlock)->name() + "_" + l.toPort);
        int id = in.addBlock(NetInputType, freeBlockName(in, name, "in_" + name));
        in.block(id)->setParamText("name", name);
        in.block(id)->setParamText("type", t);
        in.setPosition(id, minX - 250, inY);
        inY += 110;
        portOf[id] = out.inputs.size();
        out.inputs.push_back({name, t, {}});
        it = inputFor.emplace(key, id).first;
      }
      SubNetPort& port = out.inputs[portOf[it->second]];
      if (port.outside.empty()) port.outside.push_back({l.fromBlock, l.fromPort, 0, port.name, false});
      if (std::string why = in.connect({it->second, "out", l.toBlock, l.toPort, false}); !why.empty())
        throw Error("cannot group: " + why);
    } else {  // from the group to outside
      auto key = std::make_pair(l.fromBlock, l.fromPort);
      auto it = outputFor.find(key);
      if (it == outputFor.end()) {
        std::string t = portType(net, l.fromBlock, l.fromPort, true);
        if (t == type::Any) t = portType(net, l.toBlock, l.toPort, false);
        std::string name = freeIn(outNames, l.fromPort, net.block(l.fromBlock)->name() + "_" + l.fromPort);
        int id = in.addBlock(NetOutputType, freeBlockName(in, name, "out_" + name));
        in.block(id)->setParamText("name", name);
        in.block(id)->setParamText("type", t);
        in.setPosition(id, maxX + 250, outY);
        outY += 110;
        if (std::string why = in.connect({l.fromBlock, l.fromPort, id, "in", false}); !why.empty())
          throw Error("cannot group: " + why);
        portOf[id] = out.outputs.size();
        out.outputs.push_back({name, t, {}});
        it = outputFor.emplace(key, id).first;
      }
      SubNetPort& port = out.outputs[portOf[it->second]];
      port.outside.push_back({0, port.name, l.toBlock, l.toPort, false});
    }
  }
  return out;
}

int applySubNetSplit(Net& net, const SubNetSplit& split, const std::string& netParam, const std::string& name,
                     const std::string& baseDir) {
  for (int id : split.grouped)
    if (net.block(id)) net.removeBlock(id);
  const std::string want = isValidBlockName(name) ? name : std::string("subnet");
  int id = net.addBlock(SubNetType, freeBlockName(net, want, want + "_net"));
  Block* b = net.block(id);
  b->setBaseDir(baseDir);
  b->setParamText("net", netParam);
  net.setPosition(id, split.x, split.y);
  auto has = [](const std::vector<PortSpec>& ports, const std::string& n) {
    return std::any_of(ports.begin(), ports.end(), [&](const PortSpec& p) { return p.name == n; });
  };
  for (const SubNetPort& p : split.inputs) {
    if (!has(b->inputs(), p.name))
      throw Error("the sub-net '" + netParam + "' has no input '" + p.name + "' (is it saved?)");
    for (const Link& o : p.outside)
      if (std::string why = net.connect({o.fromBlock, o.fromPort, id, p.name, false}); !why.empty())
        throw Error("cannot link the sub-net's input '" + p.name + "': " + why);
  }
  for (const SubNetPort& p : split.outputs) {
    if (!has(b->outputs(), p.name))
      throw Error("the sub-net '" + netParam + "' has no output '" + p.name + "' (is it saved?)");
    for (const Link& o : p.outside)
      if (std::string why = net.connect({id, p.name, o.toBlock, o.toPort, false}); !why.empty())
        throw Error("cannot link the sub-net's output '" + p.name + "': " + why);
  }
  return id;
}

}  // namespace inet
