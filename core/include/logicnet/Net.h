#pragma once
// The net (the paper's CImageNet): blocks, links, feedback rules, layout.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "logicnet/Block.h"
#include "logicnet/BlockRegistry.h"

namespace inet {

/// A link (the paper's delta): output `fromPort` of block `fromBlock` into input `toPort`
/// of block `toBlock`. A feedback link ends at the "feedback" input that a feedback rule
/// gives its block.
struct Link {
  int fromBlock = 0;
  std::string fromPort;
  int toBlock = 0;
  std::string toPort;
  bool feedback = false;
  bool operator==(const Link&) const = default;
};

/// The name of the input a feedback rule adds to its block, and of the output that carries
/// the loop's history (a matrix with one row per iteration: parameter values, criterion).
inline constexpr const char* FeedbackInput = "feedback";
inline constexpr const char* HistoryOutput = "history";

enum class Objective { None, Goal, Minimize, Maximize };
/// The names of the built-in strategies, for FeedbackRule::strategy (docs/feedback.md):
///  - Sweep: every value of one parameter from `from` to `to` in steps of `step`.
///  - Bisect: halves [from, to] toward a goal range; assumes a monotonic criterion.
///  - Golden: golden-section search for a minimum or maximum; assumes a unimodal criterion.
///  - NelderMead: the downhill simplex over one or more parameters (of one or several
///    blocks), on the grid their steps define, inside their ranges.
/// A rule may name any strategy registered in FeedbackStrategyRegistry, a plug-in's as well.
namespace Strategy {
inline constexpr const char* Sweep = "sweep";
inline constexpr const char* Bisect = "bisect";
inline constexpr const char* Golden = "golden";
inline constexpr const char* NelderMead = "nelder-mead";
}  // namespace Strategy
const char* toString(Objective o);
std::optional<Objective> objectiveFromString(std::string_view s);

/// A parameter a feedback rule drives, over [from, to] in steps of `step`.
struct FeedbackParam {
  std::string name;
  double from = 0, to = 0, step = 1;
  std::optional<double> initial;  ///< bump-free start value of the first pass
  int block = 0;  ///< the block that owns the parameter; 0 means the rule's own block
  bool operator==(const FeedbackParam&) const = default;
};

/// The rule of a feedback block (the paper's B_F): how its parameter changes from one
/// iteration to the next, and when the loop stops.
struct FeedbackRule {
  int block = 0;
  std::vector<FeedbackParam> params;
  Objective objective = Objective::None;
  std::string strategy = Strategy::Sweep;  ///< a name in FeedbackStrategyRegistry
  double goalMin = 0, goalMax = 0;  ///< Objective::Goal: stop once the criterion is inside
  std::vector<double> ignore;       ///< criterion values that never count (the paper ignores 0)
  int maxIterations = 0;            ///< mandatory bound on re-runs, > 0
  double timeLimit = 0;             ///< seconds; 0 = none
  bool operator==(const FeedbackRule&) const = default;
};

/// An inner parameter offered as a parameter of the sub-net block that runs this net.
struct ExposedParam {
  int block = 0;
  std::string param;
  std::string as;
  bool operator==(const ExposedParam&) const = default;
};

/// One thing that keeps a net from running, naming the block (-1: the whole net).
struct Problem {
  int blockId = -1;
  std::string text;
};

class Net;
/// The net a Net/SubNet block runs (its blocks hold the outputs of the last run of the net
/// around it); nullptr for any other block, or when its file could not be loaded.
const Net* subNetInner(const Block& block);

/// One change of a net, as Net::observe() reports it.
struct NetChange {
  enum class Kind {
    BlockAdded,       ///< `block` was added
    BlockRemoved,     ///< `block` was removed (its links were reported removed before)
    BlockRenamed,     ///< `block` has a new name
    BlockMoved,       ///< `block` has a new position
    ParamChanged,     ///< parameter `param` of `block` has a new value
    PortsChanged,     ///< the ports or parameters of `block` changed (a count, a sub-net's file)
    LinkAdded,        ///< `link` was added
    LinkRemoved,      ///< `link` was removed
    FeedbackChanged,  ///< the feedback rule of `block` was set or removed
    ExposedChanged,   ///< the parameters the net exposes changed
    Replaced,         ///< everything may have changed (Net::assign): read the net again
    Destroyed,        ///< the net is being destroyed: forget it (no unobserve() needed)
  };
  Kind kind;
  int block = 0;
  std::string param;
  Link link;
  // What the change replaced, for an undo (the Designer's undo steps are made of changes):
  ParamValue before{};                ///< ParamChanged: the value before
  bool beforeSet = false;             ///< ParamChanged: whether it was set explicitly (else its default)
  std::string oldName{};              ///< BlockRenamed: the name before
  double x = 0, y = 0;                ///< BlockMoved: the position before; BlockRemoved: the block's position
  std::optional<FeedbackRule> rule{};  ///< FeedbackChanged: the rule before (none: there was none); BlockRemoved: its rule
  std::vector<ExposedParam> exposed{};  ///< ExposedChanged: the exposed parameters before
  /// PortsChanged: the values set on the block for parameters its new ones no longer have.
  std::vector<std::pair<std::string, ParamValue>> dropped{};
  /// BlockRemoved: the removed block. An observer may take it (std::move(*taken)) to keep it,
  /// results and all; otherwise it is destroyed after the notification.
  std::unique_ptr<Block>* taken = nullptr;
};

/// A net of blocks. Owns its blocks. Not thread-safe: edit it only while it does not run.
///
///   Net net;
///   int load = net.addBlock("IO/LoadImage", "load");
///   int thr = net.addBlock("Segmentation/Threshold");
///   if (auto why = net.connect({load, "image", thr, "image"}); !why.empty()) ...;
///   for (const Problem& p : net.validate()) std::cerr << p.text << '\n';
class Net {
 public:
  explicit Net(const BlockRegistry& registry = BlockRegistry::global());
  ~Net();
  Net(const Net&) = delete;
  Net& operator=(const Net&) = delete;

  const BlockRegistry& registry() const { return *registry_; }

  /// Adds a block of a registered type and returns its id. `name` must be unique and made
  /// of letters, digits, '_' and '-'; empty picks one from the type ("threshold2"). id 0
  /// picks the next free id. Throws Error for an unknown type, a taken name or id.
  int addBlock(std::string_view type, std::string name = {}, int id = 0);
  /// Adds a block instance made elsewhere (a placeholder, a block built by hand).
  int addBlock(std::unique_ptr<Block> block, std::string name = {}, int id = 0);
  /// Removes a block with its links and feedback rule.
  void removeBlock(int id);
  /// Removes a block as removeBlock() does and hands it over, outputs and all (nullptr when
  /// there is no such block or an observer kept it); addBlock(std::move(b), name, id) puts it back.
  std::unique_ptr<Block> takeBlock(int id);
  void renameBlock(int id, std::string name);

  Block* block(int id) const;
  Block* blockByName(std::string_view name) const;
  /// Ids in ascending order.
  std::vector<int> blockIds() const;
  std::size_t blockCount() const { return nodes_.size(); }

  /// Links two ports. Returns "" on success, otherwise why not: an unknown block or port,
  /// incompatible types ("image output into double input"), an input already linked.
  std::string connect(const Link& link);
  /// Like connect(), replacing a link already in the input (one step for undo).
  std::string replaceLink(const Link& link);
  /// Removes the link into (toBlock, toPort); false if there is none.
  bool disconnect(int toBlock, std::string_view toPort);
  const std::vector<Link>& links() const { return links_; }
  /// The link into an input, or nullptr.
  const Link* linkInto(int toBlock, std::string_view toPort) const;
  /// Why `link` would be refused, "" if it is fine (does not check for an existing link).
  std::string checkLink(const Link& link) const;

  /// Sets (replaces) the feedback rule of a block; a feedback link into the block stays.
  /// Returns "" or the reason it is refused.
  std::string setFeedback(const FeedbackRule& rule);
  /// Removes the block's rule and, unless `keepLink`, the feedback link into it.
  void removeFeedback(int block, bool keepLink = false);
  const FeedbackRule* feedback(int block) const;
  const std::vector<FeedbackRule>& feedbackRules() const { return rules_; }

  /// Offers inner parameter `e.param` of `e.block` as parameter `e.as` of the sub-net blocks
  /// that run this net. Returns "" or the reason it is refused.
  std::string exposeParam(const ExposedParam& e);
  /// Takes the exposure of `param` of `block` back; false when it was not exposed. Sub-net
  /// blocks that run this net lose the parameter when they load it again (a value set there
  /// is then dropped).
  bool unexposeParam(int block, std::string_view param);

  /// Gives each block the outputs of the block with the same id and type in `other` (the inner
  /// net of a sub-net block after the net around it ran: subNetInner()), to show them before
  /// this net runs. The blocks stay dirty: the next run computes them again. Returns how many
  /// blocks got outputs.
  int adoptOutputs(const Net& other);
  const std::vector<ExposedParam>& exposedParams() const { return exposed_; }
  /// Puts `v` in output `port` of block `blockId` as if the block had computed it: a result
  /// computed elsewhere (by a remote engine running this net), to be shown. The block stays as
  /// dirty as it was. False when there is no such block or output.
  bool showResult(int blockId, std::string_view port, Value v);
  /// Marks the block clean: its outputs are its results for the parameters and inputs it has now,
  /// computed elsewhere (a remote engine's pass reported it done). False when there is no such
  /// block.
  bool markCurrent(int blockId);

  /// Takes over all that `other` holds (blocks, links, rules, exposed parameters, layout,
  /// description, Designer state, file name) and leaves it empty; this stays the object that
  /// executors and views know. A block of `other` with the id, type, ports and parameter
  /// values of a block of this net takes that block's outputs and its dirty flag, so a net
  /// restored as it was (an undo) keeps the results of the blocks it did not change.
  void assign(Net&& other);

  /// Sets a parameter by "blockName.param" text (as in --set); throws ParamError.
  void setParamText(std::string_view blockDotParam, std::string_view text);

  void setPosition(int id, double x, double y);
  std::pair<double, double> position(int id) const;

  const std::string& description() const { return description_; }
  void setDescription(std::string d) { description_ = std::move(d); }
  /// Designer state kept verbatim on round trip (an XML fragment).
  const std::string& designerState() const { return designerState_; }
  void setDesignerState(std::string xml) { designerState_ = std::move(xml); }
  /// Where the net was loaded from ("" when built in memory).
  const std::string& fileName() const { return fileName_; }
  void setFileName(std::string f) { fileName_ = std::move(f); }

  /// Every problem at once: unknown block types, missing required inputs, type mismatches,
  /// cycles without a feedback link, feedback rules that do not fit, broken sub-nets.
  std::vector<Problem> validate() const;

  /// Changes with every structural edit (blocks, links, rules); the executor recompiles.
  std::uint64_t structureVersion() const { return version_; }
  void markAllDirty();
  /// Calls reset() on every block (sequences restart) and marks them dirty.
  void resetAll();

  /// Ids of blocks downstream of `id` along non-feedback links, `id` first, in topological
  /// order (the paper's extended post blocks).
  std::vector<int> downstream(int id) const;

  /// Calls `f` after each change of the net (a block added, a parameter set, a link removed,
  /// ...), on the thread that made the change, once the net is consistent again; views update
  /// only what changed. Returns a handle for unobserve(). Observers must not edit the net.
  int observe(std::function<void(const NetChange&)> f);
  void unobserve(int handle);
  /// True while someone observes the net (changes are then described, with what they replaced).
  bool observed() const { return !observers_.empty(); }

 private:
  friend class Block;
  void notify(const NetChange& c) const;
  std::vector<std::pair<int, std::function<void(const NetChange&)>>> observers_;
  int nextObserver_ = 1;

  struct Node {
    std::unique_ptr<Block> block;
    double x = 0, y = 0;
  };
  std::string uniqueName(std::string_view base) const;
  const PortSpec* inputSpec(int block, std::string_view port) const;
  const PortSpec* outputSpec(int block, std::string_view port) const;

  const BlockRegistry* registry_;
  std::map<int, Node> nodes_;
  std::unordered_map<std::string, int> names_;                 // name -> id
  mutable std::unordered_map<std::string, int> nextSuffix_;    // base name -> next number to try
  std::vector<Link> links_;
  std::map<std::pair<int, std::string>, std::size_t> into_;  // (toBlock, toPort) -> index in links_
  void reindexLinks();
  std::vector<FeedbackRule> rules_;
  std::vector<ExposedParam> exposed_;
  std::string description_, designerState_, fileName_;
  std::uint64_t version_ = 1;
};

/// True when `name` is a valid block name.
bool isValidBlockName(std::string_view name);

}  // namespace inet
