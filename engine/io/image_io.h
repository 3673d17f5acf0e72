// Image files: OpenEXR with 32-bit float channels (linear data) and 8-bit PNG (display data).
// Every file stores the top row of the image first. Errors throw std::runtime_error naming the file.
#pragma once

#include "render/renderer.h"

#include <string>
#include <vector>

namespace engine {

// The file's bytes, for an OutputSet (`path` only names it in errors); write* encode and write one file.
std::string encodeExr(const std::string& path, const ImageF& image);
std::string encodePng(const std::string& path, int width, int height, const std::vector<unsigned char>& rgba);
void writeExr(const std::string& path, const ImageF& image);
ImageF readExr(const std::string& path);  // every channel, in the file's (alphabetical) order
void writePng(const std::string& path, int width, int height, const std::vector<unsigned char>& rgba);

// Index of a named channel, or -1.
int channelIndex(const ImageF& image, const std::string& name);

}  // namespace engine
