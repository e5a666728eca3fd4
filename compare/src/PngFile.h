#pragma once
// PNG reading and writing with POV-Ray 3.7's encodings (see ImageIO.h for the rules).
#include "pencil/compare/Image.h"

#include <string>

namespace pencil {

LinearImage readPng(const std::string& path);
void writePngFile(const std::string& path, const LinearImage& image, int bits, bool linear);

} // namespace pencil
