// Reading back the images the renderer made, for tests: pixels, colours, and a display.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace gustwb::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::array<unsigned char, 3>> rgb;  // row 0 at the top
  std::array<unsigned char, 3> at(int column, int row) const {
    return rgb[std::size_t(row) * std::size_t(width) + std::size_t(column)];
  }
};

Image readPng(const std::filesystem::path& png);
// A pixel within `radius` of (column, row) within 40 of the colour in every channel.
bool nearColour(const Image& image, double column, double row, std::array<unsigned char, 3> colour,
                int radius);
// The number of distinct colours inside a rectangle of the image.
std::size_t distinctColours(const Image& image, int c0, int r0, int c1, int r1);
// A file's bytes (a PNG compared byte for byte).
std::string fileBytes(const std::filesystem::path& file);
// An empty folder for a test's files.
std::filesystem::path scratchFolder(const std::string& name);

}  // namespace gustwb::render
