// Shader compilation and buffer helpers.
#include "gl_util.h"

#include <utility>

namespace arsurf::render::shaders {
std::string_view embeddedFile(std::string_view name);  // generated from shaders/ by cmake/embed_text.cmake
}

namespace arsurf::render::detail {
namespace {

core::Result<GLuint> compile(GLenum type, std::string_view name, std::string_view defines) {
  const std::string_view body = shaders::embeddedFile(name);
  if (body.empty()) return core::makeError("shader '" + std::string(name) + "' is not embedded in this binary");
  const std::string source = "#version 330 core\n" + std::string(defines) + "\n#line 1\n" + std::string(body);
  const GLuint shader = glCreateShader(type);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    return core::makeError("shader " + std::string(name) + " does not compile: " + log);
  }
  return shader;
}

}  // namespace

Program& Program::operator=(Program&& o) noexcept {
  std::swap(id_, o.id_);
  std::swap(uniforms_, o.uniforms_);
  return *this;
}

Program::~Program() {
  if (id_) glDeleteProgram(id_);
}

core::Result<Program> Program::build(std::string_view vert, std::string_view frag, std::string_view geom,
                                     std::string_view defines) {
  std::vector<GLuint> shaders;
  auto cleanup = [&] {
    for (GLuint s : shaders) glDeleteShader(s);
  };
  for (auto [type, name] : {std::pair{GL_VERTEX_SHADER, vert}, std::pair{GL_FRAGMENT_SHADER, frag},
                            std::pair{GL_GEOMETRY_SHADER, geom}}) {
    if (name.empty()) continue;
    auto s = compile(type, name, defines);
    if (!s) {
      cleanup();
      return s.error();
    }
    shaders.push_back(s.value());
  }
  Program p;
  p.id_ = glCreateProgram();
  for (GLuint s : shaders) glAttachShader(p.id_, s);
  glLinkProgram(p.id_);
  cleanup();
  GLint ok = GL_FALSE;
  glGetProgramiv(p.id_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetProgramiv(p.id_, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetProgramInfoLog(p.id_, length, nullptr, log.data());
    return core::makeError("shaders " + std::string(vert) + " + " + std::string(frag) + " do not link: " + log);
  }
  return p;
}

GLint Program::uniform(const char* name) const {
  auto it = uniforms_.find(name);
  if (it == uniforms_.end()) it = uniforms_.emplace(name, glGetUniformLocation(id_, name)).first;
  return it->second;
}

std::size_t Buffer::upload(GLenum target, const void* data, std::size_t size) {
  if (!id) glGenBuffers(1, &id);
  glBindBuffer(target, id);
  glBufferData(target, static_cast<GLsizeiptr>(size), data, GL_STATIC_DRAW);
  bytes = size;
  return size;
}

std::string glErrorName(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "GL error " + std::to_string(error);
  }
}

}  // namespace arsurf::render::detail
