#include "logicnet/BlockInfo.h"

#include <cctype>

namespace inet {

BlockInfo&& BlockInfo::in(std::string n, std::string typeId, std::string doc, bool optional) && {
  inputs.push_back({std::move(n), std::move(typeId), std::move(doc), optional});
  return std::move(*this);
}

BlockInfo&& BlockInfo::out(std::string n, std::string typeId, std::string doc) && {
  outputs.push_back({std::move(n), std::move(typeId), std::move(doc), false});
  return std::move(*this);
}

namespace {
std::string handleText(const char* kind, int index, const char* name) {
  return std::string(kind) + " handle {" + std::to_string(index) + ", \"" + (name ? name : "") + "\"}";
}
}  // namespace

BlockInfo&& BlockInfo::in(In h, std::string typeId, std::string doc, bool optional) && {
  if (handleProblem.empty()) {
    if (!h.name || !*h.name)
      handleProblem = handleText("input", h.index, h.name) + " has no name";
    else if (!inputGroups.empty())
      handleProblem = "input '" + std::string(h.name) + "' is declared after repeated inputs; fixed inputs come first";
    else if (h.index != static_cast<int>(inputs.size()))
      handleProblem = handleText("input", h.index, h.name) + " is declared as input " + std::to_string(inputs.size());
  }
  return std::move(*this).in(std::string(h.name ? h.name : ""), std::move(typeId), std::move(doc), optional);
}

BlockInfo&& BlockInfo::out(Out h, std::string typeId, std::string doc) && {
  if (handleProblem.empty()) {
    if (!h.name || !*h.name)
      handleProblem = handleText("output", h.index, h.name) + " has no name";
    else if (h.index != static_cast<int>(outputs.size()))
      handleProblem = handleText("output", h.index, h.name) + " is declared as output " + std::to_string(outputs.size());
  }
  return std::move(*this).out(std::string(h.name ? h.name : ""), std::move(typeId), std::move(doc));
}

BlockInfo&& BlockInfo::repeatedIn(InGroup g, std::string typeId, std::string doc, std::string countParam, bool optional) && {
  if (handleProblem.empty()) {
    if (!g.name || !*g.name)
      handleProblem = "group handle {" + std::to_string(g.order) + "} has no name";
    else if (g.order != static_cast<int>(inputGroups.size()))
      handleProblem = "group handle {" + std::to_string(g.order) + ", \"" + g.name + "\"} is declared as group " +
                      std::to_string(inputGroups.size());
  }
  inputGroups.push_back({std::string(g.name ? g.name : ""), std::move(typeId), std::move(doc), std::move(countParam), optional});
  return std::move(*this);
}

PortSpec PortGroup::port(std::string portName, const std::string& fill) const {
  std::string d = doc;
  for (std::size_t at = d.find("{}"); at != std::string::npos; at = d.find("{}", at + fill.size())) d.replace(at, 2, fill);
  return {std::move(portName), type, std::move(d), optional};
}

std::vector<PortSpec> BlockInfo::documentedInputs() const {
  std::vector<PortSpec> v = inputs;
  for (const PortGroup& g : inputGroups) {
    const ParamSpec* count = findParam(g.countParam);
    const bool named = count && count->kind != ParamKind::Int;
    PortSpec p = named ? g.port("(one per name in '" + g.countParam + "')", "NAME")
                       : g.port(g.name + "0 .. " + g.name + "N-1", "k");
    if (!named) p.doc += " (N = parameter '" + g.countParam + "')";
    v.push_back(std::move(p));
  }
  return v;
}

BlockInfo&& BlockInfo::param(ParamSpec spec) && {
  params.push_back(std::move(spec));
  return std::move(*this);
}

std::string BlockInfo::category() const {
  auto p = type.rfind('/');
  return p == std::string::npos ? std::string() : type.substr(0, p);
}

std::string BlockInfo::name() const {
  auto p = type.rfind('/');
  return p == std::string::npos ? type : type.substr(p + 1);
}

std::string BlockInfo::referenceAnchor() const {
  std::string a;
  for (char c : type)
    a += std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(static_cast<unsigned char>(c))) : '-';
  return a;
}

const ParamSpec* BlockInfo::findParam(std::string_view n) const {
  for (const auto& p : params)
    if (p.name == n) return &p;
  return nullptr;
}

}  // namespace inet
