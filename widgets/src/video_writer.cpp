#include "vtp/widgets/video_writer.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOggTheoraWriter.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <stdexcept>
#include <system_error>

#include "vtp/support/file_paths.h"
#include "vtp/support/input_error.h"

namespace vtp {

struct VideoWriter::Encoder {
  vtkNew<vtkOggTheoraWriter> writer;
  vtkNew<vtkImageData> image;
};

struct VideoWriter::Guard {
  explicit Guard(const std::string& path) : guard(path) {}
  TemporaryFileGuard guard;  // the encoder's file, removed on a terminating signal
};

namespace {

// A hidden name beside the target that no other export uses.
std::string temporaryBeside(const std::string& path) {
  std::random_device rd;
  const std::filesystem::path p(path);
  return (p.parent_path() /
          ("." + p.filename().string() + ".part-" + std::to_string(rd()) + ".ogv"))
      .string();
}

// The CRC of Ogg pages (RFC 3533: polynomial 0x04c11db7, not reflected, initial 0).
std::uint32_t oggCrc(std::uint32_t crc, const unsigned char* data, std::size_t size) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t r = i << 24;
      for (int k = 0; k < 8; ++k)
        r = (r & 0x80000000u) != 0 ? (r << 1) ^ 0x04c11db7u : r << 1;
      t[i] = r;
    }
    return t;
  }();
  for (std::size_t i = 0; i < size; ++i)
    crc = (crc << 8) ^ table[((crc >> 24) ^ data[i]) & 0xFF];
  return crc;
}

}  // namespace

bool oggStreamComplete(const std::string& bytes) {
  const auto* d = reinterpret_cast<const unsigned char*>(bytes.data());
  std::size_t at = 0;
  bool ended = false;
  std::map<std::uint32_t, std::uint32_t> nextSequence;  // per stream serial
  while (at < bytes.size()) {
    if (ended || bytes.size() - at < 27 || std::memcmp(d + at, "OggS", 4) != 0 || d[at + 4] != 0)
      return false;
    const unsigned char type = d[at + 5];
    std::uint32_t serial = 0, sequence = 0, crc = 0;
    for (int k = 3; k >= 0; --k) {
      serial = (serial << 8) | d[at + 14 + k];
      sequence = (sequence << 8) | d[at + 18 + k];
      crc = (crc << 8) | d[at + 22 + k];
    }
    const std::size_t segments = d[at + 26];
    if (bytes.size() - at < 27 + segments) return false;
    std::size_t body = 0;
    for (std::size_t k = 0; k < segments; ++k)
      body += d[at + 27 + k];
    const std::size_t page = 27 + segments + body;
    if (bytes.size() - at < page) return false;
    // (The checksum is of the page with its own field as zeros.)
    static constexpr unsigned char kZeros[4] = {0, 0, 0, 0};
    const std::uint32_t sum =
        oggCrc(oggCrc(oggCrc(0, d + at, 22), kZeros, 4), d + at + 26, page - 26);
    if (sum != crc) return false;
    const auto it = nextSequence.find(serial);
    if ((it == nextSequence.end() ? 0u : it->second) != sequence) return false;
    nextSequence[serial] = sequence + 1;
    if ((type & 0x04) != 0) ended = true;  // end of stream: the last page (one stream)
    at += page;
  }
  return ended;
}

namespace {}  // namespace

VideoWriter::VideoWriter(std::string path, int framesPerSecond)
    : path_(std::move(path)),
      temporary_(temporaryBeside(path_)),
      rate_(framesPerSecond),
      guard_(std::make_unique<Guard>(temporary_)) {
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
  // VTK's encoder does not check its writes: on a full disk it left an empty or cut file and
  // the export said it was done (the ninth hostile campaign). Its stream must be whole (every
  // Ogg page there, checksums right, the end-of-stream page last); then it is written as any
  // output is (writeFileAtomically: fsync'd, errors named, a link's target written, the old
  // file's permissions kept, the old file intact on failure).
  std::string bytes;
  {
    std::ifstream in(temporary_, std::ios::binary);
    char chunk[65536];
    while (in.read(chunk, sizeof chunk) || in.gcount() > 0)
      bytes.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (!in.is_open() || in.bad()) bytes.clear();  // unreadable: not taken as a video
  }
  std::filesystem::remove(temporary_, ec);
  if (!oggStreamComplete(bytes))
    throw std::runtime_error("cannot write the video " + path_ +
                             ": the encoder's stream is incomplete (" +
                             std::to_string(bytes.size()) +
                             " bytes written; is the disk full?); the old file is left as it is");
  try {
    writeFileAtomically(path_, bytes);
  } catch (const InputError& e) {
    throw std::runtime_error(std::string("the video: ") + e.what());
  }
}

}  // namespace vtp
