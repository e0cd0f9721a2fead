#pragma once
// Every pass starts by applying a complete RasterState, so no pass depends on state left by another.
#include <epoxy/gl.h>

namespace svogi::gl {

struct RasterState {
    bool depthTest = false;
    bool depthWrite = false;
    GLenum depthFunc = GL_LESS;
    bool cullBackFaces = false;
    bool colorWrite = true;
    bool blendAlpha = false;  // src-alpha / one-minus-src-alpha (only ImGui blends; it sets its own state)
    bool srgbEncode = false;  // encode writes to sRGB attachments (GL_FRAMEBUFFER_SRGB)
    float polygonOffsetFactor = 0.0f;
    float polygonOffsetUnits = 0.0f;
    int viewportWidth = 0, viewportHeight = 0;
};

inline void apply(const RasterState& s) {
    if (s.depthTest)
        glEnable(GL_DEPTH_TEST);
    else
        glDisable(GL_DEPTH_TEST);
    glDepthMask(s.depthWrite ? GL_TRUE : GL_FALSE);
    glDepthFunc(s.depthFunc);
    if (s.cullBackFaces) {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
        glFrontFace(GL_CCW);
    } else {
        glDisable(GL_CULL_FACE);
    }
    const GLboolean c = s.colorWrite ? GL_TRUE : GL_FALSE;
    glColorMask(c, c, c, c);
    if (s.blendAlpha) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    } else {
        glDisable(GL_BLEND);
    }
    if (s.polygonOffsetFactor != 0.0f || s.polygonOffsetUnits != 0.0f) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(s.polygonOffsetFactor, s.polygonOffsetUnits);
    } else {
        glDisable(GL_POLYGON_OFFSET_FILL);
    }
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    if (s.srgbEncode)
        glEnable(GL_FRAMEBUFFER_SRGB);
    else
        glDisable(GL_FRAMEBUFFER_SRGB);
    glViewport(0, 0, s.viewportWidth, s.viewportHeight);
}

}  // namespace svogi::gl
