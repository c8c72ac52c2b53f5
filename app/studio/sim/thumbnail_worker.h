#pragma once
// Library thumbnails rendered by the engine (Renderer, the same shading as the chaser camera)
// on a worker thread of their own, with their own OSMesa context, so the UI opens at once and
// fills the library list as they arrive.
#include <atomic>
#include <mutex>
#include <opencv2/core.hpp>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "engine/io/target_library.h"

namespace avt {

class ThumbnailWorker {
 public:
  // Starts rendering every entry, `size_px` square.
  ThumbnailWorker(std::vector<LibraryEntry> entries, int size_px);
  ~ThumbnailWorker();  // stops after the thumbnail in progress and joins
  ThumbnailWorker(const ThumbnailWorker&) = delete;
  ThumbnailWorker& operator=(const ThumbnailWorker&) = delete;

  // Moves out the thumbnails finished since the last call: (model name, CV_8UC3 RGB).
  std::vector<std::pair<std::string, cv::Mat>> take_finished();

 private:
  void run(std::vector<LibraryEntry> entries, int size_px);

  std::mutex mutex_;
  std::vector<std::pair<std::string, cv::Mat>> finished_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace avt
