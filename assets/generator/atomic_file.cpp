#include "atomic_file.h"

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

namespace avt::assets {

void writeFileAtomically(const std::filesystem::path& path, const std::string& content) {
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    if (!out.flush()) throw std::runtime_error("cannot write " + temporary.string());
  }
  std::filesystem::rename(temporary, path);
}

void writePngAtomically(const std::filesystem::path& path, const cv::Mat& image) {
  // cv::imwrite picks the codec from the extension, so the temporary name ends in .png.
  std::filesystem::path temporary = path;
  temporary.replace_extension(".tmp.png");
  if (!cv::imwrite(temporary.string(), image, {cv::IMWRITE_PNG_COMPRESSION, 9}))
    throw std::runtime_error("cannot write " + temporary.string());
  std::filesystem::rename(temporary, path);
}

}  // namespace avt::assets
