// The frames as OpenCV images, for algos/features' own sources (the only place OpenCV types
// cross a header there; the public headers stay free of them).
#pragma once

#include <opencv2/core.hpp>

#include "core/png.h"

namespace grove::algos {

// An 8-bit grey or RGB frame as 8-bit grey (a copy); `who` names the caller in the error for
// any other format.
cv::Mat GreyMat(const core::Image& image, const char* who);

}  // namespace grove::algos
