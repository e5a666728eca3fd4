#include "ExrFile.h"

#include "pencil/compare/AtomicFile.h"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfThreading.h>
#include <tbb/global_control.h>

namespace pencil {

namespace {

// The names of the colour channels and of the renderer's error bound (an EXR layer "error").
const char* const kColour[3] = {"R", "G", "B"};
const char* const kError[3] = {"error.R", "error.G", "error.B"};

// OpenEXR compresses a file's blocks in its global thread pool, which has no threads unless
// asked for (then each block is compressed in turn on the writing thread): one per core, made
// once; a file is written with as many as the caller's TBB parallelism allows (--threads).
int writerThreads() {
    static std::once_flag made;
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    std::call_once(made, [&] { Imf::setGlobalThreadCount(cores); });
    const std::size_t allowed =
        tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
    return static_cast<int>(std::clamp<std::size_t>(allowed, 1, static_cast<std::size_t>(cores)));
}

constexpr long kMaxSide = 1L << 16;
constexpr long kMaxPixels = 1L << 28;

} // namespace

LinearImage readExr(const std::string& path) {
    try {
        Imf::InputFile file(path.c_str());
        const Imf::Header& header = file.header();
        Imath::Box2i window = header.dataWindow();
        long width = long(window.max.x) - window.min.x + 1, height = long(window.max.y) - window.min.y + 1;
        if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide || width * height > kMaxPixels)
            throw ImageError("cannot read the OpenEXR '" + path + "': unsupported size " + std::to_string(width) + "x" +
                             std::to_string(height));
        const Imf::ChannelList& channels = header.channels();
        // A luminance-only file (Y) is grey: the same value in all three channels.
        bool grey = !channels.findChannel("R") && !channels.findChannel("G") && !channels.findChannel("B") &&
                    channels.findChannel("Y");
        bool hasError = channels.findChannel(kError[0]) && channels.findChannel(kError[1]) && channels.findChannel(kError[2]);
        if (!grey) {
            for (const char* name : kColour)
                if (!channels.findChannel(name))
                    throw ImageError("cannot read the OpenEXR '" + path + "': it has no channel " + name);
        }
        LinearImage image;
        image.width = static_cast<int>(width);
        image.height = static_cast<int>(height);
        image.srgb = false;
        image.floatingPoint = true;
        const Imf::Channel* first = channels.findChannel(grey ? "Y" : "R");
        image.bits = first->type == Imf::HALF ? 16 : 32;
        std::size_t n = std::size_t(3) * width * height;
        image.rgb.resize(n);
        if (hasError) image.error.resize(n);

        // OpenEXR converts half to float on the way in; each channel lands interleaved in place.
        // A grey file's one channel fills the red slot and is copied to the others afterwards.
        Imf::FrameBuffer frame;
        const std::size_t xStride = 3 * sizeof(float), yStride = xStride * width;
        for (int c = 0; c < 3; ++c) {
            if (!grey || c == 0)
                frame.insert(grey ? "Y" : kColour[c],
                             Imf::Slice::Make(Imf::FLOAT, image.rgb.data() + c, window, xStride, yStride));
            if (hasError)
                frame.insert(kError[c], Imf::Slice::Make(Imf::FLOAT, image.error.data() + c, window, xStride, yStride));
        }
        file.setFrameBuffer(frame);
        file.readPixels(window.min.y, window.max.y);
        if (grey)
            for (std::size_t i = 0; i < n; i += 3) image.rgb[i + 1] = image.rgb[i + 2] = image.rgb[i];
        return image;
    } catch (const ImageError&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw;
    } catch (const std::exception& e) {
        throw ImageError("cannot read the OpenEXR '" + path + "': " + e.what());
    }
}

void writeExrFile(const std::string& path, const LinearImage& image) {
    std::size_t n = std::size_t(3) * image.width * image.height;
    if (image.width <= 0 || image.height <= 0 || image.rgb.size() != n || (!image.error.empty() && image.error.size() != n))
        throw ImageError("cannot write '" + path + "': the image has no pixels or an inconsistent size");
    bool hasError = !image.error.empty();
    writeFileAtomically(path, [&](const std::string& tmp) {
        try {
            Imf::Header header(image.width, image.height);
            // ZIP (OpenEXR's default, lossless) at zlib's level 1 rather than its default:
            // 1280x960 with the error channels on two threads in 0.25 s instead of 0.30 s
            // (0.55 s on one), for a file 3.6 % larger.
            header.compression() = Imf::ZIP_COMPRESSION;
            header.zipCompressionLevel() = 1;
            for (int c = 0; c < 3; ++c) {
                header.channels().insert(kColour[c], Imf::Channel(Imf::FLOAT));
                if (hasError) header.channels().insert(kError[c], Imf::Channel(Imf::FLOAT));
            }
            Imf::FrameBuffer frame;
            const std::size_t xStride = 3 * sizeof(float), yStride = xStride * image.width;
            // OpenEXR only reads through these pointers when writing.
            auto* rgb = const_cast<float*>(image.rgb.data());
            auto* error = const_cast<float*>(image.error.data());
            for (int c = 0; c < 3; ++c) {
                frame.insert(kColour[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(rgb + c), xStride, yStride));
                if (hasError)
                    frame.insert(kError[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(error + c), xStride, yStride));
            }
            Imf::OutputFile file(tmp.c_str(), header, writerThreads());
            file.setFrameBuffer(frame);
            file.writePixels(image.height);
        } catch (const std::bad_alloc&) {
            throw;
        } catch (const std::exception& e) {
            throw ImageError("cannot write the OpenEXR '" + path + "': " + e.what());
        }
    });
}

} // namespace pencil
