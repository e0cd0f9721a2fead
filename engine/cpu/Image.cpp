#include "cpu/Image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace svogi::cpu {

namespace {

std::filesystem::path temporaryBeside(const std::filesystem::path& file) {
    const auto dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
    return dir / ("." + file.filename().string() + ".tmp-" + std::to_string(::getpid()));
}

[[noreturn]] void failWrite(const std::filesystem::path& file, const std::string& what, int err) {
    throw std::runtime_error(file.string() + ": cannot write (" + what + ": " + std::strerror(err) + ")");
}

void appendBytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(context);
    out->insert(out->end(), static_cast<unsigned char*>(data), static_cast<unsigned char*>(data) + size);
}

}  // namespace

void checkWritable(const std::filesystem::path& file) {
    std::error_code ec;
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
    if (std::filesystem::is_directory(file, ec)) throw std::runtime_error(file.string() + ": is a directory");
    const auto tmp = temporaryBeside(file);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) failWrite(file, "creating a file in its folder", errno);
    ::close(fd);
    ::unlink(tmp.c_str());
}

void writeFileAtomically(const std::filesystem::path& file, const std::vector<unsigned char>& bytes) {
    std::error_code ec;
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
    const auto tmp = temporaryBeside(file);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) failWrite(file, "create", errno);
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int err = n < 0 ? errno : ENOSPC;
            ::close(fd);
            ::unlink(tmp.c_str());
            failWrite(file, "write", err);
        }
        done += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        failWrite(file, "flush", err);
    }
    if (::rename(tmp.c_str(), file.c_str()) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        failWrite(file, "rename", err);
    }
}

std::vector<unsigned char> encodePng(const Image8& image) {
    std::vector<unsigned char> out;
    if (!stbi_write_png_to_func(appendBytes, &out, image.width, image.height, 4, image.rgba.data(),
                                image.width * 4))
        throw std::runtime_error("cannot encode PNG");
    return out;
}

void writePng(const std::filesystem::path& file, const Image8& image) {
    writeFileAtomically(file, encodePng(image));
}

void writeHdr(const std::filesystem::path& file, const ImageF& image) {
    std::vector<float> rgb(static_cast<size_t>(image.width) * image.height * 3);
    for (size_t i = 0; i < rgb.size() / 3; ++i)
        for (int c = 0; c < 3; ++c) rgb[i * 3 + c] = std::max(0.0f, image.rgba[i * 4 + c]);
    std::vector<unsigned char> out;
    if (!stbi_write_hdr_to_func(appendBytes, &out, image.width, image.height, 3, rgb.data()))
        throw std::runtime_error(file.string() + ": cannot encode Radiance HDR");
    writeFileAtomically(file, out);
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

Image8 toDisplay(const ImageF& image, float exposure) {
    Image8 out{image.width, image.height, std::vector<std::uint8_t>(image.rgba.size())};
    for (size_t i = 0; i < image.rgba.size(); ++i) {
        const float v =
            (i % 4 == 3) ? 1.0f : std::pow(std::clamp(image.rgba[i] * exposure, 0.0f, 1.0f), 1.0f / 2.2f);
        out.rgba[i] = static_cast<std::uint8_t>(std::lround(v * 255.0f));
    }
    return out;
}

Image8 sideBySide(const std::vector<Image8>& images, int scale) {
    Image8 out;
    for (const auto& im : images) {
        out.width += im.width * scale;
        out.height = std::max(out.height, im.height * scale);
    }
    out.rgba.assign(static_cast<size_t>(out.width) * out.height * 4, 0);
    int x0 = 0;
    for (const auto& im : images) {
        for (int y = 0; y < im.height * scale; ++y)
            for (int x = 0; x < im.width * scale; ++x)
                for (int c = 0; c < 4; ++c)
                    out.rgba[(static_cast<size_t>(y) * out.width + x0 + x) * 4 + c] =
                        im.at(x / scale, y / scale)[c];
        x0 += im.width * scale;
    }
    return out;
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
