#pragma once
// IO/GStreamerSource: the frames of any GStreamer pipeline, through OpenCV's GStreamer back-end,
// checked by GStreamer's own parser first and read on a capture thread with a timeout.

#include <memory>
#include <string>

#include "CaptureThread.h"
#include "logicnet/Block.h"

namespace inet::capture {

class GStreamerSource : public Block {
  static constexpr Out kImage{0, "image"}, kIndex{1, "index"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
  void reset() override;
  void validate(std::vector<std::string>& problems) const override;

  /// The pipeline OpenCV is given: `pipeline`, ending in an appsink (one is added when the text
  /// names none: after a videoconvert, keeping only the latest frame when `latest`).
  static std::string completePipeline(const std::string& pipeline, bool latest);
  /// GStreamer's parser on `pipeline` (without starting it): "" or its complaint.
  static std::string parseProblem(const std::string& pipeline);

 protected:
  void paramChanged(std::string_view name) override;

 private:
  std::unique_ptr<CaptureThread> capture_;
  std::string stalled_;  // why the source stopped answering; the block stays failed until reset
  std::int64_t index_ = 0;
};

}  // namespace inet::capture
