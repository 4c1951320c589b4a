#include "Frame/Upsampling.h"

#include "GL/ShaderSource.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkTextureUnitManager.h"
#include "vtk_glew.h"

namespace pss
{
namespace gl
{

namespace
{
vtkSmartPointer<vtkTextureObject> NewTexture(vtkOpenGLRenderWindow* context, unsigned int internalFormat,
  unsigned int format, unsigned int type, int width, int height, int components, int vtkType)
{
  auto texture = vtkSmartPointer<vtkTextureObject>::New();
  texture->SetContext(context);
  texture->SetFormat(format);
  texture->SetInternalFormat(internalFormat);
  texture->SetDataType(type);
  texture->SetMinificationFilter(vtkTextureObject::Nearest);
  texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->Allocate2D(width, height, components, vtkType);
  return texture;
}

// The head of the list: a DrawArraysIndirectCommand (count, instances, first, base instance).
const GLuint EmptyList[4] = { 0, 1, 0, 0 };
const long long ListHeader = 4; // uints before the pixels
}

Upsampling::Upsampling() = default;
Upsampling::~Upsampling() = default; // Release(true) must have run with the context current

void Upsampling::RenderLowResolution(
  vtkOpenGLRenderWindow* context, int width, int height, const std::function<void()>& draw)
{
  if (context != this->Context)
  {
    this->Release(false);
    this->Context = context;
  }
  if (!this->Low)
  {
    // 32-bit: the ray's length in alpha decides which taps blend, and the in-scattering keeps
    // the range of the scattering-only output.
    this->Low = NewTexture(context, GL_RGBA32F, GL_RGBA, GL_FLOAT, width, height, 4, VTK_FLOAT);
    this->Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->Framebuffer->SetContext(context);
  }
  this->Low->Resize(width, height);

  vtkOpenGLState* state = context->GetState();
  vtkOpenGLState::ScopedglViewport viewport(state);
  vtkOpenGLState::ScopedglScissor scissor(state);
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
  state->vtkglDisable(GL_BLEND);
  state->vtkglDisable(GL_DEPTH_TEST);
  this->Framebuffer->SaveCurrentBindingsAndBuffers();
  this->Framebuffer->Bind();
  this->Framebuffer->AddColorAttachment(0, this->Low);
  this->Framebuffer->ActivateDrawBuffers(1);
  state->vtkglViewport(0, 0, width, height);
  state->vtkglScissor(0, 0, width, height);
  draw();
  this->Framebuffer->UnBind();
  this->Framebuffer->RestorePreviousBindingsAndBuffers();
}

bool Upsampling::FindSilhouettes(vtkOpenGLRenderWindow* context, const std::string& source,
  int width, int height, const std::function<void(ComputeProgram&)>& setUniforms, std::string& error)
{
  if (!this->FindProgram.Ready(source, error))
  {
    return false;
  }
  if (!this->Flags)
  {
    this->Flags = NewTexture(context, GL_R8, GL_RED, GL_UNSIGNED_BYTE, width, height, 1, VTK_UNSIGNED_CHAR);
  }
  this->Flags->Resize(width, height);
  const long long pixels = 1LL * width * height;
  if (!this->ListBuffer)
  {
    glGenBuffers(1, &this->ListBuffer);
    glGenTextures(1, &this->ListTexture);
  }
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->ListBuffer);
  if (pixels > this->ListCapacity)
  {
    // Room for every pixel: a view of nothing but silhouettes still fits.
    glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(4 * (ListHeader + pixels)), nullptr, GL_DYNAMIC_DRAW);
    this->ListCapacity = pixels;
    glBindTexture(GL_TEXTURE_BUFFER, this->ListTexture);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_R32UI, this->ListBuffer);
    glBindTexture(GL_TEXTURE_BUFFER, 0);
  }
  glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(EmptyList), EmptyList);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);

  this->FindProgram.Use(context);
  setUniforms(this->FindProgram);
  glBindImageTexture(0, this->Flags->GetHandle(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R8);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, this->ListBuffer);
  this->FindProgram.Dispatch2D(width, height, 8);
  // The flags are sampled, the list is read as a buffer texture and as the draw command.
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_COMMAND_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, 0);
  glBindImageTexture(0, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R8);
  return true;
}

const char* Upsampling::PointsVertexShader()
{
  static const std::string source = ShaderSource("//VTK::System::Dec\n"
         "#include \"pssFrameBlock.glsl\"\n"
         "uniform usamplerBuffer pssSilhouettePixels;\n"
         "out vec2 texCoord;\n"
         "void main()\n"
         "{\n"
         "  uint xy = texelFetch(pssSilhouettePixels, gl_VertexID + 4).r;\n"
         "  vec2 pixel = vec2(float(xy & 65535u), float(xy >> 16u)) + 0.5;\n"
         "  texCoord = pixel / vec2(pssViewportSize);\n"
         "  gl_Position = vec4(2.0 * texCoord - 1.0, 0.0, 1.0);\n"
         "  gl_PointSize = 1.0;\n"
         "}\n");
  return source.c_str();
}

void Upsampling::DrawSilhouettes(vtkOpenGLRenderWindow* context, vtkShaderProgram* program)
{
  vtkTextureUnitManager* units = context->GetTextureUnitManager();
  const int unit = units->Allocate();
  context->GetState()->vtkglActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(GL_TEXTURE_BUFFER, this->ListTexture);
  program->SetUniformi("pssSilhouettePixels", unit);
  if (!this->Points)
  {
    this->Points = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
  }
  this->Points->Bind(); // no attributes: the vertex shader reads the list by gl_VertexID
  glBindBuffer(GL_DRAW_INDIRECT_BUFFER, this->ListBuffer);
  // Points of one pixel whatever glPointSize was left at (the shader sets it).
  const GLboolean programPointSize = glIsEnabled(GL_PROGRAM_POINT_SIZE);
  glEnable(GL_PROGRAM_POINT_SIZE);
  glDrawArraysIndirect(GL_POINTS, nullptr);
  if (!programPointSize)
  {
    glDisable(GL_PROGRAM_POINT_SIZE);
  }
  glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
  this->Points->Release();
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  units->Free(unit);
}

int Upsampling::ReadSilhouetteCount() const
{
  if (!this->ListBuffer)
  {
    return 0;
  }
  GLuint count = 0;
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->ListBuffer);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(count), &count);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  return int(count);
}

long long Upsampling::Bytes() const
{
  long long bytes = 4 * (ListHeader + this->ListCapacity);
  if (this->Low)
  {
    bytes += 16LL * this->Low->GetWidth() * this->Low->GetHeight();
  }
  if (this->Flags)
  {
    bytes += 1LL * this->Flags->GetWidth() * this->Flags->GetHeight();
  }
  return this->ListBuffer ? bytes : bytes - 4 * ListHeader;
}

void Upsampling::Release(bool contextCurrent)
{
  if (contextCurrent)
  {
    this->FindProgram.Release();
    if (this->ListBuffer)
    {
      glDeleteBuffers(1, &this->ListBuffer);
      glDeleteTextures(1, &this->ListTexture);
    }
  }
  else
  {
    this->FindProgram.Abandon();
  }
  this->ListBuffer = this->ListTexture = 0;
  this->ListCapacity = 0;
  this->Points = nullptr;
  this->Framebuffer = nullptr;
  this->Low = nullptr;
  this->Flags = nullptr;
  this->Context = nullptr;
}

} // namespace gl
} // namespace pss
