// Canvases of one size appended as the frames of a Motion-JPEG AVI (OpenCV's built-in encoder,
// which needs no codec on the machine). OpenCV stays inside video_writer.cpp: the frames are
// drawn by cairo like every other figure and handed over as pixels.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "reports/canvas.h"

namespace vsss::reports {

class VideoWriter {
 public:
  // Throws std::runtime_error naming the path when the file cannot be opened for writing.
  VideoWriter(const std::string& path, double fps, int width_px, int height_px);
  VideoWriter(VideoWriter&&) noexcept;
  VideoWriter& operator=(VideoWriter&&) noexcept;
  ~VideoWriter();

  // Throws std::invalid_argument when the canvas is not the size given at construction.
  void add(const Canvas& frame);
  std::int64_t frames_written() const;
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vsss::reports
