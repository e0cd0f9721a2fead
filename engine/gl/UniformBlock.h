#pragma once
// A small uniform buffer holding one std140 struct from shared/interop.h.
#include "gl/Objects.h"

namespace svogi::gl {

template <class T>
class UniformBlock {
  public:
    UniformBlock() : buffer_(sizeof(T), nullptr, GL_DYNAMIC_STORAGE_BIT) {}
    void update(const T& value) { buffer_.upload(0, sizeof(T), &value); }
    void bind(GLuint binding) const { buffer_.bindBase(GL_UNIFORM_BUFFER, binding); }
    GLuint id() const { return buffer_.id(); }

  private:
    Buffer buffer_;
};

}  // namespace svogi::gl
