#pragma once
// IO/GenICamCamera: a GigE Vision camera through aravis, opened by its address (never by
// discovery, which broadcasts on every interface), each frame waited for with a timeout.

#include <memory>
#include <string>

#include "CaptureBlocks.h"
#include "logicnet/Block.h"

namespace inet::capture {

class GenICamCamera : public Block {
  static constexpr Out kImage{0, "image"}, kIndex{1, "index"}, kExposure{2, "exposure"}, kGain{3, "gain"}, kCamera{4, "camera"};

 public:
  static BlockInfo describe();
  ~GenICamCamera() override;
  void process(ProcessContext& ctx) override;
  void reset() override;
  void validate(std::vector<std::string>& problems) const override;

  /// The local address the system routes to `device` from (no packet is sent), or "".
  static std::string routeTo(const std::string& device);

  struct Device;  // the aravis objects

 protected:
  void paramChanged(std::string_view name) override;

 private:
  std::shared_ptr<Device> device_;
  std::int64_t index_ = 0;
  Calibration calibration_;
};

}  // namespace inet::capture
