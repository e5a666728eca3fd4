#include "pencil/compare/ComparisonReport.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace pencil {

namespace {

std::string number(double v, const char* format = "%.6g") {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

// JSON has no infinity or NaN; null says "not a number" to every reader.
std::string jsonNumber(double v) { return std::isfinite(v) ? number(v, "%.9g") : "null"; }

std::string jsonString(const std::string& s) {
    std::string out = "\"";
    for (unsigned char c : s) {
        if (c == '"' || c == '\\') out += {'\\', char(c)};
        else if (c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
        } else out += char(c);
    }
    return out + "\"";
}

template <class T>
std::string jsonTriple(const T& v) {
    // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on a literal + std::string chain.
    std::string s("[");
    for (int c = 0; c < 3; ++c) {
        s += jsonNumber(v[c]);
        s += c < 2 ? ", " : "]";
    }
    return s;
}

template <class T>
std::string triple(const T& v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%-10.6g %-10.6g %-10.6g", double(v[0]), double(v[1]), double(v[2]));
    return buf;
}

std::string allowanceDescription(const ComparisonResult& r, const ComparisonOptions& o, const ComparisonNames& n) {
    std::string allowed = r.usedErrorChannels ? "the error channels of " + n.ours : "tolerance " + number(o.tolerance);
    std::string floor = o.floor ? "floor " + number(*o.floor)
                                : "floor of 4 quanta of the reference" +
                                      (n.refEncoding.empty() ? std::string() : " (" + n.refEncoding + ")");
    return allowed + " + " + floor;
}

} // namespace

std::string encodingName(const LinearImage& image) {
    if (image.floatingPoint) return image.bits == 16 ? "half float" : "float";
    return std::to_string(image.bits) + "-bit " + (image.srgb ? "sRGB" : "linear");
}

std::string comparisonTable(const ComparisonResult& r, const ComparisonOptions& o, const ComparisonNames& n) {
    std::ostringstream s;
    s << "pencil compare: " << n.ours << " vs " << n.ref << " (" << r.width << "x" << r.height << ")\n";
    s << "  pixels      " << r.pixels << "\n";
    s << "  max diff    " << number(r.maxDiff) << "\n";
    s << "  mean diff   " << number(r.meanDiff) << "\n";
    s << "  p99.9 diff  " << number(r.p999Diff) << "\n";
    if (r.boundedChannels)
        s << "  diff/bound  median " << number(r.boundRatioMedian) << ", p99 " << number(r.boundRatioP99) << ", max "
          << number(r.boundRatioMax) << " over " << r.boundedChannels << " channels with a predicted bound\n";
    s << "  PSNR        " << (std::isinf(r.psnr) && r.psnr > 0 ? std::string("inf (identical)") : number(r.psnr, "%.2f") + " dB")
      << "\n";
    s << "  within      " << number(100.0 * r.shareWithin(), "%.3f") << " % (" << (r.pixels - r.pixelsWithin) << " of "
      << r.pixels << " pixels outside the allowance)\n";
    s << "  allowance   " << allowanceDescription(r, o, n) << "\n";
    if (!r.worst.empty()) {
        s << "worst " << r.worst.size() << " pixels (excess = largest |diff| - allowance of its channels; > 0 fails):\n";
        char head[200];
        std::snprintf(head, sizeof head, "  %5s %5s  %-32s %-32s %-32s %s\n", "x", "y", "ours r g b", "ref r g b",
                      "allowance r g b", "excess");
        s << head;
        for (const auto& p : r.worst) {
            char line[64];
            std::snprintf(line, sizeof line, "  %5d %5d  ", p.x, p.y);
            s << line << triple(p.ours) << "  " << triple(p.ref) << "  " << triple(p.allowance) << "  "
              << number(p.excess) << (p.excess > 0 || std::isnan(p.excess) ? "  FAIL" : "") << "\n";
        }
    }
    s << (r.passed() ? "PASS" : "FAIL") << ": " << (r.passed() ? "every pixel is within the allowance" : "some pixels differ by more than the allowance")
      << "\n";
    return s.str();
}

std::string comparisonJson(const ComparisonResult& r, const ComparisonOptions& o, const ComparisonNames& n) {
    std::ostringstream s;
    bool identical = std::isinf(r.psnr) && r.psnr > 0;
    s << "{\n";
    s << "  \"ours\": " << jsonString(n.ours) << ",\n";
    s << "  \"reference\": " << jsonString(n.ref) << ",\n";
    s << "  \"reference_encoding\": " << jsonString(n.refEncoding) << ",\n";
    s << "  \"width\": " << r.width << ",\n  \"height\": " << r.height << ",\n";
    s << "  \"pixels\": " << r.pixels << ",\n";
    s << "  \"max_diff\": " << jsonNumber(r.maxDiff) << ",\n";
    s << "  \"mean_diff\": " << jsonNumber(r.meanDiff) << ",\n";
    s << "  \"p999_diff\": " << jsonNumber(r.p999Diff) << ",\n";
    s << "  \"bound_ratio\": {\"channels\": " << r.boundedChannels << ", \"median\": " << jsonNumber(r.boundRatioMedian)
      << ", \"p99\": " << jsonNumber(r.boundRatioP99) << ", \"max\": " << jsonNumber(r.boundRatioMax) << "},\n";
    s << "  \"psnr\": " << jsonNumber(r.psnr) << ",\n";
    s << "  \"identical\": " << (identical ? "true" : "false") << ",\n";
    s << "  \"pixels_within\": " << r.pixelsWithin << ",\n";
    s << "  \"share_within\": " << jsonNumber(r.shareWithin()) << ",\n";
    s << "  \"passed\": " << (r.passed() ? "true" : "false") << ",\n";
    s << "  \"allowance\": {\"error_channels\": " << (r.usedErrorChannels ? "true" : "false")
      << ", \"tolerance\": " << jsonNumber(o.tolerance) << ", \"floor\": " << (o.floor ? jsonNumber(*o.floor) : "\"4 quanta\"")
      << ", \"description\": " << jsonString(allowanceDescription(r, o, n)) << "},\n";
    s << "  \"worst\": [";
    for (std::size_t i = 0; i < r.worst.size(); ++i) {
        const auto& p = r.worst[i];
        s << (i ? ",\n" : "\n") << "    {\"x\": " << p.x << ", \"y\": " << p.y << ", \"ours\": " << jsonTriple(p.ours)
          << ", \"ref\": " << jsonTriple(p.ref) << ", \"allowance\": " << jsonTriple(p.allowance)
          << ", \"excess\": " << jsonNumber(p.excess) << "}";
    }
    s << (r.worst.empty() ? "]\n" : "\n  ]\n") << "}\n";
    return s.str();
}

} // namespace pencil
