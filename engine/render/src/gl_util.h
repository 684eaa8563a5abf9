// Small OpenGL helpers for the renderer: shader programs from the embedded sources, owned buffers and vertex arrays.
#pragma once

#include <glad/gl.h>

#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "arsurf/core/result.h"

namespace arsurf::render::detail {

// A linked program with its uniform locations looked up once and cached.
class Program {
 public:
  Program() = default;
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;
  Program(Program&& o) noexcept { *this = std::move(o); }
  Program& operator=(Program&& o) noexcept;
  ~Program();

  // Compiles and links the embedded shaders `vert`, `frag` and (when not empty) `geom`, each after "#version 330
  // core" and `defines`. Errors name the file and carry the driver's log.
  static core::Result<Program> build(std::string_view vert, std::string_view frag, std::string_view geom = {},
                                     std::string_view defines = {});

  void use() const { glUseProgram(id_); }
  GLint uniform(const char* name) const;  // -1 when the program has no such (active) uniform

 private:
  GLuint id_ = 0;
  mutable std::unordered_map<std::string, GLint> uniforms_;
};

// Owned GL objects: movable, deleted with their owner (whose context must then be current).

// A buffer object.
struct Buffer {
  GLuint id = 0;
  std::size_t bytes = 0;
  Buffer() = default;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;
  Buffer(Buffer&& o) noexcept : id(std::exchange(o.id, 0)), bytes(std::exchange(o.bytes, 0)) {}
  Buffer& operator=(Buffer&& o) noexcept {
    std::swap(id, o.id);
    std::swap(bytes, o.bytes);
    return *this;
  }
  ~Buffer() { reset(); }
  void reset() {
    if (id) glDeleteBuffers(1, &id);
    id = 0;
    bytes = 0;
  }
  // Replaces the contents (GL_STATIC_DRAW); returns the byte count uploaded.
  std::size_t upload(GLenum target, const void* data, std::size_t size);
};

// A vertex array with its buffers: a point or line set (position + colour), or the cloud's attributes.
struct VertexArray {
  GLuint vao = 0;
  std::vector<Buffer> buffers;
  GLsizei count = 0;  // vertices to draw
  VertexArray() = default;
  VertexArray(const VertexArray&) = delete;
  VertexArray& operator=(const VertexArray&) = delete;
  VertexArray(VertexArray&& o) noexcept
      : vao(std::exchange(o.vao, 0)), buffers(std::move(o.buffers)), count(std::exchange(o.count, 0)) {}
  VertexArray& operator=(VertexArray&& o) noexcept {
    std::swap(vao, o.vao);
    std::swap(buffers, o.buffers);
    std::swap(count, o.count);
    return *this;
  }
  ~VertexArray() { reset(); }
  void reset() {
    if (vao) glDeleteVertexArrays(1, &vao);
    vao = 0;
    buffers.clear();
    count = 0;
  }
  void ensure(std::size_t bufferCount) {
    if (!vao) glGenVertexArrays(1, &vao);
    while (buffers.size() < bufferCount) buffers.emplace_back();
  }
};

// An owned texture.
struct Texture {
  GLuint id = 0;
  Texture() = default;
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;
  Texture(Texture&& o) noexcept : id(std::exchange(o.id, 0)) {}
  Texture& operator=(Texture&& o) noexcept {
    std::swap(id, o.id);
    return *this;
  }
  ~Texture() { reset(); }
  void reset() {
    if (id) glDeleteTextures(1, &id);
    id = 0;
  }
};

// "GL_INVALID_OPERATION" etc. for messages.
std::string glErrorName(GLenum error);

}  // namespace arsurf::render::detail
