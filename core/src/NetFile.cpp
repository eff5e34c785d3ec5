#include "logicnet/NetFile.h"
#include "logicnet/ReadFile.h"

#include <tinyxml2.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "BlockAccess.h"
#include "logicnet/FeedbackStrategyRegistry.h"

namespace fs = std::filesystem;

namespace inet {

// ---- placeholder ---------------------------------------------------------------------------

namespace {

class PlaceholderBlock : public Block {
 public:
  explicit PlaceholderBlock(std::string type) {
    own_.type = std::move(type);
    own_.description = "Placeholder for a block type that no loaded plug-in provides.";
    initBlock(*this, own_, nullptr);
  }
  const std::vector<PortSpec>& inputs() const override { return ins_; }
  const std::vector<PortSpec>& outputs() const override { return outs_; }
  void process(ProcessContext&) override {
    throw Error("unknown block type '" + type() + "': load the plug-in that provides it");
  }
  void ensureInput(const std::string& n) {
    for (auto& p : ins_)
      if (p.name == n) return;
    ins_.push_back({n, type::Any, "", true});
    refreshInstance();
  }
  void ensureOutput(const std::string& n) {
    for (auto& p : outs_)
      if (p.name == n) return;
    outs_.push_back({n, type::Any, ""});
    refreshInstance();
  }
  std::vector<std::pair<std::string, std::string>> raw;  // parameters as written

 private:
  BlockInfo own_;
  std::vector<PortSpec> ins_, outs_;
};

thread_local std::vector<std::string> includeStack;

struct Reader {
  std::string file;
  std::vector<std::string> errors;
  std::vector<std::string>* leftOut = nullptr;  // loadNetFromStringKeepingWhatFits()
  void error(int line, const std::string& text) { errors.push_back(file + ":" + std::to_string(line) + ": " + text); }
  /// Something a sub-net block no longer has: left out when the caller allows it, else an error.
  void stale(int line, const std::string& text) {
    if (leftOut)
      leftOut->push_back(file + ":" + std::to_string(line) + ": " + text + " (left out)");
    else
      error(line, text);
  }
};

bool isSubNetBlock(const Block* b) { return b && (b->type() == "Net/SubNet" || b->type() == "Net/ForEach"); }

std::optional<long long> toInt(const char* s) {
  if (!s) return std::nullopt;
  long long v = 0;
  std::string_view sv(s);
  auto r = std::from_chars(sv.data(), sv.data() + sv.size(), v);
  if (sv.empty() || r.ec != std::errc() || r.ptr != sv.data() + sv.size()) return std::nullopt;
  return v;
}

std::optional<double> toDouble(const char* s) {
  if (!s) return std::nullopt;
  double v = 0;
  std::string_view sv(s);
  auto r = std::from_chars(sv.data(), sv.data() + sv.size(), v);
  if (sv.empty() || r.ec != std::errc() || r.ptr != sv.data() + sv.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

bool checkAttributes(Reader& rd, const tinyxml2::XMLElement* e, std::initializer_list<const char*> allowed) {
  bool ok = true;
  for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
    bool known = std::any_of(allowed.begin(), allowed.end(), [&](const char* n) { return std::string_view(n) == a->Name(); });
    if (!known) {
      std::string list;
      for (const char* n : allowed) list += (list.empty() ? "" : ", ") + std::string(n);
      rd.error(e->GetLineNum(), "unknown attribute '" + std::string(a->Name()) + "' in <" + e->Name() + "> (allowed: " + list + ")");
      ok = false;
    }
  }
  return ok;
}

const char* text(const tinyxml2::XMLElement* e) {
  const char* t = e->GetText();
  return t ? t : "";
}

std::string compactXml(const tinyxml2::XMLElement* e) {
  std::string out;
  for (const tinyxml2::XMLNode* c = e->FirstChild(); c; c = c->NextSibling()) {
    tinyxml2::XMLPrinter pr(nullptr, true);
    c->Accept(&pr);
    out += pr.CStr();
  }
  return out;
}

// tinyxml2's message in words a user can act on.
std::string xmlError(const tinyxml2::XMLDocument& doc) {
  std::string what;
  switch (doc.ErrorID()) {
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT: what = "the file is empty"; break;
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT: what = "an element is not closed, or closed by the wrong end tag"; break;
    case tinyxml2::XML_ERROR_PARSING_ELEMENT: what = "a malformed element"; break;
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE: what = "a malformed attribute"; break;
    case tinyxml2::XML_ERROR_PARSING_TEXT: what = "malformed text"; break;
    case tinyxml2::XML_ERROR_PARSING_CDATA: what = "a malformed CDATA section"; break;
    case tinyxml2::XML_ERROR_PARSING_COMMENT: what = "a malformed comment"; break;
    case tinyxml2::XML_ERROR_PARSING_DECLARATION: what = "a malformed declaration"; break;
    case tinyxml2::XML_ERROR_PARSING_UNKNOWN: what = "an unknown construct"; break;
    case tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED: what = "elements are nested too deeply"; break;
    default: what = doc.ErrorName() ? doc.ErrorName() : "parse error";
  }
  // tinyxml2 appends a detail after "Line number=N: ", such as the element's name.
  std::string full = doc.ErrorStr() ? doc.ErrorStr() : "";
  auto at = full.find("Line number=");
  if (at != std::string::npos) {
    auto colon = full.find(": ", at);
    if (colon != std::string::npos && colon + 2 < full.size()) what += " (" + full.substr(colon + 2) + ")";
  }
  return what;
}

std::unique_ptr<Net> parse(const std::string& xml, const std::string& source, const std::string& baseDir,
                           const BlockRegistry& registry, const LoadLimits& limits,
                           std::vector<std::string>* leftOut = nullptr) {
  Reader rd{source, {}, leftOut};
  if (xml.size() > limits.maxFileBytes)
    throw LoadError(source + ":1: file is larger than the limit of " + std::to_string(limits.maxFileBytes) + " bytes");
  tinyxml2::XMLDocument doc(true, tinyxml2::PRESERVE_WHITESPACE);
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw LoadError(source + ":" + std::to_string(std::max(1, doc.ErrorLineNum())) + ": not well-formed XML: " +
                    xmlError(doc));
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root || std::string_view(root->Name()) != "inet")
    throw LoadError(source + ":" + std::to_string(root ? root->GetLineNum() : 1) +
                    ": the root element must be <inet>, found <" + (root ? root->Name() : "") + ">");
  checkAttributes(rd, root, {"version"});
  auto version = toInt(root->Attribute("version"));
  if (!root->Attribute("version"))
    rd.error(root->GetLineNum(), "<inet> needs a numeric version attribute (this ImageNets writes version " +
                                     std::to_string(InetFormatVersion) + ")");
  else if (!version)
    rd.error(root->GetLineNum(), "the format version '" + std::string(root->Attribute("version")) + "' is not a number");
  else if (*version > InetFormatVersion || *version < 1)
    rd.error(root->GetLineNum(), "format version " + std::to_string(*version) + " is not supported (this ImageNets reads 1 to " +
                                     std::to_string(InetFormatVersion) + ")");
  if (!rd.errors.empty()) throw LoadError(rd.errors.front());

  auto net = std::make_unique<Net>(registry);
  std::vector<const tinyxml2::XMLElement*> links, rules, exposes;
  int blocks = 0;
  bool seenDesc = false, seenDesigner = false;
  std::map<int, int> blockLine;

  for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    std::string_view name = e->Name();
    int line = e->GetLineNum();
    if (name == "description") {
      if (seenDesc) rd.error(line, "more than one <description>");
      seenDesc = true;
      checkAttributes(rd, e, {});
      net->setDescription(text(e));
    } else if (name == "designer") {
      if (seenDesigner) rd.error(line, "more than one <designer>");
      seenDesigner = true;
      net->setDesignerState(compactXml(e));
    } else if (name == "link") {
      links.push_back(e);
    } else if (name == "feedback") {
      rules.push_back(e);
    } else if (name == "expose") {
      exposes.push_back(e);
    } else if (name == "block") {
      if (++blocks > limits.maxBlocks) {
        rd.error(line, "more than " + std::to_string(limits.maxBlocks) + " blocks");
        break;
      }
      if (!checkAttributes(rd, e, {"id", "type", "name", "x", "y"})) continue;
      auto id = toInt(e->Attribute("id"));
      const char* type = e->Attribute("type");
      const char* bname = e->Attribute("name");
      if (!id || *id <= 0 || *id > 1000000000) {
        rd.error(line, "<block> needs a positive integer id, got '" + std::string(e->Attribute("id") ? e->Attribute("id") : "") + "'");
        continue;
      }
      if (!type || !*type) {
        rd.error(line, "block " + std::to_string(*id) + " has no type");
        continue;
      }
      if (net->block(static_cast<int>(*id))) {
        rd.error(line, "block id " + std::to_string(*id) + " is used twice (first on line " + std::to_string(blockLine[static_cast<int>(*id)]) + ")");
        continue;
      }
      std::optional<double> x = e->Attribute("x") ? toDouble(e->Attribute("x")) : std::optional<double>(0.0);
      std::optional<double> y = e->Attribute("y") ? toDouble(e->Attribute("y")) : std::optional<double>(0.0);
      if (!x || !y) rd.error(line, "block " + std::to_string(*id) + ": x and y must be numbers");

      std::unique_ptr<Block> b = registry.create(type);
      PlaceholderBlock* ph = nullptr;
      if (!b) {
        auto p = std::make_unique<PlaceholderBlock>(type);
        ph = p.get();
        b = std::move(p);
      }
      b->setBaseDir(baseDir);
      Block* raw = b.get();
      try {
        net->addBlock(std::move(b), bname ? bname : "", static_cast<int>(*id));
      } catch (const Error& err) {
        rd.error(line, err.what());
        continue;
      }
      blockLine[static_cast<int>(*id)] = line;
      net->setPosition(static_cast<int>(*id), x.value_or(0), y.value_or(0));

      std::set<std::string> seen;
      std::vector<const tinyxml2::XMLElement*> later;
      for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        if (std::string_view(c->Name()) != "param") {
          rd.error(c->GetLineNum(), "unknown element <" + std::string(c->Name()) + "> in <block> (only <param> is allowed)");
          continue;
        }
        if (!checkAttributes(rd, c, {"name"})) continue;
        const char* pn = c->Attribute("name");
        if (!pn || !*pn) {
          rd.error(c->GetLineNum(), "<param> without a name in block '" + raw->name() + "'");
          continue;
        }
        if (!seen.insert(pn).second) {
          rd.error(c->GetLineNum(), "parameter '" + std::string(pn) + "' of block '" + raw->name() + "' is given twice");
          continue;
        }
        if (ph) {
          ph->raw.emplace_back(pn, text(c));
          continue;
        }
        if (!raw->findParam(pn)) {
          later.push_back(c);  // may appear once an earlier parameter is set (a sub-net's exposed ones)
          continue;
        }
        try {
          raw->setParamText(pn, text(c));
        } catch (const Error& err) {
          rd.error(c->GetLineNum(), err.what());
        }
      }
      for (const tinyxml2::XMLElement* c : later) {
        try {
          raw->setParamText(c->Attribute("name"), text(c));
        } catch (const Error& err) {
          if (isSubNetBlock(raw) && !raw->findParam(c->Attribute("name")))
            rd.stale(c->GetLineNum(), err.what());
          else
            rd.error(c->GetLineNum(), err.what());
        }
      }
    } else {
      rd.error(line, "unknown element <" + std::string(name) +
                         "> (allowed: description, block, link, feedback, expose, designer)");
    }
  }

  auto nameOf = [&](int id) {
    Block* b = net->block(id);
    return b ? "'" + b->name() + "'" : std::to_string(id);
  };

  for (const tinyxml2::XMLElement* e : rules) {
    int line = e->GetLineNum();
    if (!checkAttributes(rd, e, {"block", "objective", "strategy", "max-iterations", "time-limit", "goal-min", "goal-max", "ignore"}))
      continue;
    FeedbackRule r;
    auto bid = toInt(e->Attribute("block"));
    if (!bid || !net->block(static_cast<int>(*bid))) {
      rd.error(line, "<feedback> refers to no block (block=\"" + std::string(e->Attribute("block") ? e->Attribute("block") : "") + "\")");
      continue;
    }
    r.block = static_cast<int>(*bid);
    std::string who = "feedback on " + nameOf(r.block);
    const char* obj = e->Attribute("objective");
    auto o = objectiveFromString(obj ? obj : "none");
    if (!o) rd.error(line, who + ": unknown objective '" + std::string(obj) + "' (none, goal, minimize, maximize)");
    else r.objective = *o;
    const char* st = e->Attribute("strategy");
    r.strategy = st ? st : Strategy::Sweep;
    if (!FeedbackStrategyRegistry::global().find(r.strategy)) {
      rd.error(line, who + ": " + FeedbackStrategyRegistry::global().unknown(r.strategy));
      r.strategy = Strategy::Sweep;  // the rest of the rule is still checked
    }
    if (!e->Attribute("max-iterations")) {
      rd.error(line, who + " has no max-iterations: every loop needs a bound");
      continue;
    }
    auto mi = toInt(e->Attribute("max-iterations"));
    if (!mi || *mi < 1 || *mi > 100000000) {
      rd.error(line, who + ": max-iterations must be an integer from 1 to 100000000");
      continue;
    }
    r.maxIterations = static_cast<int>(*mi);
    if (e->Attribute("time-limit")) {
      auto t = toDouble(e->Attribute("time-limit"));
      if (!t || *t <= 0) rd.error(line, who + ": time-limit must be a positive number of seconds");
      else r.timeLimit = *t;
    }
    if (r.objective == Objective::Goal) {
      auto gmin = toDouble(e->Attribute("goal-min")), gmax = toDouble(e->Attribute("goal-max"));
      if (!gmin || !gmax) rd.error(line, who + ": objective goal needs numeric goal-min and goal-max");
      else r.goalMin = *gmin, r.goalMax = *gmax;
    } else if (e->Attribute("goal-min") || e->Attribute("goal-max")) {
      rd.error(line, who + ": goal-min and goal-max need objective=\"goal\"");
    }
    if (const char* ig = e->Attribute("ignore")) {
      std::istringstream in(ig);
      std::string tok;
      while (in >> tok) {
        auto v = toDouble(tok.c_str());
        if (!v) rd.error(line, who + ": ignore value '" + tok + "' is not a number");
        else r.ignore.push_back(*v);
      }
    }
    for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (std::string_view(c->Name()) != "param") {
        rd.error(c->GetLineNum(), "unknown element <" + std::string(c->Name()) + "> in <feedback> (only <param>)");
        continue;
      }
      if (!checkAttributes(rd, c, {"name", "block", "from", "to", "step", "initial"})) continue;
      FeedbackParam fp;
      if (const char* pb = c->Attribute("block")) {
        auto id = toInt(pb);
        if (!id || !net->block(static_cast<int>(*id))) {
          rd.error(c->GetLineNum(), who + ": <param block=\"" + std::string(pb) + "\"> refers to no block");
          continue;
        }
        fp.block = static_cast<int>(*id);
      }
      const char* pn = c->Attribute("name");
      auto from = toDouble(c->Attribute("from")), to = toDouble(c->Attribute("to")), step = toDouble(c->Attribute("step"));
      if (!pn || !from || !to || !step) {
        rd.error(c->GetLineNum(), who + ": <param> needs name, and numeric from, to and step");
        continue;
      }
      fp.name = pn;
      fp.from = *from;
      fp.to = *to;
      fp.step = *step;
      if (c->Attribute("initial")) {
        auto ini = toDouble(c->Attribute("initial"));
        if (!ini) rd.error(c->GetLineNum(), who + ": initial must be a number");
        else fp.initial = *ini;
      }
      r.params.push_back(fp);
    }
    if (r.params.empty()) {
      rd.error(line, who + " names no parameter: add <param name=... from=... to=... step=.../>");
      continue;
    }
    if (net->feedback(r.block)) {
      rd.error(line, who + ": the block already has a feedback rule");
      continue;
    }
    std::string why = net->setFeedback(r);
    if (!why.empty()) rd.error(line, why);
  }

  for (const tinyxml2::XMLElement* e : links) {
    int line = e->GetLineNum();
    if (!checkAttributes(rd, e, {"from", "out", "to", "in", "feedback"})) continue;
    auto from = toInt(e->Attribute("from")), to = toInt(e->Attribute("to"));
    const char* out = e->Attribute("out");
    const char* in = e->Attribute("in");
    if (!from || !to || !out || !in) {
      rd.error(line, "<link> needs from, out, to and in (block ids and port names)");
      continue;
    }
    Link l{static_cast<int>(*from), out, static_cast<int>(*to), in, false};
    if (const char* fb = e->Attribute("feedback")) {
      std::string_view f(fb);
      if (f == "true") l.feedback = true;
      else if (f != "false") rd.error(line, "feedback must be true or false, got '" + std::string(fb) + "'");
    }
    if (!net->block(l.fromBlock) || !net->block(l.toBlock)) {
      rd.error(line, "link refers to block " + std::to_string(net->block(l.fromBlock) ? l.toBlock : l.fromBlock) + ", which does not exist");
      continue;
    }
    if (auto* ph = dynamic_cast<PlaceholderBlock*>(net->block(l.fromBlock))) ph->ensureOutput(l.fromPort);
    if (auto* ph = dynamic_cast<PlaceholderBlock*>(net->block(l.toBlock))) ph->ensureInput(l.toPort);
    std::string why = net->connect(l);
    if (!why.empty()) {
      const Block* src = net->block(l.fromBlock);
      const Block* dst = net->block(l.toBlock);
      const bool portGone = (isSubNetBlock(src) && src->outputIndex(l.fromPort) < 0 && l.fromPort != HistoryOutput) ||
                            (isSubNetBlock(dst) && dst->inputIndex(l.toPort) < 0 && l.toPort != FeedbackInput);
      const std::string text = "link " + nameOf(l.fromBlock) + "." + l.fromPort + " -> " + nameOf(l.toBlock) + "." + l.toPort + ": " + why;
      if (portGone)
        rd.stale(line, text);
      else
        rd.error(line, text);
    }
  }

  for (const tinyxml2::XMLElement* e : exposes) {
    int line = e->GetLineNum();
    if (!checkAttributes(rd, e, {"block", "param", "as"})) continue;
    auto bid = toInt(e->Attribute("block"));
    const char* p = e->Attribute("param");
    const char* as = e->Attribute("as");
    if (!bid || !p || !as) {
      rd.error(line, "<expose> needs block, param and as");
      continue;
    }
    std::string why = net->exposeParam({static_cast<int>(*bid), p, as});
    if (!why.empty()) rd.error(line, why);
  }

  if (!rd.errors.empty()) {
    std::string all = rd.errors.front();
    for (std::size_t i = 1; i < rd.errors.size(); ++i) all += "\n" + rd.errors[i];
    throw LoadError(all);
  }
  for (int id : net->blockIds()) BlockAccess::clean(*net->block(id)), net->block(id)->markDirty();
  return net;
}

}  // namespace

bool isPlaceholder(const Block& block) { return dynamic_cast<const PlaceholderBlock*>(&block) != nullptr; }

std::unique_ptr<Net> loadNetFromString(const std::string& xml, const std::string& sourceName, const std::string& baseDir,
                                       const BlockRegistry& registry, const LoadLimits& limits) {
  return parse(xml, sourceName, baseDir, registry, limits);
}

std::unique_ptr<Net> loadNetFromStringKeepingWhatFits(const std::string& xml, const std::string& sourceName,
                                                      const std::string& baseDir, std::vector<std::string>& leftOut,
                                                      const BlockRegistry& registry, const LoadLimits& limits) {
  leftOut.clear();
  return parse(xml, sourceName, baseDir, registry, limits, &leftOut);
}

std::unique_ptr<Net> loadNet(const std::string& path, const BlockRegistry& registry, const LoadLimits& limits) {
  std::error_code ec;
  fs::path p(path);
  if (!fs::exists(p, ec)) throw LoadError(path + ": no such file");
  if (fs::is_directory(p, ec)) throw LoadError(path + ": is a folder, not a .inet file");
  auto size = fs::file_size(p, ec);
  if (!ec && size > limits.maxFileBytes)
    throw LoadError(path + ":1: file is larger than the limit of " + std::to_string(limits.maxFileBytes) + " bytes");
  std::string canon = fs::weakly_canonical(p, ec).string();
  if (std::find(includeStack.begin(), includeStack.end(), canon) != includeStack.end()) {
    std::string chain;
    for (const auto& f : includeStack) chain += fs::path(f).filename().string() + " -> ";
    throw LoadError(path + ": the net includes itself as a sub-net (" + chain + p.filename().string() + ")");
  }
  if (static_cast<int>(includeStack.size()) >= limits.maxSubnetDepth)
    throw LoadError(path + ": sub-nets are nested deeper than " + std::to_string(limits.maxSubnetDepth) + " levels");
  // Read with the limit whatever the path is: /dev/zero, a FIFO or a growing file has no size.
  std::string text;
  try {
    text = readFileLimited(path, limits.maxFileBytes, "net");
  } catch (const Error& e) {
    throw LoadError(e.what());
  }
  includeStack.push_back(canon);
  struct Pop {
    ~Pop() { includeStack.pop_back(); }
  } pop;
  auto net = parse(text, path, p.parent_path().string(), registry, limits);
  net->setFileName(path);
  return net;
}

// ---- writing -------------------------------------------------------------------------------

namespace {
std::string esc(std::string_view s, bool attr) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += attr ? "&quot;" : "\""; break;
      case '\n': o += attr ? "&#10;" : "\n"; break;
      default: o += c;
    }
  }
  return o;
}
std::string num(double v) { return formatParam(ParamValue{v}); }
}  // namespace

std::string saveNetToString(const Net& net) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o << "<inet version=\"" << InetFormatVersion << "\">\n";
  if (!net.description().empty()) o << "  <description>" << esc(net.description(), false) << "</description>\n";
  for (int id : net.blockIds()) {
    const Block& b = *net.block(id);
    auto [x, y] = net.position(id);
    o << "  <block id=\"" << id << "\" type=\"" << esc(b.type(), true) << "\" name=\"" << esc(b.name(), true)
      << "\" x=\"" << num(x) << "\" y=\"" << num(y) << "\"";
    std::vector<std::pair<std::string, std::string>> params;
    if (auto* ph = dynamic_cast<const PlaceholderBlock*>(&b)) {
      params = ph->raw;
    } else {
      for (const auto& spec : b.params()) {
        const ParamValue& v = b.paramValue(spec.name);
        if (b.isParamSet(spec.name) || v != spec.defaultValue) params.emplace_back(spec.name, formatParam(v));
      }
    }
    if (params.empty()) {
      o << "/>\n";
      continue;
    }
    o << ">\n";
    for (const auto& [n, v] : params) o << "    <param name=\"" << esc(n, true) << "\">" << esc(v, false) << "</param>\n";
    o << "  </block>\n";
  }
  for (const FeedbackRule& r : net.feedbackRules()) {
    o << "  <feedback block=\"" << r.block << "\" objective=\"" << toString(r.objective) << "\" strategy=\""
      << esc(r.strategy, true) << "\" max-iterations=\"" << r.maxIterations << "\"";
    if (r.timeLimit > 0) o << " time-limit=\"" << num(r.timeLimit) << "\"";
    if (r.objective == Objective::Goal) o << " goal-min=\"" << num(r.goalMin) << "\" goal-max=\"" << num(r.goalMax) << "\"";
    if (!r.ignore.empty()) {
      o << " ignore=\"";
      for (std::size_t i = 0; i < r.ignore.size(); ++i) o << (i ? " " : "") << num(r.ignore[i]);
      o << "\"";
    }
    o << ">\n";
    for (const auto& p : r.params) {
      o << "    <param";
      if (p.block && p.block != r.block) o << " block=\"" << p.block << "\"";  // another block's parameter
      o << " name=\"" << esc(p.name, true) << "\" from=\"" << num(p.from) << "\" to=\"" << num(p.to)
        << "\" step=\"" << num(p.step) << "\"";
      if (p.initial) o << " initial=\"" << num(*p.initial) << "\"";
      o << "/>\n";
    }
    o << "  </feedback>\n";
  }
  std::vector<Link> links = net.links();
  std::sort(links.begin(), links.end(), [](const Link& a, const Link& b) {
    return std::tie(a.toBlock, a.toPort, a.fromBlock, a.fromPort) < std::tie(b.toBlock, b.toPort, b.fromBlock, b.fromPort);
  });
  for (const Link& l : links) {
    o << "  <link from=\"" << l.fromBlock << "\" out=\"" << esc(l.fromPort, true) << "\" to=\"" << l.toBlock
      << "\" in=\"" << esc(l.toPort, true) << "\"" << (l.feedback ? " feedback=\"true\"" : "") << "/>\n";
  }
  for (const auto& e : net.exposedParams())
    o << "  <expose block=\"" << e.block << "\" param=\"" << esc(e.param, true) << "\" as=\"" << esc(e.as, true) << "\"/>\n";
  if (!net.designerState().empty()) o << "  <designer>" << net.designerState() << "</designer>\n";
  o << "</inet>\n";
  return o.str();
}

void saveNet(const Net& net, const std::string& path) {
  std::string text = saveNetToString(net);
  fs::path p(path);
  fs::path tmp = p;
  tmp += ".tmp-save";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot be written (cannot create " + tmp.string() + ")");
    out << text;
    out.close();  // (a write that fails at the end fails here, not in a destructor that says nothing)
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);  // the file as it was stays
      throw Error(path + ": writing failed (the disk is full, or a limit was reached): the file is as it was");
    }
  }
  std::error_code ec;
  fs::rename(tmp, p, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error(path + ": cannot be replaced: " + ec.message());
  }
}

}  // namespace inet
