#pragma once
// OpenEXR reading and writing: linear R, G, B and the optional error.R, error.G, error.B layer.
#include "pencil/compare/Image.h"

#include <string>

namespace pencil {

LinearImage readExr(const std::string& path);
void writeExrFile(const std::string& path, const LinearImage& image);

} // namespace pencil
