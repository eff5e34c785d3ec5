#pragma once
// Lists of files: the files of a folder that match a pattern, for blocks that map over them.

#include <string>
#include <vector>

#include "logicnet/Block.h"

namespace inet::io {

/// The regular files in `folder` (and its sub-folders when `recursive`) whose names match one
/// of `patterns` (shell patterns: * ? [..]), sorted by path. An empty `patterns` matches all.
std::vector<std::string> matchingFiles(const std::string& folder, const std::vector<std::string>& patterns,
                                       bool recursive);

/// IO/ListFiles: the files of a folder that match a pattern, as a list.
class ListFiles : public Block {
  static constexpr Out kFiles{0, "files"}, kCount{1, "count"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
};

}  // namespace inet::io
