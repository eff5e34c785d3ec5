// inet-inspect: lists plug-ins, blocks, ports and parameters; writes the block reference.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "logicnet/BlockRegistry.h"
#include "logicnet/NetFile.h"
#include "logicnet/PluginManager.h"
#include "logicnet/Types.h"
#include "logicnet/VisionTypes.h"  // the types of the image vocabulary are listed first, in a fixed order

namespace fs = std::filesystem;

namespace {

const char* kUsage =
    "Usage: inet-inspect [TYPE | --plugins | --types | --markdown DIR]\n"
    "  (no argument)    every loaded plug-in and every block it provides\n"
    "  TYPE             one block type (\"Category/Name\"): ports, parameters, ranges, docs\n"
    "  --plugins        the plug-ins found, with version, path and load errors\n"
    "  --types          the port data types and what each accepts\n"
    "  --markdown DIR   write the block reference (one page per plug-in and an index) into DIR\n"
    "  --format NET...  rewrite each net in canonical form (what the Designer and the tools write)\n"
    "Exit codes: 0 ok, 1 an unknown TYPE, 2 usage error.\n";

std::string firstSentence(const std::string& s) {
  auto p = s.find(". ");
  return p == std::string::npos ? s : s.substr(0, p + 1);
}

std::string flagsText(const inet::BlockInfo& i) {
  std::string f;
  auto add = [&](unsigned bit, const char* n) {
    if (i.has(bit)) f += (f.empty() ? "" : ", ") + std::string(n);
  };
  add(inet::Source, "source");
  add(inet::Stream, "stream");
  add(inet::Hardware, "hardware");
  add(inet::DesignerOnly, "designer-only");
  return f;
}

std::string paramDefault(const inet::ParamSpec& p) {
  std::string d = inet::formatParam(p.defaultValue);
  return d.empty() ? "(empty)" : d;
}

void printBlock(std::ostream& o, const inet::BlockInfo& i) {
  o << i.type << "\n  " << i.description << "\n";
  o << "  plug-in: " << (i.plugin.empty() ? "-" : i.plugin);
  if (auto f = flagsText(i); !f.empty()) o << "; flags: " << f;
  o << "\n";
  const std::vector<inet::PortSpec> inputs = i.documentedInputs();
  o << "  inputs:" << (inputs.empty() ? " none" : "") << "\n";
  for (const auto& p : inputs)
    o << "    " << p.name << " (" << p.type << (p.optional ? ", optional" : "") << ")  " << p.doc << "\n";
  o << "  outputs:" << (i.outputs.empty() ? " none" : "") << "\n";
  for (const auto& p : i.outputs) o << "    " << p.name << " (" << p.type << ")  " << p.doc << "\n";
  o << "  parameters:" << (i.params.empty() ? " none" : "") << "\n";
  for (const auto& p : i.params) {
    o << "    " << p.name << " (" << inet::toString(p.kind) << ") default " << paramDefault(p) << ", " << p.rangeText();
    if (p.isNumeric() && p.step > 0) o << ", step " << inet::formatParam(p.step);
    o << "\n      " << p.doc << "\n";
    for (std::size_t k = 0; k < p.choiceDocs.size() && k < p.choices.size(); ++k)
      o << "        " << p.choices[k] << ": " << p.choiceDocs[k] << "\n";
  }
}


std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& x : items) out += (out.empty() ? "" : ", ") + x;
  return out;
}

// The extensions a type is written to ("any" for a writer that takes every extension).
std::vector<std::string> extensionsOf(const inet::TypeInfo& t) {
  std::vector<std::string> out;
  for (const auto& f : t.formats)
    for (const auto& e : f.extensions) out.push_back(e == "*" ? "any" : e);
  if (out.empty() && !t.like.empty()) out.push_back("as " + t.like);
  return out;
}

std::vector<std::string> viewsOf(const inet::TypeInfo& t) {
  std::vector<std::string> out;
  for (const auto& v : t.views) out.push_back(v.kind);
  if (out.empty() && !t.like.empty()) out.push_back("as " + t.like);
  return out;
}

std::string md(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '|') o += "\\|";
    else if (c == '\n') o += ' ';
    else o += c;
  }
  return o;
}

void writeBlockMarkdown(std::ostream& o, const inet::BlockInfo& i) {
  o << "<a id=\"" << i.referenceAnchor() << "\"></a>\n\n## " << i.type << "\n\n" << i.description << "\n\n";
  if (auto f = flagsText(i); !f.empty()) o << "Flags: " << f << ".\n\n";
  if (const std::vector<inet::PortSpec> inputs = i.documentedInputs(); !inputs.empty()) {
    o << "| Input | Type | Description |\n|---|---|---|\n";
    for (const auto& p : inputs) o << "| `" << p.name << "` | " << p.type << (p.optional ? " (optional)" : "") << " | " << md(p.doc) << " |\n";
    o << "\n";
  }
  if (!i.outputs.empty()) {
    o << "| Output | Type | Description |\n|---|---|---|\n";
    for (const auto& p : i.outputs) o << "| `" << p.name << "` | " << p.type << " | " << md(p.doc) << " |\n";
    o << "\n";
  }
  if (!i.params.empty()) {
    o << "| Parameter | Kind | Default | Allowed | Description |\n|---|---|---|---|---|\n";
    for (const auto& p : i.params) {
      std::string doc = p.doc;
      for (std::size_t k = 0; k < p.choiceDocs.size() && k < p.choices.size(); ++k)
        doc += "; `" + p.choices[k] + "`: " + p.choiceDocs[k];
      std::string allowed = p.rangeText();
      if (p.isNumeric() && p.step > 0) allowed += ", step " + inet::formatParam(p.step);
      o << "| `" << p.name << "` | " << inet::toString(p.kind) << " | `" << md(paramDefault(p)) << "` | " << md(allowed)
        << " | " << md(doc) << " |\n";
    }
    o << "\n";
  }
}

int writeMarkdown(const std::string& dir, inet::PluginManager& pm) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  auto& reg = inet::BlockRegistry::global();
  std::map<std::string, std::vector<const inet::BlockInfo*>> byPlugin;
  for (const auto* i : reg.all()) byPlugin[i->referencePage()].push_back(i);
  std::ofstream index(fs::path(dir) / "README.md");
  if (!index) {
    std::cerr << "inet-inspect: cannot write into " << dir << "\n";
    return 2;
  }
  index << "# Block reference\n\nGenerated by `inet-inspect --markdown` from the blocks' own descriptions; "
           "do not edit by hand.\n\n";
  index << "| Block | Plug-in | Summary |\n|---|---|---|\n";
  for (const auto* i : reg.all()) {
    std::string p = i->referencePage();
    index << "| [" << i->type << "](" << p << ".md#" << i->referenceAnchor() << ") | " << p << " | " << md(firstSentence(i->description)) << " |\n";
  }
  index << "\n## Data types\n\nWhat each type's values are, the files `--save` writes them to and how the Designer shows "
           "them (the first view that fits; 3D views in the 3D view).\n\n"
           "| Id | Name | Accepts also | Description | Saved as | Shown as |\n|---|---|---|---|---|---|\n";
  for (const auto& t : inet::TypeRegistry::instance().all()) {
    index << "| `" << t.id << "` | " << t.name << " | " << join(t.accepts) << " | " << md(t.description) << " | "
          << join(extensionsOf(t)) << " | " << join(viewsOf(t)) << " |\n";
  }
  for (const auto& [plugin, blocks] : byPlugin) {
    std::ofstream page(fs::path(dir) / (plugin + ".md"));
    page << "# Plug-in `" << plugin << "`\n\n";
    for (const auto& r : pm.records())
      if (r.name == plugin && !r.description.empty()) page << r.description << "\n\n";
    page << "Generated by `inet-inspect --markdown`; do not edit by hand.\n\n";
    for (const auto* i : blocks) writeBlockMarkdown(page, *i);
  }
  std::cout << "wrote the reference of " << reg.size() << " blocks in " << byPlugin.size() << " plug-ins to " << dir << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::cout << kUsage;
    return 0;
  }
  inet::PluginManager& pm = inet::PluginManager::loadGlobalOnce();
  auto& reg = inet::BlockRegistry::global();
  if (args.empty() || args[0] == "--plugins") pm.loadDeferred();  // (they list every plug-in as loaded)
  if (args.empty()) {
    std::cout << "Plug-ins:\n";
    for (const auto& r : pm.records())
      std::cout << "  " << r.name << " " << r.version << "  " << (r.loaded ? std::to_string(r.blocks.size()) + " blocks" : "NOT LOADED: " + r.error)
                << "  (" << r.path << ")\n";
    std::cout << "\nBlocks:\n";
    for (const auto* i : reg.all()) std::cout << "  " << i->type << "  " << firstSentence(i->description) << "\n";
    std::cout << "\n" << reg.size() << " blocks\n";
    return 0;
  }
  if (args[0] == "--plugins") {
    for (const auto& d : inet::PluginManager::defaultDirectories()) std::cout << "searched: " << d << "\n";
    for (const auto& r : pm.records()) {
      std::cout << r.name << " " << r.version << "\n  path: " << r.path << "\n  " << r.description << "\n";
      if (r.loaded) std::cout << "  blocks: " << r.blocks.size() << "\n";
      else std::cout << "  NOT LOADED: " << r.error << "\n";
    }
    return 0;
  }
  if (args[0] == "--types") {
    for (const auto& t : inet::TypeRegistry::instance().all()) {
      std::cout << t.id << "  " << t.name << "  " << t.color << "  " << t.description;
      if (!t.accepts.empty()) std::cout << "  (accepts also: " << join(t.accepts) << ")";
      if (!t.formats.empty()) std::cout << "  saved as: " << join(extensionsOf(t));
      if (!t.views.empty()) std::cout << "  shown as: " << join(viewsOf(t));
      std::cout << "\n";
    }
    return 0;
  }
  if (args[0] == "--markdown") {
    if (args.size() != 2) {
      std::cerr << "inet-inspect: --markdown needs a folder\n" << kUsage;
      return 2;
    }
    return writeMarkdown(args[1], pm);
  }
  if (args[0] == "--format") {
    if (args.size() < 2) {
      std::cerr << "inet-inspect: --format needs one or more .inet files\n";
      return 2;
    }
    int rc = 0;
    for (std::size_t i = 1; i < args.size(); ++i) {
      try {
        auto net = inet::loadNet(args[i]);
        inet::saveNet(*net, args[i]);
        for (const auto& p : net->validate()) std::cerr << args[i] << ": warning: " << p.text << "\n";
      } catch (const std::exception& e) {
        std::cerr << "inet-inspect: " << e.what() << "\n";
        rc = 2;
      }
    }
    return rc;
  }
  if (args[0][0] == '-') {
    std::cerr << "inet-inspect: unknown option '" << args[0] << "'\n" << kUsage;
    return 2;
  }
  const inet::BlockInfo* i = reg.find(args[0]);
  if (!i) {
    std::cerr << "inet-inspect: no block type '" << args[0] << "'";
    std::vector<std::string> near;
    for (const auto* b : reg.all()) {
      std::string lt = b->type, la = args[0];
      for (auto& c : lt) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      for (auto& c : la) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (lt.find(la) != std::string::npos) near.push_back(b->type);
    }
    if (!near.empty()) {
      std::cerr << "; did you mean:";
      for (const auto& n : near) std::cerr << " " << n;
    }
    std::cerr << "\n";
    return 1;
  }
  printBlock(std::cout, *i);
  return 0;
}
