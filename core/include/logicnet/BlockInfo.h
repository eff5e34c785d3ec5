#pragma once
// The static self-description of a block class.

#include <string>
#include <string_view>
#include <vector>

#include "logicnet/Param.h"

namespace inet {

/// A typed port with its documentation.
struct PortSpec {
  std::string name;
  std::string type;  ///< a data type id, e.g. type::Image
  std::string doc;
  bool optional = false;  ///< inputs only: the block runs without a link here
};

/// Block flags.
enum BlockFlags : unsigned {
  NoFlags = 0,
  Source = 1u << 0,        ///< has no inputs: it brings data into the net
  Stream = 1u << 1,        ///< yields a new value each pass (video, camera, sequence)
  Hardware = 1u << 2,      ///< talks to a device
  DesignerOnly = 1u << 3,  ///< visualisation: off in headless runs and inside sub-nets
};

/// What a block class says about itself, available without creating it: the palette, the
/// inspector and the block reference are built from it.
///
///   BlockInfo("Segmentation/Threshold", "Fixed-level threshold.")
///       .in("image", type::Image, "Gray image")
///       .out("image", type::Image, "Binary image")
///       .param(ParamSpec::integer("value", 128, 0, 255).withDoc("Level"));
struct BlockInfo {
  std::string type;         ///< unique "Category/Name"; the category may have several levels
  std::string description;  ///< what it does, in a sentence or a paragraph
  std::vector<PortSpec> inputs;
  std::vector<PortSpec> outputs;
  std::vector<ParamSpec> params;
  unsigned flags = NoFlags;
  std::string plugin;  ///< filled in by the registry: the plug-in that provides it

  BlockInfo() = default;
  BlockInfo(std::string typeName, std::string desc) : type(std::move(typeName)), description(std::move(desc)) {}

  BlockInfo&& in(std::string name, std::string typeId, std::string doc, bool optional = false) &&;
  BlockInfo&& out(std::string name, std::string typeId, std::string doc) &&;
  BlockInfo&& param(ParamSpec spec) &&;
  BlockInfo&& flag(unsigned f) && { flags |= f; return std::move(*this); }

  /// "Segmentation" of "Segmentation/Threshold"; the part before the last '/'.
  std::string category() const;
  /// "Threshold" of "Segmentation/Threshold".
  std::string name() const;
  bool has(unsigned f) const { return (flags & f) == f; }
  /// The block reference's page and anchor for this block: "imgproc" and "filter-gaussianblur"
  /// (docs/blocks/imgproc.md#filter-gaussianblur).
  std::string referencePage() const { return plugin.empty() ? "core" : plugin; }
  std::string referenceAnchor() const;

  const ParamSpec* findParam(std::string_view n) const;
};

}  // namespace inet
