#pragma once
// Work-group counts for a dispatch, from the shader's local size (a constant of shared/interop.h that the
// shader's layout(local_size_*) names too), so that the two cannot drift apart.
#include <epoxy/gl.h>

#include <cstdint>

namespace svogi::gl {

inline GLuint groupCount(int items, std::uint32_t localSize) {
    return static_cast<GLuint>((static_cast<std::uint32_t>(items) + localSize - 1) / localSize);
}

}  // namespace svogi::gl
