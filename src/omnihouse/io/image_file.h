// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "omnihouse/geometry/result.h"

namespace omnihouse::io {

struct ImageSize {
  int width_px = 0;
  int height_px = 0;
};

// The common size of the named images in `folder` (PNG, JPEG, PGM, ... as OpenCV reads them).
// Errors name the image that is missing, unreadable, or of a different size than the first.
Result<ImageSize> ReadCommonImageSize(const std::filesystem::path& folder, const std::vector<std::string>& names);

// The image at `path` as 8-bit grey (CV_8UC1), its pixels as stored (a JPEG's orientation tag is
// not applied). Errors name the file: missing, or not an image OpenCV can read.
Result<cv::Mat> ReadGreyImage(const std::filesystem::path& path);

}  // namespace omnihouse::io
