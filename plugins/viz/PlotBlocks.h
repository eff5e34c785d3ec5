#pragma once
// Plots of numbers: a curve over a feedback loop's iterations or over passes.

#include "VizCommon.h"

namespace inet::viz {

/// View/Plot: a line plot of one column of a matrix against another, with axes and a marker.
INET_VIZ_BLOCK(Plot, static constexpr In kData{0, "data"}, kMarker{1, "marker"};
               static constexpr Out kImage{0, "image"};);

}  // namespace inet::viz
