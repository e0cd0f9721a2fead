#pragma once
// Move-only owners of GL names: each GL object has exactly one owner and is deleted with it.
// Made with DSA (GL 4.5) so that creating or filling an object never disturbs a binding.
#include <epoxy/gl.h>

#include <cstddef>
#include <string_view>
#include <utility>

namespace svogi::gl {

template <class Traits>
class Name {
  public:
    Name() = default;
    explicit Name(GLuint id) : id_(id) {}
    ~Name() { reset(); }
    Name(Name&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
    Name& operator=(Name&& o) noexcept {
        if (this != &o) {
            reset();
            id_ = std::exchange(o.id_, 0);
        }
        return *this;
    }
    Name(const Name&) = delete;
    Name& operator=(const Name&) = delete;

    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    void reset() {
        if (id_) Traits::destroy(id_);
        id_ = 0;
    }

  private:
    GLuint id_ = 0;
};

struct BufferTraits {
    static void destroy(GLuint n) { glDeleteBuffers(1, &n); }
};
struct TextureTraits {
    static void destroy(GLuint n) { glDeleteTextures(1, &n); }
};
struct SamplerTraits {
    static void destroy(GLuint n) { glDeleteSamplers(1, &n); }
};
struct FramebufferTraits {
    static void destroy(GLuint n) { glDeleteFramebuffers(1, &n); }
};
struct VertexArrayTraits {
    static void destroy(GLuint n) { glDeleteVertexArrays(1, &n); }
};
struct QueryTraits {
    static void destroy(GLuint n) { glDeleteQueries(1, &n); }
};
struct ProgramTraits {
    static void destroy(GLuint n) { glDeleteProgram(n); }
};
struct ShaderTraits {
    static void destroy(GLuint n) { glDeleteShader(n); }
};

using SamplerName = Name<SamplerTraits>;
using VertexArray = Name<VertexArrayTraits>;
using QueryName = Name<QueryTraits>;
using ProgramName = Name<ProgramTraits>;
using ShaderName = Name<ShaderTraits>;

// Immutable-storage buffer. Growing means making a new one (see voxel/OctreeBuilder for the policy).
class Buffer {
  public:
    Buffer() = default;
    Buffer(std::size_t bytes, const void* data = nullptr, GLbitfield flags = GL_DYNAMIC_STORAGE_BIT,
           std::string_view label = {});
    GLuint id() const { return name_.id(); }
    std::size_t size() const { return size_; }
    explicit operator bool() const { return bool(name_); }
    void upload(std::size_t offset, std::size_t bytes, const void* data);
    void download(std::size_t offset, std::size_t bytes, void* out) const;
    void clearToZero();
    void bindBase(GLenum target, GLuint index) const { glBindBufferBase(target, index, id()); }
    void bindRange(GLenum target, GLuint index, std::size_t offset, std::size_t bytes) const {
        glBindBufferRange(target, index, id(), static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes));
    }

  private:
    Name<BufferTraits> name_;
    std::size_t size_ = 0;
};

struct TextureDesc {
    GLenum target = GL_TEXTURE_2D;  // GL_TEXTURE_2D, GL_TEXTURE_2D_ARRAY, GL_TEXTURE_3D
    GLenum format = GL_RGBA8;
    int width = 1, height = 1, depth = 1;  // depth = layers for arrays
    int levels = 1;                        // 0: a full mip chain
};

class Texture {
  public:
    Texture() = default;
    explicit Texture(const TextureDesc& desc, std::string_view label = {});
    GLuint id() const { return name_.id(); }
    const TextureDesc& desc() const { return desc_; }
    explicit operator bool() const { return bool(name_); }
    void bind(GLuint unit) const { glBindTextureUnit(unit, id()); }

  private:
    Name<TextureTraits> name_;
    TextureDesc desc_;
};

struct SamplerDesc {
    GLenum minFilter = GL_LINEAR;
    GLenum magFilter = GL_LINEAR;
    GLenum wrap = GL_CLAMP_TO_EDGE;
    float anisotropy = 1.0f;
    GLenum compareFunc = GL_NONE;  // GL_LEQUAL etc. turns on depth comparison (shadow samplers)
    float border[4] = {0, 0, 0, 0};
};

class Sampler {
  public:
    Sampler() = default;
    explicit Sampler(const SamplerDesc& desc);
    GLuint id() const { return name_.id(); }
    void bind(GLuint unit) const { glBindSampler(unit, id()); }

  private:
    SamplerName name_;
};

// A framebuffer with the given colour attachments (in order) and an optional depth attachment.
class Framebuffer {
  public:
    Framebuffer() = default;
    Framebuffer(std::initializer_list<const Texture*> colors, const Texture* depth,
                std::string_view label = {});
    // An attachment-less framebuffer of the given size (voxelization rasterizes into one).
    static Framebuffer empty(int width, int height, std::string_view label = {});
    GLuint id() const { return name_.id(); }

  private:
    Name<FramebufferTraits> name_;
};

void setLabel(GLenum identifier, GLuint name, std::string_view label);

}  // namespace svogi::gl
