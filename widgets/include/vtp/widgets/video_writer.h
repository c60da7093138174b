#pragma once
// VideoWriter: RGB frames to a video file for slides (Ogg Theora, .ogv, through VTK's
// vtkOggTheoraWriter; LibreOffice, browsers and VLC play it). The GUI's File > Export stage
// as video and `vtp-studio --steps FROM:TO --screenshot OUT.ogv` use it. Every frame has the
// first frame's size (odd sizes lose their last column or row: Theora's 4:2:0 needs even
// ones). The video is written to a temporary file beside the target and renamed by
// finish(), so an export that fails or is cancelled leaves no half video.

#include <memory>
#include <string>

#include "vtp/io/png_image.h"

namespace vtp {

class VideoWriter {
 public:
  // Throws std::invalid_argument for a rate outside [1, 120] frames per second.
  VideoWriter(std::string path, int framesPerSecond);
  ~VideoWriter();  // without finish(): the temporary file is removed, the target untouched
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Throws std::invalid_argument for an empty frame or one of another size, and
  // std::runtime_error naming the file when the encoder or the disk fails.
  void add(const RgbImage& frame);
  // Ends the stream and moves it to the target path (replacing a file there). Throws
  // std::runtime_error naming the file on failure or without frames.
  void finish();

  int frames() const { return frames_; }

 private:
  struct Encoder;
  std::string path_;
  std::string temporary_;
  int rate_;
  int frames_ = 0;
  int width_ = 0, height_ = 0;
  std::unique_ptr<Encoder> encoder_;
};

}  // namespace vtp
