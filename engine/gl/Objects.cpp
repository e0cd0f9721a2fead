#include "gl/Objects.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace svogi::gl {

void setLabel(GLenum identifier, GLuint name, std::string_view label) {
    if (!label.empty()) glObjectLabel(identifier, name, static_cast<GLsizei>(label.size()), label.data());
}

Buffer::Buffer(std::size_t bytes, const void* data, GLbitfield flags, std::string_view label) : size_(bytes) {
    GLuint id = 0;
    glCreateBuffers(1, &id);
    name_ = Name<BufferTraits>(id);
    glNamedBufferStorage(id, static_cast<GLsizeiptr>(std::max<std::size_t>(bytes, 4)), data, flags);
    setLabel(GL_BUFFER, id, label);
}

void Buffer::upload(std::size_t offset, std::size_t bytes, const void* data) {
    if (bytes)
        glNamedBufferSubData(id(), static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), data);
}

void Buffer::download(std::size_t offset, std::size_t bytes, void* out) const {
    if (bytes)
        glGetNamedBufferSubData(id(), static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), out);
}

void Buffer::clearToZero() {
    const GLuint zero = 0;
    glClearNamedBufferData(id(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
}

Texture::Texture(const TextureDesc& desc, std::string_view label) : desc_(desc) {
    GLuint id = 0;
    glCreateTextures(desc.target, 1, &id);
    name_ = Name<TextureTraits>(id);
    if (desc_.levels == 0) {
        const int largest = std::max(
            desc.width, desc.target == GL_TEXTURE_3D ? std::max(desc.height, desc.depth) : desc.height);
        desc_.levels = 1 + static_cast<int>(std::floor(std::log2(std::max(largest, 1))));
    }
    switch (desc.target) {
        case GL_TEXTURE_2D:
            glTextureStorage2D(id, desc_.levels, desc.format, desc.width, desc.height);
            break;
        case GL_TEXTURE_2D_ARRAY:
        case GL_TEXTURE_3D:
            glTextureStorage3D(id, desc_.levels, desc.format, desc.width, desc.height, desc.depth);
            break;
        default:
            throw std::logic_error("gl::Texture: unsupported target");
    }
    setLabel(GL_TEXTURE, id, label);
}

Sampler::Sampler(const SamplerDesc& d) {
    GLuint id = 0;
    glCreateSamplers(1, &id);
    name_ = SamplerName(id);
    glSamplerParameteri(id, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(d.minFilter));
    glSamplerParameteri(id, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(d.magFilter));
    glSamplerParameteri(id, GL_TEXTURE_WRAP_S, static_cast<GLint>(d.wrap));
    glSamplerParameteri(id, GL_TEXTURE_WRAP_T, static_cast<GLint>(d.wrap));
    glSamplerParameteri(id, GL_TEXTURE_WRAP_R, static_cast<GLint>(d.wrap));
    glSamplerParameterfv(id, GL_TEXTURE_BORDER_COLOR, d.border);
    if (d.anisotropy > 1.0f) glSamplerParameterf(id, GL_TEXTURE_MAX_ANISOTROPY, d.anisotropy);
    if (d.compareFunc != GL_NONE) {
        glSamplerParameteri(id, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
        glSamplerParameteri(id, GL_TEXTURE_COMPARE_FUNC, static_cast<GLint>(d.compareFunc));
    }
}

Framebuffer::Framebuffer(std::initializer_list<const Texture*> colors, const Texture* depth,
                         std::string_view label) {
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    name_ = Name<FramebufferTraits>(id);
    std::vector<GLenum> drawBuffers;
    GLenum attachment = GL_COLOR_ATTACHMENT0;
    for (const Texture* t : colors) {
        glNamedFramebufferTexture(id, attachment, t->id(), 0);
        drawBuffers.push_back(attachment++);
    }
    if (depth) glNamedFramebufferTexture(id, GL_DEPTH_ATTACHMENT, depth->id(), 0);
    if (drawBuffers.empty())
        glNamedFramebufferDrawBuffer(id, GL_NONE);
    else
        glNamedFramebufferDrawBuffers(id, static_cast<GLsizei>(drawBuffers.size()), drawBuffers.data());
    const GLenum status = glCheckNamedFramebufferStatus(id, GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("framebuffer '" + std::string(label) + "' incomplete: 0x" +
                                 std::to_string(status));
    setLabel(GL_FRAMEBUFFER, id, label);
}

Framebuffer Framebuffer::empty(int width, int height, std::string_view label) {
    Framebuffer fb;
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    fb.name_ = Name<FramebufferTraits>(id);
    glNamedFramebufferParameteri(id, GL_FRAMEBUFFER_DEFAULT_WIDTH, width);
    glNamedFramebufferParameteri(id, GL_FRAMEBUFFER_DEFAULT_HEIGHT, height);
    glNamedFramebufferDrawBuffer(id, GL_NONE);
    setLabel(GL_FRAMEBUFFER, id, label);
    return fb;
}

}  // namespace svogi::gl
