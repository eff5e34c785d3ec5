#pragma once
// Grouping blocks of a net into a sub-net, as data: the selected blocks become an inner net with
// Net/Input and Net/Output blocks for the links that cross the border of the selection, and the
// outer net gets one Net/SubNet block in their place, linked to the outside ends.

#include <memory>
#include <string>
#include <vector>

#include "logicnet/Net.h"

namespace inet {

/// A port of the new sub-net block and the outside ends it is linked to.
struct SubNetPort {
  std::string name;  ///< port name (the Net/Input's or Net/Output's 'name')
  std::string type;  ///< data type id
  /// Input: the outer output that feeds it (fromBlock, fromPort). Output: the outer inputs it
  /// feeds (toBlock, toPort), one or more.
  std::vector<Link> outside;
};

/// The result of splitSubNet().
struct SubNetSplit {
  std::unique_ptr<Net> inner;      ///< the selected blocks with Net/Input and Net/Output added
  std::vector<SubNetPort> inputs;  ///< in the order of the inner Net/Input blocks' ids
  std::vector<SubNetPort> outputs;
  std::vector<int> grouped;        ///< the ids of the selected blocks in the outer net
  double x = 0, y = 0;             ///< where the sub-net block goes (the group's top-left)
};

/// Splits the blocks `ids` of `net` off into an inner net, without changing `net`.
///  - Every outer output that feeds a selected block becomes one Net/Input (typed as that
///    output, named after the first inner input it feeds: "image", or "blur_image" when
///    "image" is taken); every selected output that feeds an outer block becomes one
///    Net/Output (named after that output in the same way).
///  - Feedback rules wholly inside the selection go inside; the exposed parameters of
///    selected blocks stay exposed inside under the same names.
///  - Relative paths in parameters (files, nested sub-nets) are rewritten so that they name
///    the same files from `innerDir`, the folder the inner net will be saved in; `baseDir`
///    is the folder of the outer net ("" for the current folder).
/// Throws Error, with a message naming the blocks, when the selection is empty or names a
/// block that is not there, when a feedback rule or feedback link crosses the border, when a
/// path leaves the selection and comes back into it (the sub-net block would be in a cycle),
/// or when the outer net exposes a parameter of a selected block.
SubNetSplit splitSubNet(const Net& net, const std::vector<int>& ids, const std::string& baseDir,
                        const std::string& innerDir);

/// Replaces the grouped blocks of `net` by one Net/SubNet block named `name` (made unique)
/// whose 'net' parameter is `netParam`, resolved against `baseDir`; the inner net must already
/// be saved there. Links the new block's ports to the outside ends of `split`. Returns the new
/// block's id. Throws Error when the saved inner net does not have the ports of `split`.
int applySubNetSplit(Net& net, const SubNetSplit& split, const std::string& netParam, const std::string& name,
                     const std::string& baseDir);

}  // namespace inet
