#include "vtp/widgets/video_writer.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOggTheoraWriter.h>

#include <cstring>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <system_error>

namespace vtp {

struct VideoWriter::Encoder {
  vtkNew<vtkOggTheoraWriter> writer;
  vtkNew<vtkImageData> image;
};

namespace {

// A name beside the target that no other export uses.
std::string temporaryBeside(const std::string& path) {
  std::random_device rd;
  return path + ".part-" + std::to_string(rd()) + ".ogv";
}

}  // namespace

VideoWriter::VideoWriter(std::string path, int framesPerSecond)
    : path_(std::move(path)), temporary_(temporaryBeside(path_)), rate_(framesPerSecond) {
  if (rate_ < 1 || rate_ > 120)
    throw std::invalid_argument("video frame rate " + std::to_string(rate_) +
                                " per second: it must be 1 to 120");
  const std::filesystem::path folder = std::filesystem::path(path_).parent_path();
  std::error_code ec;
  if (!folder.empty() && !std::filesystem::is_directory(folder, ec))
    throw std::runtime_error("cannot write the video " + path_ + ": the folder " + folder.string() +
                             " does not exist");
  if (std::filesystem::is_directory(path_, ec))
    throw std::runtime_error("cannot write the video " + path_ + ": it is a folder");
}

VideoWriter::~VideoWriter() {
  if (encoder_) encoder_->writer->End();
  std::error_code ec;
  std::filesystem::remove(temporary_, ec);
}

void VideoWriter::add(const RgbImage& frame) {
  if (frame.width < 2 || frame.height < 2 ||
      frame.rgb.size() != static_cast<std::size_t>(frame.width) * frame.height * 3)
    throw std::invalid_argument("video frame " + std::to_string(frame.width) + " x " +
                                std::to_string(frame.height) + ": empty or malformed");
  const int w = frame.width & ~1, h = frame.height & ~1;  // even, for 4:2:0
  if (!encoder_) {
    width_ = w;
    height_ = h;
    encoder_ = std::make_unique<Encoder>();
    encoder_->image->SetDimensions(w, h, 1);
    encoder_->image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    encoder_->writer->SetInputData(encoder_->image);
    encoder_->writer->SetFileName(temporary_.c_str());
    encoder_->writer->SetRate(rate_);
    encoder_->writer->SetQuality(2);
    encoder_->writer->SubsamplingOn();
  } else if (w != width_ || h != height_) {
    throw std::invalid_argument("video frame " + std::to_string(frame.width) + " x " +
                                std::to_string(frame.height) + ": the video is " +
                                std::to_string(width_) + " x " + std::to_string(height_));
  }
  // VTK's rows run bottom to top.
  auto* dst = static_cast<unsigned char*>(encoder_->image->GetScalarPointer());
  for (int y = 0; y < h; ++y)
    std::memcpy(dst + static_cast<std::size_t>(h - 1 - y) * w * 3, frame.pixel(0, y),
                static_cast<std::size_t>(w) * 3);
  encoder_->image->Modified();
  if (frames_ == 0) encoder_->writer->Start();
  encoder_->writer->Write();
  if (encoder_->writer->GetError() != 0)
    throw std::runtime_error("cannot write the video " + path_ + ": " +
                             vtkGenericMovieWriter::GetStringFromErrorCode(
                                 static_cast<unsigned long>(encoder_->writer->GetError())));
  ++frames_;
}

void VideoWriter::finish() {
  if (!encoder_ || frames_ == 0) throw std::runtime_error("the video " + path_ + " has no frames");
  encoder_->writer->End();
  const bool failed = encoder_->writer->GetError() != 0;
  encoder_.reset();
  std::error_code ec;
  if (failed || !std::filesystem::exists(temporary_, ec))
    throw std::runtime_error("cannot write the video " + path_);
  std::filesystem::rename(temporary_, path_, ec);
  if (ec) throw std::runtime_error("cannot write the video " + path_ + ": " + ec.message());
}

}  // namespace vtp
