#pragma once
// VideoWriter: RGB frames to a video file for slides (Ogg Theora, .ogv, through VTK's
// vtkOggTheoraWriter; LibreOffice, browsers and VLC play it). The GUI's File > Export stage
// as video and `vtp-studio --steps FROM:TO --screenshot OUT.ogv` use it. Every frame has the
// first frame's size (odd sizes lose their last column or row: Theora's 4:2:0 needs even
// ones). The encoder writes a hidden temporary file beside the target (removed on a
// terminating signal); finish() checks that its stream is whole and writes it as any output
// (writeFileAtomically), so an export that fails, is cancelled or runs out of disk leaves no
// half video and the old file as it was.

#include <memory>
#include <string>

#include "vtp/io/png_image.h"

namespace vtp {

// Whether the bytes are one whole Ogg stream: pages from the start, each with its capture
// pattern, checksum and next sequence number, the end-of-stream page last and nothing after.
bool oggStreamComplete(const std::string& bytes);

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
  struct Guard;
  std::string path_;
  std::string temporary_;
  int rate_;
  std::unique_ptr<Guard> guard_;
  int frames_ = 0;
  int width_ = 0, height_ = 0;
  std::unique_ptr<Encoder> encoder_;
};

}  // namespace vtp
