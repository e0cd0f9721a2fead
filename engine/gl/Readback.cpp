#include "gl/Readback.h"

#include <algorithm>

namespace svogi::gl {

namespace {
template <class T>
void flipRows(std::vector<T>& px, int width, int height) {
    const size_t row = static_cast<size_t>(width) * 4;
    for (int y = 0; y < height / 2; ++y)
        std::swap_ranges(px.begin() + static_cast<std::ptrdiff_t>(y * row),
                         px.begin() + static_cast<std::ptrdiff_t>((y + 1) * row),
                         px.begin() + static_cast<std::ptrdiff_t>((height - 1 - y) * row));
}
}  // namespace

cpu::Image8 readRgba8(const gl::Texture& t) {
    cpu::Image8 img{t.desc().width, t.desc().height, {}};
    img.rgba.resize(static_cast<size_t>(img.width) * img.height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(t.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(img.rgba.size()),
                      img.rgba.data());
    flipRows(img.rgba, img.width, img.height);
    return img;
}

cpu::ImageF readRgbaFloat(const gl::Texture& t) {
    cpu::ImageF img{t.desc().width, t.desc().height, {}};
    img.rgba.resize(static_cast<size_t>(img.width) * img.height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTextureImage(t.id(), 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(img.rgba.size() * sizeof(float)),
                      img.rgba.data());
    flipRows(img.rgba, img.width, img.height);
    return img;
}

}  // namespace svogi::gl
