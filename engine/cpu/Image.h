#pragma once
// CPU images: float RGBA (linear) and 8-bit RGBA, PNG and Radiance HDR files, and image comparison.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace svogi::cpu {

struct ImageF {
    int width = 0, height = 0;
    std::vector<float> rgba;  // row 0 at the top
    float* at(int x, int y) { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
    const float* at(int x, int y) const { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
};

struct Image8 {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // row 0 at the top
    const std::uint8_t* at(int x, int y) const { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
};

// Throw std::runtime_error("<file>: <reason>") on failure.
// Image files are written through a temporary file in the same folder, checked, then renamed into place:
// a failed write (disk full) throws "file: cannot write (...)" and leaves any earlier file as it was.
void writePng(const std::filesystem::path& file, const Image8& image);
void writeHdr(const std::filesystem::path& file, const ImageF& image);
std::vector<unsigned char> encodePng(const Image8& image);
void writeFileAtomically(const std::filesystem::path& file, const std::vector<unsigned char>& bytes);
// Throws unless a file can be created in `file`'s folder (made if missing): checked before long work.
void checkWritable(const std::filesystem::path& file);
Image8 readPng(const std::filesystem::path& file);
ImageF readHdr(const std::filesystem::path& file);

struct ImageDiff {
    double meanAbs = 0.0;       // mean over pixels and RGB of |a - b| / 255
    double maxAbs = 0.0;        // largest channel difference / 255
    double fractionOver = 0.0;  // fraction of pixels whose largest channel difference exceeds the threshold
    Image8 visual;              // |a - b| scaled x4, for people
};
ImageDiff compareImages(const Image8& a, const Image8& b, int threshold);

// For people: linear radiance x exposure, gamma 2.2, 8 bits; images side by side (same height), each scaled
// by an integer factor (nearest).
Image8 toDisplay(const ImageF& image, float exposure);
Image8 sideBySide(const std::vector<Image8>& images, int scale = 1);

// sum |a - ref| / sum ref over all pixels and RGB: the accuracy metric of docs/quality.md.
double relativeMeanAbsoluteError(const ImageF& a, const ImageF& ref);
// Mean of one channel (0..3), or of RGB when channel < 0.
double meanValue(const ImageF& image, int channel = -1);

}  // namespace svogi::cpu
