#include "render_test_support.hpp"
#include <fstream>

#include <cstdlib>
#include <memory>
#include <set>

#include <unistd.h>

#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include "render/headless_display.hpp"

namespace gustwb::render {

Image readPng(const std::filesystem::path& png) {
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(png.c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  Image image;
  int dims[3];
  data->GetDimensions(dims);
  image.width = dims[0];
  image.height = dims[1];
  auto* scalars = data->GetPointData()->GetScalars();
  const int components = scalars->GetNumberOfComponents();
  image.rgb.resize(std::size_t(dims[0]) * std::size_t(dims[1]));
  // VTK's image rows run from the bottom.
  for (int r = 0; r < dims[1]; ++r)
    for (int c = 0; c < dims[0]; ++c) {
      const vtkIdType n = vtkIdType(dims[1] - 1 - r) * dims[0] + c;
      auto& px = image.rgb[std::size_t(r) * std::size_t(dims[0]) + std::size_t(c)];
      for (int k = 0; k < 3; ++k)
        px[std::size_t(k)] =
            static_cast<unsigned char>(scalars->GetComponent(n, components >= 3 ? k : 0));
    }
  return image;
}

bool nearColour(const Image& image, double column, double row, std::array<unsigned char, 3> colour,
                int radius) {
  const int c0 = int(std::lround(column)), r0 = int(std::lround(row));
  for (int r = r0 - radius; r <= r0 + radius; ++r)
    for (int c = c0 - radius; c <= c0 + radius; ++c) {
      if (r < 0 || c < 0 || r >= image.height || c >= image.width) continue;
      const auto px = image.at(c, r);
      bool close = true;
      for (std::size_t k = 0; k < 3; ++k)
        close = close && std::abs(int(px[k]) - int(colour[k])) <= 40;
      if (close) return true;
    }
  return false;
}

std::size_t distinctColours(const Image& image, int c0, int r0, int c1, int r1) {
  std::set<std::array<unsigned char, 3>> seen;
  for (int r = std::max(0, r0); r < std::min(image.height, r1); ++r)
    for (int c = std::max(0, c0); c < std::min(image.width, c1); ++c) seen.insert(image.at(c, r));
  return seen.size();
}

std::string fileBytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::filesystem::path scratchFolder(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("gustwb_render_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// One display for the whole test program, as gustwb has one for a run; no DISPLAY in CI.
class DisplayEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    display_ = std::make_unique<HeadlessDisplay>();
    if (!display_->available()) FAIL() << display_->reason();
  }
  void TearDown() override { display_.reset(); }

 private:
  std::unique_ptr<HeadlessDisplay> display_;
};

const auto* const kDisplay = ::testing::AddGlobalTestEnvironment(new DisplayEnvironment);

}  // namespace gustwb::render
