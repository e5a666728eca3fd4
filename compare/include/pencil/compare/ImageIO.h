#pragma once
// Reading and writing the image files POV-Ray writes (PNG, OpenEXR), with its encodings exactly,
// so that an image read and written back is bit-identical to POV-Ray's.
#include "pencil/compare/Image.h"

#include <string>

namespace pencil {

// Reads a PNG (8 or 16 bit; grey, grey+alpha, RGB, RGBA, palette; alpha is ignored) or an
// OpenEXR file (half or float R, G, B and, if present, error.R, error.G, error.B), chosen by the
// file's signature. PNG samples are decoded to linear by their chunks: sRGB or gAMA near 1/2.2
// -> sRGB, gAMA 1.0 -> as is, another gAMA -> that power law, none -> sRGB.
// Throws ImageError when the file cannot be read.
LinearImage readImage(const std::string& path);

// Writes a PNG as POV-Ray 3.7 does: per channel in float, sRGB-encoded unless `linear`, then
// floor(clip(v, 0, 1) * max + 0.5); gAMA 1/2.2 and an sRGB chunk for sRGB data, gAMA 1.0 and no
// sRGB chunk for linear data. `bits` is 8 or 16. The error channels are not stored.
void writePng(const std::string& path, const LinearImage& image, int bits, bool linear);

// Writes an OpenEXR file with 32-bit float channels R, G, B, and error.R, error.G, error.B when
// the image has error bounds.
void writeExr(const std::string& path, const LinearImage& image);

} // namespace pencil
