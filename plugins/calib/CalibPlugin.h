#pragma once
// Registration functions of the calibration plug-in's source files.

namespace inet {
class BlockRegistry;
}

namespace inet::calib {
void registerDetectBlocks(BlockRegistry& r);
void registerCalibrateBlocks(BlockRegistry& r);
void registerCameraBlocks(BlockRegistry& r);
}  // namespace inet::calib
