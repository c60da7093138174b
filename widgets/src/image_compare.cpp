#include "vtp/widgets/image_compare.h"

#include <vtkImageData.h>
#include <vtkImageDifference.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <cstring>
#include <stdexcept>

#include "vtp/io/png_image.h"

namespace vtp {
namespace {

// An 8-bit PNG as RGB image data (vtp::readPng: headers and sizes checked before decoding,
// corrupt data refused); throws naming the file and its role.
vtkSmartPointer<vtkImageData> readRgb(const std::string& path, const char* role) {
  RgbImage png;
  try {
    png = readPng(path);
  } catch (const InputError& e) {
    throw std::runtime_error(std::string(role) + " " + e.what());
  }
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(png.width, png.height, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<unsigned char*>(img->GetScalarPointer());
  for (int y = 0; y < png.height; ++y)  // VTK's rows run bottom to top
    std::memcpy(dst + static_cast<std::size_t>(png.height - 1 - y) * png.width * 3, png.pixel(0, y),
                static_cast<std::size_t>(png.width) * 3);
  return img;
}

void writeRgb(vtkImageData* img, const std::string& path) {
  int dims[3];
  img->GetDimensions(dims);
  if (img->GetScalarType() != VTK_UNSIGNED_CHAR || img->GetNumberOfScalarComponents() < 3)
    throw std::runtime_error("cannot write the difference image " + path);
  const int comps = img->GetNumberOfScalarComponents();
  RgbImage out;
  out.width = dims[0];
  out.height = dims[1];
  out.rgb.resize(static_cast<std::size_t>(dims[0]) * dims[1] * 3);
  const auto* src = static_cast<const unsigned char*>(img->GetScalarPointer());
  for (int y = 0; y < dims[1]; ++y)
    for (int x = 0; x < dims[0]; ++x)
      std::memcpy(out.pixel(x, dims[1] - 1 - y),
                  src + (static_cast<std::size_t>(y) * dims[0] + x) * comps, 3);
  writePng(path, out);
}

}  // namespace

ImageComparison compareImages(const std::string& a, const std::string& b, double threshold,
                              const std::string& diffOut) {
  auto ia = readRgb(a, "output");
  auto ib = readRgb(b, "baseline");
  int da[3], db[3];
  ia->GetDimensions(da);
  ib->GetDimensions(db);
  if (da[0] != db[0] || da[1] != db[1])
    throw std::runtime_error("image sizes differ: " + a + " is " + std::to_string(da[0]) + "x" +
                             std::to_string(da[1]) + ", " + b + " is " + std::to_string(db[0]) +
                             "x" + std::to_string(db[1]));

  // Threshold 0: every channel difference counts (the default of 105 hides real changes).
  vtkNew<vtkImageDifference> diff;
  diff->SetThreshold(0);
  diff->SetInputData(ia);
  diff->SetImageData(ib);
  diff->Update();
  ImageComparison r;
  r.score = diff->GetThresholdedError();
  r.passed = r.score <= threshold;

  if (!diffOut.empty()) writeRgb(diff->GetOutput(), diffOut);
  return r;
}

}  // namespace vtp
