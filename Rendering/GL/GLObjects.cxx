#include "GL/GLObjects.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtk_glew.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace pss
{
namespace gl
{

Capabilities QueryCapabilities()
{
  Capabilities c;
  glGetIntegerv(GL_MAJOR_VERSION, &c.Major);
  glGetIntegerv(GL_MINOR_VERSION, &c.Minor);
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &c.MaxTextureSize);
  int major = 0, minor = 0;
  if (const char* v = std::getenv("PSS_SIMULATE_GL_VERSION"))
  {
    if (std::sscanf(v, "%d.%d", &major, &minor) == 2 &&
      (major < c.Major || (major == c.Major && minor < c.Minor)))
    {
      c.Major = major;
      c.Minor = minor;
      c.SimulatedVersion = true;
    }
  }
  if (const char* v = std::getenv("PSS_SIMULATE_MAX_TEXTURE_SIZE"))
  {
    const int size = std::atoi(v);
    if (size > 0 && size < c.MaxTextureSize)
    {
      c.MaxTextureSize = size;
      c.SimulatedTextureSize = true;
    }
  }
  return c;
}

std::string Capabilities::VersionString() const
{
  std::ostringstream s;
  s << this->Major << "." << this->Minor;
  if (this->SimulatedVersion)
  {
    s << " (PSS_SIMULATE_GL_VERSION)";
  }
  return s.str();
}

bool ComputeProgram::Build(const std::string& source, std::string& log)
{
  this->Release();
  const GLuint shader = glCreateShader(GL_COMPUTE_SHADER);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  const auto readLog = [&log](GLuint object, bool isProgram) {
    GLint length = 0;
    isProgram ? glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length)
              : glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    std::string text(static_cast<size_t>(std::max(length, 1)), '\0');
    isProgram ? glGetProgramInfoLog(object, length, nullptr, &text[0])
              : glGetShaderInfoLog(object, length, nullptr, &text[0]);
    log = text;
  };
  if (ok != GL_TRUE)
  {
    readLog(shader, false);
    glDeleteShader(shader);
    return false;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, shader);
  glLinkProgram(program);
  glDeleteShader(shader); // stays alive while attached
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE)
  {
    readLog(program, true);
    glDeleteProgram(program);
    return false;
  }
  this->Handle = program;
  this->BuiltSource = source;
  return true;
}

void ComputeProgram::Use(vtkOpenGLRenderWindow* window)
{
  window->GetShaderCache()->ReleaseCurrentShader();
  glUseProgram(this->Handle);
}

void ComputeProgram::SetInt(const char* name, int value)
{
  glProgramUniform1i(this->Handle, glGetUniformLocation(this->Handle, name), value);
}

void ComputeProgram::BindUniformBlock(const char* name, unsigned int binding)
{
  pss::gl::BindUniformBlock(this->Handle, name, binding);
}

void ComputeProgram::SetInts(const char* name, int count, const int* values)
{
  glProgramUniform1iv(this->Handle, glGetUniformLocation(this->Handle, name), count, values);
}

void ComputeProgram::SetIVec2(const char* name, const int value[2])
{
  glProgramUniform2iv(this->Handle, glGetUniformLocation(this->Handle, name), 1, value);
}

void ComputeProgram::SetFloat(const char* name, float value)
{
  glProgramUniform1f(this->Handle, glGetUniformLocation(this->Handle, name), value);
}

void ComputeProgram::SetVec3(const char* name, const float value[3])
{
  glProgramUniform3fv(this->Handle, glGetUniformLocation(this->Handle, name), 1, value);
}

void ComputeProgram::SetMat4(const char* name, const float columnMajor[16])
{
  glProgramUniformMatrix4fv(
    this->Handle, glGetUniformLocation(this->Handle, name), 1, GL_FALSE, columnMajor);
}

void ComputeProgram::SetMat4s(const char* name, int count, const float* columnMajor)
{
  glProgramUniformMatrix4fv(
    this->Handle, glGetUniformLocation(this->Handle, name), count, GL_FALSE, columnMajor);
}

void ComputeProgram::Dispatch1D(int invocations, int localSize)
{
  glDispatchCompute(static_cast<GLuint>((invocations + localSize - 1) / localSize), 1, 1);
}

void ComputeProgram::Dispatch2D(int width, int height, int localSize)
{
  glDispatchCompute(static_cast<GLuint>((width + localSize - 1) / localSize),
    static_cast<GLuint>((height + localSize - 1) / localSize), 1);
}

void ComputeProgram::Release()
{
  if (this->Handle)
  {
    glDeleteProgram(this->Handle);
    this->Handle = 0;
  }
  this->BuiltSource.clear();
}

unsigned int FilteredBasisInternalFormat(int bits)
{
  return bits <= 8 ? GL_RGBA8_SNORM : bits <= 16 ? GL_RGBA16_SNORM : GL_RGBA32F;
}

const char* FilteredBasisImageFormat(int bits)
{
  return bits <= 8 ? "rgba8_snorm" : bits <= 16 ? "rgba16_snorm" : "rgba32f";
}

bool ArrayTexture::Allocate(
  int width, int height, int layers, unsigned int internalFormat, std::string& error)
{
  if (this->Handle && width == this->Size[0] && height == this->Size[1] &&
    layers == this->Size[2] && internalFormat == this->Format)
  {
    return true;
  }
  this->Release();
  GLint maxLayers = 0, maxSize = 0;
  glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &maxLayers);
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  if (layers > maxLayers || width > maxSize || height > maxSize)
  {
    std::ostringstream s;
    s << width << "x" << height << "x" << layers << " exceeds this GL's limits (" << maxSize
      << " texels, " << maxLayers << " layers)";
    error = s.str();
    return false;
  }
  while (glGetError() != GL_NO_ERROR)
  {
  }
  GLuint handle = 0;
  glGenTextures(1, &handle);
  glBindTexture(GL_TEXTURE_2D_ARRAY, handle);
  glTexStorage3D(GL_TEXTURE_2D_ARRAY, 1, internalFormat, width, height, layers);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  const GLenum status = glGetError();
  if (status != GL_NO_ERROR)
  {
    glDeleteTextures(1, &handle);
    error = "glTexStorage3D failed with " + ErrorName(status);
    return false;
  }
  this->Handle = handle;
  this->Format = internalFormat;
  this->Size[0] = width;
  this->Size[1] = height;
  this->Size[2] = layers;
  return true;
}

long long ArrayTexture::Bytes() const
{
  const int bytesPerValue = this->Format == GL_RGBA8_SNORM ? 1 : this->Format == GL_RGBA16_SNORM ? 2 : 4;
  return 4LL * bytesPerValue * this->Size[0] * this->Size[1] * this->Size[2];
}

void ArrayTexture::BindImage(unsigned int unit, unsigned int access) const
{
  glBindImageTexture(unit, this->Handle, 0, GL_TRUE, 0, access, this->Format);
}

void ArrayTexture::BindSampler(vtkOpenGLState* state, int unit) const
{
  state->vtkglActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(GL_TEXTURE_2D_ARRAY, this->Handle);
}

void ArrayTexture::Read(std::vector<float>& out) const
{
  out.assign(size_t(4) * this->Size[0] * this->Size[1] * this->Size[2], 0.0f);
  glBindTexture(GL_TEXTURE_2D_ARRAY, this->Handle);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glGetTexImage(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA, GL_FLOAT, out.data());
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
}

void ArrayTexture::Release()
{
  if (this->Handle)
  {
    glDeleteTextures(1, &this->Handle);
    this->Handle = 0;
  }
  this->Format = 0;
  this->Size[0] = this->Size[1] = this->Size[2] = 0;
}

void StorageBuffer::Upload(const std::vector<float>& values)
{
  if (!this->Handle)
  {
    glGenBuffers(1, &this->Handle);
  }
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Handle);
  const size_t bytes = std::max<size_t>(values.size(), 4) * sizeof(float);
  if (bytes > this->Capacity)
  {
    glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(bytes), nullptr, GL_DYNAMIC_DRAW);
    this->Capacity = bytes;
  }
  glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0,
    static_cast<GLsizeiptr>(values.size() * sizeof(float)), values.data());
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
}

void StorageBuffer::Read(std::vector<float>& values) const
{
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Handle);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0,
    static_cast<GLsizeiptr>(std::min(values.size() * sizeof(float), this->Capacity)), values.data());
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
}

void StorageBuffer::Bind(unsigned int binding) const
{
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding, this->Handle);
}

void StorageBuffer::Release()
{
  if (this->Handle)
  {
    glDeleteBuffers(1, &this->Handle);
    this->Handle = 0;
  }
  this->Capacity = 0;
}

ScopedUniformBuffer::ScopedUniformBuffer(const void* data, size_t bytes, unsigned int binding)
  : Binding(binding)
{
  glGenBuffers(1, &this->Handle);
  glBindBuffer(GL_UNIFORM_BUFFER, this->Handle);
  glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_STREAM_DRAW);
  glBindBuffer(GL_UNIFORM_BUFFER, 0);
  glBindBufferBase(GL_UNIFORM_BUFFER, binding, this->Handle);
}

ScopedUniformBuffer::~ScopedUniformBuffer()
{
  glBindBufferBase(GL_UNIFORM_BUFFER, this->Binding, 0);
  glDeleteBuffers(1, &this->Handle);
}

void BindUniformBlock(unsigned int program, const char* name, unsigned int binding)
{
  const GLuint index = glGetUniformBlockIndex(program, name);
  if (index != GL_INVALID_INDEX)
  {
    glUniformBlockBinding(program, index, binding);
  }
}

std::string ErrorName(unsigned int error)
{
  switch (error)
  {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    default:
      return "GL error " + std::to_string(error);
  }
}

double FinishedSeconds(const std::function<void()>& work)
{
  glFinish();
  const auto start = std::chrono::steady_clock::now();
  work();
  glFinish();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace gl
} // namespace pss
