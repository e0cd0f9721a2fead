#pragma once
// GPU textures to CPU images (rows flipped so that row 0 is the top, as files and tests expect).
#include "cpu/Image.h"
#include "gl/Objects.h"

namespace svogi::gl {

cpu::Image8 readRgba8(const gl::Texture& texture);
cpu::ImageF readRgbaFloat(const gl::Texture& texture);

}  // namespace svogi::gl
