#include "PngFile.h"

#include "pencil/compare/AtomicFile.h"
#include "pencil/compare/ColourEncoding.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include <isa-l/igzip_lib.h>
#include <png.h>
#include <tbb/parallel_for.h>

namespace pencil {

namespace {

// libpng reports errors by longjmp. Everything it touches lives in these caller-owned structs,
// and the functions holding the setjmp have no C++ objects of their own, so the jump skips no
// destructors; the error text is copied into a plain buffer for the same reason.
struct PngSession {
    png_structp png = nullptr;
    png_infop info = nullptr;
    std::FILE* file = nullptr;
    char error[256] = "";
};

void onPngError(png_structp png, png_const_charp message) {
    auto* s = static_cast<PngSession*>(png_get_error_ptr(png));
    std::snprintf(s->error, sizeof s->error, "%s", message ? message : "unknown libpng error");
    png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp) {
    // Inconsistent gAMA/sRGB pairs and the like are common and harmless; the chunks decide.
}

// libpng's own reader says only "Read Error" at the end of a truncated file.
void readFromFile(png_structp png, png_bytep data, png_size_t length) {
    auto* s = static_cast<PngSession*>(png_get_io_ptr(png));
    if (std::fread(data, 1, length, s->file) != length)
        png_error(png, std::ferror(s->file) ? "read error" : "the file ends early (truncated?)");
}

// How a file's samples map to linear light.
enum class Transfer { Srgb, Linear, Power };

struct PngRead {
    png_uint_32 width = 0, height = 0;
    int bitDepth = 0;
    bool hasSrgb = false, hasGamma = false;
    png_fixed_point gamma = 0; // the gAMA chunk, times 100000
    std::vector<unsigned char> data;
    std::vector<png_bytep> rows;
};

// The largest image we accept: a guard against files whose header asks for absurd allocations.
constexpr png_uint_32 kMaxSide = 1u << 16;
constexpr std::size_t kMaxPixels = std::size_t(1) << 28;

bool readStages(PngSession& s, PngRead& r) {
    if (setjmp(png_jmpbuf(s.png))) return false;
    png_set_read_fn(s.png, &s, readFromFile);
    png_set_user_limits(s.png, kMaxSide, kMaxSide);
    png_read_info(s.png, s.info);
    r.width = png_get_image_width(s.png, s.info);
    r.height = png_get_image_height(s.png, s.info);
    int colour = png_get_color_type(s.png, s.info);
    int depth = png_get_bit_depth(s.png, s.info);
    int intent = 0;
    r.hasSrgb = png_get_sRGB(s.png, s.info, &intent) != 0;
    r.hasGamma = png_get_gAMA_fixed(s.png, s.info, &r.gamma) != 0;
    if (static_cast<std::size_t>(r.width) * r.height > kMaxPixels) png_error(s.png, "image too large");

    // Everything becomes 8- or 16-bit RGB; transparency is not part of the comparison.
    if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(s.png);
    if (colour == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(s.png);
    if (colour == PNG_COLOR_TYPE_GRAY || colour == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(s.png);
    png_set_strip_alpha(s.png);
    png_set_interlace_handling(s.png);
    png_read_update_info(s.png, s.info);
    r.bitDepth = png_get_bit_depth(s.png, s.info);
    std::size_t rowBytes = png_get_rowbytes(s.png, s.info);
    if (png_get_channels(s.png, s.info) != 3 || (r.bitDepth != 8 && r.bitDepth != 16) ||
        rowBytes != std::size_t(r.width) * 3 * (r.bitDepth / 8))
        png_error(s.png, "unsupported PNG layout");

    r.data.resize(rowBytes * r.height);
    r.rows.resize(r.height);
    for (png_uint_32 y = 0; y < r.height; ++y) r.rows[y] = r.data.data() + y * rowBytes;
    png_read_image(s.png, r.rows.data());
    png_read_end(s.png, nullptr);
    return true;
}

Transfer transferOf(const PngRead& r) {
    if (r.hasSrgb || !r.hasGamma) return Transfer::Srgb; // no chunk: the web's (and POV-Ray's) default
    // POV-Ray writes 45455; other writers round 1/2.2 to 45454 or carry a slightly different value.
    if (std::abs(r.gamma - 45455) <= 500) return Transfer::Srgb;
    if (std::abs(r.gamma - 100000) <= 1000) return Transfer::Linear;
    return Transfer::Power;
}

} // namespace

LinearImage readPng(const std::string& path) {
    PngSession s;
    s.file = std::fopen(path.c_str(), "rb");
    if (!s.file) throw ImageError("cannot open '" + path + "': " + std::strerror(errno));
    s.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &s, onPngError, onPngWarning);
    if (s.png) s.info = png_create_info_struct(s.png);
    PngRead r;
    bool ok = s.png && s.info && readStages(s, r);
    png_destroy_read_struct(s.png ? &s.png : nullptr, s.info ? &s.info : nullptr, nullptr);
    std::fclose(s.file);
    if (!ok) throw ImageError("cannot read the PNG '" + path + "': " + (s.error[0] ? s.error : "out of memory"));

    LinearImage image;
    image.width = static_cast<int>(r.width);
    image.height = static_cast<int>(r.height);
    image.bits = r.bitDepth;
    Transfer transfer = transferOf(r);
    image.srgb = transfer == Transfer::Srgb;

    // One decode per code value, in float as the encoder works, so that writing the image back
    // reproduces every sample.
    unsigned maxValue = r.bitDepth == 16 ? 65535u : 255u;
    std::vector<float> table(maxValue + 1);
    float exponent = transfer == Transfer::Power ? 100000.0f / static_cast<float>(r.gamma) : 1.0f;
    for (unsigned q = 0; q <= maxValue; ++q) {
        float v = static_cast<float>(q) / static_cast<float>(maxValue);
        table[q] = transfer == Transfer::Srgb ? srgbDecode(v) : transfer == Transfer::Linear ? v : std::pow(v, exponent);
    }
    std::size_t n = std::size_t(3) * r.width * r.height;
    image.rgb.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        unsigned q = r.bitDepth == 16 ? (unsigned(r.data[2 * i]) << 8) | r.data[2 * i + 1] : r.data[i];
        image.rgb[i] = table[q];
    }
    return image;
}

namespace {

struct PngWrite {
    png_uint_32 width = 0, height = 0;
    int bits = 8;
    bool linear = false;
    std::vector<unsigned char> idat; // the zlib stream of the filtered rows
};

bool writeStages(PngSession& s, PngWrite& w) {
    if (setjmp(png_jmpbuf(s.png))) return false;
    png_init_io(s.png, s.file);
    png_set_IHDR(s.png, s.info, w.width, w.height, w.bits, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    // POV-Ray's chunks: gAMA 1/2.2 plus sRGB (perceptual intent) for its sRGB output, gAMA 1.0 alone
    // for File_Gamma=1.0; sBIT states the full depth.
    png_set_gAMA_fixed(s.png, s.info, w.linear ? 100000 : 45455);
    if (!w.linear) png_set_sRGB(s.png, s.info, PNG_sRGB_INTENT_PERCEPTUAL);
    png_color_8 sig{};
    sig.red = sig.green = sig.blue = static_cast<png_byte>(w.bits);
    png_set_sBIT(s.png, s.info, &sig);
    png_write_info(s.png, s.info);
    // The image data compressed beforehand (compressRows), written as chunks of their own.
    static const png_byte idat[5] = "IDAT", iend[5] = "IEND";
    png_write_chunk(s.png, idat, w.idat.data(), w.idat.size());
    png_write_chunk(s.png, iend, nullptr, 0);
    return true;
}

// The PNG image data of `rows` rows of `rowBytes` bytes: each row with the Up filter, as one
// zlib stream of raw deflate bands compressed in parallel by ISA-L's one-shot deflate at level 1
// (pigz's construction: each band but the last ends byte-aligned on a full flush, so the bands
// concatenate into one valid stream; no match reaches back into the band before, for files
// about 0.1 % larger), between a zlib header and the Adler-32 of the whole. zlib's level 1 was
// most of the writing time even on two threads in bands (1280x960, 16 bits: 120 ms of deflate
// on one thread against ISA-L's 15 ms, files within 1 % of each other's size); level 1 with
// the Up filter had already cut zlib's time to a third of its default (level 6, the filter
// chosen per row) for files 8-12 % larger.
std::vector<unsigned char> compressRows(const unsigned char* data, std::size_t rows, std::size_t rowBytes) {
    const std::size_t lineBytes = rowBytes + 1;
    std::vector<unsigned char> filtered(rows * lineBytes);
    // Bands of at least 1 MiB (a deflate call's fixed costs stay small), at most 64.
    const std::size_t bandRows =
        std::max<std::size_t>((rows + 63) / 64, (std::size_t(1) << 20) / lineBytes + 1);
    const std::size_t bands = (rows + bandRows - 1) / bandRows;
    if (bandRows * lineBytes > UINT32_MAX / 2)
        throw ImageError("the image is too large for its PNG image data");
    std::vector<std::vector<unsigned char>> out(bands);
    std::vector<char> failed(bands, 0);
    tbb::parallel_for(std::size_t(0), bands, [&](std::size_t band) {
        const std::size_t y0 = band * bandRows, y1 = std::min(rows, y0 + bandRows);
        for (std::size_t y = y0; y < y1; ++y) {
            unsigned char* f = filtered.data() + y * lineBytes;
            const unsigned char* row = data + y * rowBytes;
            f[0] = 2; // Up: each byte less the byte above (zero above the first row)
            if (y == 0) std::memcpy(f + 1, row, rowBytes);
            else
                for (std::size_t i = 0; i < rowBytes; ++i) f[1 + i] = static_cast<unsigned char>(row[i] - row[i - rowBytes]);
        }
        const std::size_t size = (y1 - y0) * lineBytes;
        std::vector<unsigned char> levelBuffer(ISAL_DEF_LVL1_DEFAULT);
        // Stored blocks bound the output: the input plus a few bytes per 64 KiB.
        out[band].resize(size + size / 16 + 1024);
        isal_zstream z;
        isal_deflate_stateless_init(&z);
        z.level = 1;
        z.level_buf = levelBuffer.data();
        z.level_buf_size = static_cast<std::uint32_t>(levelBuffer.size());
        z.gzip_flag = IGZIP_DEFLATE;
        z.end_of_stream = band + 1 == bands ? 1 : 0;
        z.flush = FULL_FLUSH;
        z.next_in = filtered.data() + y0 * lineBytes;
        z.avail_in = static_cast<std::uint32_t>(size);
        z.next_out = out[band].data();
        z.avail_out = static_cast<std::uint32_t>(out[band].size());
        if (isal_deflate_stateless(&z) != COMP_OK || z.avail_in != 0) failed[band] = 1;
        out[band].resize(z.total_out);
    });
    if (std::find(failed.begin(), failed.end(), 1) != failed.end())
        throw ImageError("cannot compress the PNG image data");
    std::vector<unsigned char> stream = {0x78, 0x01}; // deflate, 32 KiB window, fastest; check bits
    for (const auto& o : out) stream.insert(stream.end(), o.begin(), o.end());
    const std::uint32_t adler = isal_adler32(1, filtered.data(), filtered.size());
    for (int shift = 24; shift >= 0; shift -= 8) stream.push_back(static_cast<unsigned char>(adler >> shift));
    return stream;
}

} // namespace

void writePngFile(const std::string& path, const LinearImage& image, int bits, bool linear) {
    if (bits != 8 && bits != 16) throw ImageError("PNG bits must be 8 or 16, not " + std::to_string(bits));
    if (image.width <= 0 || image.height <= 0 || image.rgb.size() != std::size_t(3) * image.width * image.height)
        throw ImageError("cannot write '" + path + "': the image has no pixels or an inconsistent size");

    // POV-Ray's encoding, per channel in float: sRGB-encode unless linear, then quantise.
    unsigned maxValue = bits == 16 ? 65535u : 255u;
    std::size_t bytesPerSample = bits / 8, n = image.rgb.size();
    std::vector<unsigned char> data(n * bytesPerSample);
    // Rows are encoded in parallel, sRGB through the quantiser's table.
    const SrgbQuantiser* srgb = linear ? nullptr : &SrgbQuantiser::forMax(maxValue);
    std::size_t rowSamples = std::size_t(3) * image.width;
    // In runs of 64 samples quantised into a local array, then stored: a byte store may alias
    // anything, so stores among the quantiser's steps made it reload its tables at each sample.
    tbb::parallel_for(tbb::blocked_range<int>(0, image.height), [&](const tbb::blocked_range<int>& rows) {
        constexpr std::size_t kRun = 64;
        unsigned q[kRun];
        const std::size_t end = rows.end() * rowSamples;
        for (std::size_t i = rows.begin() * rowSamples; i < end; i += kRun) {
            const std::size_t m = std::min(kRun, end - i);
            for (std::size_t j = 0; j < m; ++j) {
                float v = image.rgb[i + j];
                if (std::isnan(v)) v = 0.0f; // clip() leaves NaN undefined; black is the safe reading
                q[j] = srgb ? (*srgb)(v) : quantise(v, maxValue);
            }
            if (bits == 16) {
                unsigned char* out = data.data() + 2 * i;
                for (std::size_t j = 0; j < m; ++j) {
                    out[2 * j] = static_cast<unsigned char>(q[j] >> 8);
                    out[2 * j + 1] = static_cast<unsigned char>(q[j] & 0xff);
                }
            } else {
                for (std::size_t j = 0; j < m; ++j) data[i + j] = static_cast<unsigned char>(q[j]);
            }
        }
    });
    PngWrite w;
    w.width = static_cast<png_uint_32>(image.width);
    w.height = static_cast<png_uint_32>(image.height);
    w.bits = bits;
    w.linear = linear;
    w.idat = compressRows(data.data(), static_cast<std::size_t>(image.height), std::size_t(image.width) * 3 * bytesPerSample);

    writeFileAtomically(path, [&](const std::string& tmp) {
        PngSession s;
        s.file = std::fopen(tmp.c_str(), "wb");
        if (!s.file) throw ImageError("cannot write '" + path + "': " + std::strerror(errno));
        s.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &s, onPngError, onPngWarning);
        if (s.png) s.info = png_create_info_struct(s.png);
        bool ok = s.png && s.info && writeStages(s, w);
        png_destroy_write_struct(s.png ? &s.png : nullptr, s.info ? &s.info : nullptr);
        bool closed = std::fclose(s.file) == 0;
        if (!ok) throw ImageError("cannot write the PNG '" + path + "': " + (s.error[0] ? s.error : "out of memory"));
        if (!closed) throw ImageError("cannot write '" + path + "' (disk full?)");
    });
}

} // namespace pencil
