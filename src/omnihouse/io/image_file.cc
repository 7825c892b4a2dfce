// SPDX-License-Identifier: MIT
#include "omnihouse/io/image_file.h"

#include <opencv2/imgcodecs.hpp>

namespace omnihouse::io {
namespace {

// The image at `path` read with OpenCV's `flags`; errors name the file.
Result<cv::Mat> ReadImage(const std::filesystem::path& path, int flags) {
  using R = Result<cv::Mat>;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return R::Error(path.string() + ": image not found");
  cv::Mat image = cv::imread(path.string(), flags);
  if (image.empty()) return R::Error(path.string() + ": not an image OpenCV can read");
  return image;
}

}  // namespace

Result<ImageSize> ReadCommonImageSize(const std::filesystem::path& folder, const std::vector<std::string>& names) {
  using R = Result<ImageSize>;
  if (names.empty()) return R::Error(folder.string() + ": no images named");
  ImageSize size;
  for (const std::string& name : names) {
    const std::filesystem::path path = folder / name;
    const Result<cv::Mat> read = ReadImage(path, cv::IMREAD_UNCHANGED);
    if (!read) return R::Error(read.error());
    const cv::Mat& image = *read;
    if (size.width_px == 0) {
      size = {image.cols, image.rows};
    } else if (image.cols != size.width_px || image.rows != size.height_px) {
      return R::Error(path.string() + ": is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                      " px, expected " + std::to_string(size.width_px) + "x" + std::to_string(size.height_px) +
                      " like " + names.front());
    }
  }
  return size;
}

Result<cv::Mat> ReadGreyImage(const std::filesystem::path& path) {
  // As stored, like ReadCommonImageSize: a JPEG's orientation tag would turn the pixels away from
  // coordinates measured on the file's own grid.
  return ReadImage(path, cv::IMREAD_GRAYSCALE | cv::IMREAD_IGNORE_ORIENTATION);
}

}  // namespace omnihouse::io
