#pragma once
// Writing values to files by extension, for inet-run --save (and the Designer's "save as").

#include <string>

#include "logicnet/Value.h"

namespace inet {

/// Writes `v` to `path`, choosing the format by extension: images losslessly (.png, .tif,
/// .tiff, .bmp, .pgm, .ppm, .pnm, .exr, .hdr; .jpg is written at quality 100 with a
/// warning), numbers, bools and strings as text (.txt or anything else), matrices and camera
/// models as OpenCV YAML/XML/JSON (.yml, .yaml, .xml, .json) or CSV (.csv), point clouds as
/// PCD or PLY, histograms as CSV. Returns "" on success, otherwise the reason; `warning`
/// receives a note such as a lossy format.
std::string writeValue(const Value& v, const std::string& path, std::string& warning);

}  // namespace inet
