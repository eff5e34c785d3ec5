#pragma once
// Reading and writing .inet files.

#include <memory>
#include <string>
#include <vector>

#include "logicnet/Net.h"

namespace inet {

/// Current version of the .inet format.
inline constexpr int InetFormatVersion = 1;

/// Limits that keep a hostile or broken file from exhausting the process.
struct LoadLimits {
  std::size_t maxFileBytes = 64u << 20;
  int maxBlocks = 100000;
  int maxSubnetDepth = 16;
};

/// Loads a net. Throws LoadError whose message starts with "file:line: ". Unknown block
/// types load as placeholders that keep their parameters; parameter values are checked
/// against their ranges. Sub-nets are loaded relative to the file's folder.
std::unique_ptr<Net> loadNet(const std::string& path,
                             const BlockRegistry& registry = BlockRegistry::global(),
                             const LoadLimits& limits = {});
/// Loads from text; `sourceName` is used in messages, `baseDir` resolves relative paths.
std::unique_ptr<Net> loadNetFromString(const std::string& xml, const std::string& sourceName,
                                       const std::string& baseDir,
                                       const BlockRegistry& registry = BlockRegistry::global(),
                                       const LoadLimits& limits = {});

/// As loadNetFromString(), for text written before a sub-net's file changed (an undo step, an
/// autosave): a parameter or a linked port of a Net/SubNet block that its sub-net no longer has
/// is left out and described in `leftOut` ("file:line: ... (left out)") instead of failing the
/// load. Every other problem still throws LoadError.
std::unique_ptr<Net> loadNetFromStringKeepingWhatFits(const std::string& xml, const std::string& sourceName,
                                                      const std::string& baseDir, std::vector<std::string>& leftOut,
                                                      const BlockRegistry& registry = BlockRegistry::global(),
                                                      const LoadLimits& limits = {});

/// The canonical text of a net: blocks by id, parameters in declaration order, links by
/// target. Loading a canonical file and saving it reproduces it byte for byte.
std::string saveNetToString(const Net& net);
/// Writes atomically (temporary file, then rename). Throws Error naming the file on failure.
void saveNet(const Net& net, const std::string& path);

/// A block standing in for an unknown type: it keeps its parameters as text so that saving
/// the net loses nothing, and it refuses to run.
bool isPlaceholder(const Block& block);

}  // namespace inet
