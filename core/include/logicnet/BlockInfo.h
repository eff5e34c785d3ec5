#pragma once
// The static self-description of a block class.

#include <string>
#include <string_view>
#include <vector>

#include "logicnet/Param.h"
#include "logicnet/Ports.h"

namespace inet {

/// A typed port with its documentation.
struct PortSpec {
  std::string name;
  std::string type;  ///< a data type id, e.g. type::Image
  std::string doc;
  bool optional = false;  ///< inputs only: the block runs without a link here
};

/// Repeated inputs `name`0 .. `name`N-1, N the value of integer parameter `countParam`; or, when
/// `countParam` is a text parameter, one input per comma-separated name in it.
struct PortGroup {
  std::string name;
  std::string type;
  std::string doc;  ///< "{}" in it is replaced by the port's number
  std::string countParam;
  bool optional = false;
  /// The k-th port of the group.
  PortSpec port(int k) const { return port(name + std::to_string(k), std::to_string(k)); }
  /// A port of the group named `portName`, its doc with "{}" replaced by `fill`.
  PortSpec port(std::string portName, const std::string& fill) const;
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
  std::vector<PortSpec> inputs;  ///< the fixed inputs
  std::vector<PortSpec> outputs;
  std::vector<ParamSpec> params;
  std::vector<PortGroup> inputGroups;  ///< repeated inputs, after the fixed ones
  /// A port handle that does not match its place (see Ports.h): the registry refuses the block.
  std::string handleProblem;
  unsigned flags = NoFlags;
  std::string plugin;  ///< filled in by the registry: the plug-in that provides it

  BlockInfo() = default;
  BlockInfo(std::string typeName, std::string desc) : type(std::move(typeName)), description(std::move(desc)) {}

  BlockInfo&& in(std::string name, std::string typeId, std::string doc, bool optional = false) &&;
  BlockInfo&& out(std::string name, std::string typeId, std::string doc) &&;
  /// The port of handle `h`; `h` must be declared at the place this port takes.
  BlockInfo&& in(In h, std::string typeId, std::string doc, bool optional = false) &&;
  BlockInfo&& out(Out h, std::string typeId, std::string doc) &&;
  /// Repeated inputs g.name0 .. g.nameN-1 after the fixed inputs, N = integer parameter
  /// `countParam` (declared with param()); "{}" in `doc` becomes the port's number. With a text
  /// parameter, one input for each comma-separated name in it ("{}" becomes the name; a bad or
  /// repeated name leaves the ports as they were and is a problem of the block).
  BlockInfo&& repeatedIn(InGroup g, std::string typeId, std::string doc, std::string countParam,
                         bool optional = false) &&;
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
  /// The inputs as the documentation lists them: the fixed ones, then one entry per group
  /// ("view0 .. viewN-1", N = the count parameter).
  std::vector<PortSpec> documentedInputs() const;
};

}  // namespace inet
