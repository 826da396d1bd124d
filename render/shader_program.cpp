#include "render/shader_program.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cstring>

namespace mw::render {
namespace {

std::string infoLog(GLuint object, bool isProgram) {
  GLint len = 0;
  if (isProgram)
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &len);
  else
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &len);
  std::string log(size_t(std::max(len, 1)), '\0');
  if (isProgram)
    glGetProgramInfoLog(object, len, nullptr, log.data());
  else
    glGetShaderInfoLog(object, len, nullptr, log.data());
  log.resize(std::strlen(log.c_str()));
  return log;
}

Result<GLuint> compile(const std::string& name, GLenum stage, const char* source) {
  GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string log = infoLog(shader, false);
    glDeleteShader(shader);
    return Status::error(ErrorKind::Internal, "shader '" + name + "' (" +
                                                  (stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                                                  ") does not compile: " + log);
  }
  return shader;
}

} // namespace

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
  if (this != &other) {
    if (program_) glDeleteProgram(program_);
    program_ = std::exchange(other.program_, 0);
    locations_ = std::move(other.locations_);
  }
  return *this;
}

ShaderProgram::~ShaderProgram() {
  if (program_) glDeleteProgram(program_);
}

Result<ShaderProgram> ShaderProgram::create(const std::string& name, const char* vertexSource,
                                            const char* fragmentSource) {
  auto vs = compile(name, GL_VERTEX_SHADER, vertexSource);
  if (!vs) return vs.status();
  auto fs = compile(name, GL_FRAGMENT_SHADER, fragmentSource);
  if (!fs) {
    glDeleteShader(vs.value());
    return fs.status();
  }
  GLuint program = glCreateProgram();
  glAttachShader(program, vs.value());
  glAttachShader(program, fs.value());
  glLinkProgram(program);
  glDeleteShader(vs.value()); // flagged for deletion; freed with the program
  glDeleteShader(fs.value());
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string log = infoLog(program, true);
    glDeleteProgram(program);
    return Status::error(ErrorKind::Internal, "shader '" + name + "' does not link: " + log);
  }
  ShaderProgram p;
  p.program_ = program;
  return p;
}

void ShaderProgram::use() const {
  MW_ASSERT(program_ != 0, "use() of an empty ShaderProgram");
  glUseProgram(program_);
}

GLint ShaderProgram::location(const char* name) {
  for (const auto& [n, loc] : locations_)
    if (n == name) return loc;
  GLint loc = glGetUniformLocation(program_, name);
  locations_.emplace_back(name, loc);
  return loc;
}

void ShaderProgram::set(const char* name, int v) { glUniform1i(location(name), v); }
void ShaderProgram::set(const char* name, float v) { glUniform1f(location(name), v); }
void ShaderProgram::set(const char* name, const glm::vec2& v) {
  glUniform2fv(location(name), 1, glm::value_ptr(v));
}
void ShaderProgram::set(const char* name, const glm::vec3& v) {
  glUniform3fv(location(name), 1, glm::value_ptr(v));
}
void ShaderProgram::set(const char* name, const glm::vec4& v) {
  glUniform4fv(location(name), 1, glm::value_ptr(v));
}
void ShaderProgram::set(const char* name, const glm::mat4& v) {
  glUniformMatrix4fv(location(name), 1, GL_FALSE, glm::value_ptr(v));
}

} // namespace mw::render
