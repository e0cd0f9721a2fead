#include "cpu/Image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace svogi::cpu {

void writePng(const std::filesystem::path& file, const Image8& image) {
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
    if (!stbi_write_png(file.string().c_str(), image.width, image.height, 4, image.rgba.data(),
                        image.width * 4))
        throw std::runtime_error(file.string() + ": cannot write PNG");
}

void writeHdr(const std::filesystem::path& file, const ImageF& image) {
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
    std::vector<float> rgb(static_cast<size_t>(image.width) * image.height * 3);
    for (size_t i = 0; i < rgb.size() / 3; ++i)
        for (int c = 0; c < 3; ++c) rgb[i * 3 + c] = std::max(0.0f, image.rgba[i * 4 + c]);
    if (!stbi_write_hdr(file.string().c_str(), image.width, image.height, 3, rgb.data()))
        throw std::runtime_error(file.string() + ": cannot write Radiance HDR");
}

Image8 readPng(const std::filesystem::path& file) {
    int w = 0, h = 0, n = 0;
    unsigned char* p = stbi_load(file.string().c_str(), &w, &h, &n, 4);
    if (!p) throw std::runtime_error(file.string() + ": cannot read image (" + stbi_failure_reason() + ")");
    Image8 img{w, h, std::vector<std::uint8_t>(p, p + static_cast<size_t>(w) * h * 4)};
    stbi_image_free(p);
    return img;
}

ImageF readHdr(const std::filesystem::path& file) {
    int w = 0, h = 0, n = 0;
    float* p = stbi_loadf(file.string().c_str(), &w, &h, &n, 4);
    if (!p) throw std::runtime_error(file.string() + ": cannot read image (" + stbi_failure_reason() + ")");
    ImageF img{w, h, std::vector<float>(p, p + static_cast<size_t>(w) * h * 4)};
    stbi_image_free(p);
    return img;
}

ImageDiff compareImages(const Image8& a, const Image8& b, int threshold) {
    if (a.width != b.width || a.height != b.height) throw std::runtime_error("images differ in size");
    ImageDiff d;
    d.visual = Image8{a.width, a.height, std::vector<std::uint8_t>(a.rgba.size())};
    double sum = 0.0;
    size_t over = 0;
    const size_t pixels = static_cast<size_t>(a.width) * a.height;
    for (size_t i = 0; i < pixels; ++i) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) {
            const int diff = std::abs(int(a.rgba[i * 4 + c]) - int(b.rgba[i * 4 + c]));
            worst = std::max(worst, diff);
            sum += diff;
            d.visual.rgba[i * 4 + c] = static_cast<std::uint8_t>(std::min(255, diff * 4));
        }
        d.visual.rgba[i * 4 + 3] = 255;
        d.maxAbs = std::max(d.maxAbs, worst / 255.0);
        if (worst > threshold) ++over;
    }
    d.meanAbs = pixels ? sum / (pixels * 3.0 * 255.0) : 0.0;
    d.fractionOver = pixels ? static_cast<double>(over) / pixels : 0.0;
    return d;
}

double relativeMeanAbsoluteError(const ImageF& a, const ImageF& ref) {
    if (a.rgba.size() != ref.rgba.size()) throw std::runtime_error("images differ in size");
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < ref.rgba.size(); ++i) {
        if (i % 4 == 3) continue;
        num += std::abs(a.rgba[i] - ref.rgba[i]);
        den += ref.rgba[i];
    }
    return den > 0.0 ? num / den : 0.0;
}

double meanValue(const ImageF& image, int channel) {
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < image.rgba.size(); ++i) {
        const int c = static_cast<int>(i % 4);
        if (channel < 0 ? c == 3 : c != channel) continue;
        sum += image.rgba[i];
        ++n;
    }
    return n ? sum / static_cast<double>(n) : 0.0;
}

}  // namespace svogi::cpu
