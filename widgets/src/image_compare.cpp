#include "vtp/widgets/image_compare.h"

#include <vtkImageData.h>
#include <vtkImageDifference.h>
#include <vtkImageExtractComponents.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkSmartPointer.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace vtp {
namespace {

// Reads an 8-bit PNG as RGB; throws naming the file.
vtkSmartPointer<vtkImageData> readRgb(const std::string& path, const char* role) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw std::runtime_error(std::string(role) + " image not found: " + path);
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str()))
    throw std::runtime_error(std::string(role) + " image is not a readable PNG: " + path);
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* img = reader->GetOutput();
  const int comps = img ? img->GetNumberOfScalarComponents() : 0;
  int dims[3] = {0, 0, 0};
  if (img) img->GetDimensions(dims);
  if (reader->GetErrorCode() != 0 || comps < 1 || dims[0] <= 0 || dims[1] <= 0)
    throw std::runtime_error(std::string(role) + " image cannot be decoded: " + path);
  vtkNew<vtkImageExtractComponents> rgb;
  rgb->SetInputData(img);
  if (comps >= 3)
    rgb->SetComponents(0, 1, 2);
  else
    rgb->SetComponents(0, 0, 0);  // grey (with or without alpha) as RGB
  rgb->Update();
  vtkSmartPointer<vtkImageData> out = rgb->GetOutput();
  return out;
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

  if (!diffOut.empty()) {
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(diffOut.c_str());
    writer->SetInputConnection(diff->GetOutputPort());
    writer->Write();
    if (writer->GetErrorCode() != 0)
      throw std::runtime_error("cannot write the difference image " + diffOut);
  }
  return r;
}

}  // namespace vtp
