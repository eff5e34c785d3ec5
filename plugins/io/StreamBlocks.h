#pragma once
// Image sequences: the files of a folder or a pattern, one per pass.

#include <memory>
#include <cstdint>
#include <string>
#include <vector>

#include "logicnet/Block.h"

namespace inet::io {

/// IO/ImageSequence: the files of a folder or a glob pattern, one per pass.
class ImageSequence : public Block {
  static constexpr Out kImage{0, "image"}, kIndex{1, "index"}, kPath{2, "path"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
  void reset() override;

 protected:
  void paramChanged(std::string_view name) override;

 private:
  std::vector<std::string> files_;
  std::string located_;  // the pattern as found (its folder on the data search path)
  std::size_t next_ = 0;
  std::uint64_t seq_ = 0;  // images handed on since the start, over every round of a loop
  bool listed_ = false;
};

/// Paths matching `pattern`: a folder (every image in it) or a glob such as "data/left*.jpg";
/// sorted by name. Exposed for tests.
std::vector<std::string> listImages(const std::string& pattern);

}  // namespace inet::io
