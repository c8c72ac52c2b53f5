// Files are written under a temporary name and renamed into place, so an interrupted run
// never leaves a half-written asset that looks whole.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

namespace avt::assets {

// Writes `content` to `path` atomically; throws std::runtime_error on failure.
void writeFileAtomically(const std::filesystem::path& path, const std::string& content);
// Writes `image` (BGR, as OpenCV stores it) to the PNG `path` at the highest compression,
// atomically; throws std::runtime_error on failure.
void writePngAtomically(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace avt::assets
