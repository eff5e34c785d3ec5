#pragma once
// IO/GStreamerSource: the frames of any GStreamer pipeline, pulled from its appsink with a
// timeout on the block's own thread, so that no pipeline can hang a net.

#include <cstdint>
#include <memory>
#include <string>

#include "CaptureBlocks.h"
#include "logicnet/Block.h"

namespace inet::capture {

class GStreamerSource : public Block {
  static constexpr Out kImage{0, "image"}, kIndex{1, "index"}, kCamera{2, "camera"};

 public:
  static BlockInfo describe();
  ~GStreamerSource() override;
  void process(ProcessContext& ctx) override;
  void reset() override;
  void validate(std::vector<std::string>& problems) const override;

  /// The pipeline that is played: `pipeline`, ending in an appsink (one named "inet_sink" is
  /// added when the text names no appsink: after a videoconvert, keeping only the newest frame
  /// when `latest`).
  static std::string completePipeline(const std::string& pipeline, bool latest);

  struct Pipeline;  // the GStreamer objects

 protected:
  void paramChanged(std::string_view name) override;

 private:
  std::shared_ptr<Pipeline> pipeline_;
  std::int64_t index_ = 0;
  Calibration calibration_;
};

}  // namespace inet::capture
