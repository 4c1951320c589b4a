#include "Frame/DelegateTarget.h"

#include "vtkFrameBufferObjectBase.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkRenderPass.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <string>

namespace pss
{
namespace gl
{

DelegateTarget::DelegateTarget(unsigned int colorFormat)
  : ColorFormat(colorFormat)
{
}

DelegateTarget::~DelegateTarget()
{
  delete this->CopyQuad;
  delete this->MultiplyQuad;
}

void DelegateTarget::GetViewport(const vtkRenderState* s, int viewport[4])
{
  if (vtkFrameBufferObjectBase* fbo = s->GetFrameBuffer())
  {
    int size[2];
    fbo->GetLastSize(size);
    viewport[0] = viewport[1] = 0;
    viewport[2] = size[0];
    viewport[3] = size[1];
    return;
  }
  s->GetRenderer()->GetTiledSizeAndOrigin(viewport + 2, viewport + 3, viewport, viewport + 1);
}

int DelegateTarget::Render(const vtkRenderState* s, vtkRenderPass* delegate,
  const std::function<void()>& whileBound, bool clear)
{
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(s->GetRenderer()->GetRenderWindow());
  GetViewport(s, this->Viewport);
  const int* actual = window->GetActualSize();
  const int width = std::max({ actual[0], this->Viewport[0] + this->Viewport[2], 1 });
  const int height = std::max({ actual[1], this->Viewport[1] + this->Viewport[3], 1 });
  const bool depthStencil = window->GetStencilCapable() != 0;
  if (!this->Framebuffer || window != this->Context || depthStencil != this->DepthStencil)
  {
    this->Release();
    this->Context = window;
    this->DepthStencil = depthStencil;
    this->ColorTexture = vtkSmartPointer<vtkTextureObject>::New();
    this->ColorTexture->SetContext(window);
    this->ColorTexture->SetFormat(GL_RGBA);
    this->ColorTexture->SetInternalFormat(this->ColorFormat);
    this->ColorTexture->SetDataType(GL_FLOAT);
    this->ColorTexture->SetMinificationFilter(vtkTextureObject::Nearest);
    this->ColorTexture->SetMagnificationFilter(vtkTextureObject::Nearest);
    this->ColorTexture->Allocate2D(width, height, 4, VTK_FLOAT);
    this->DepthTexture = vtkSmartPointer<vtkTextureObject>::New();
    this->DepthTexture->SetContext(window);
    this->DepthTexture->SetMinificationFilter(vtkTextureObject::Nearest);
    this->DepthTexture->SetMagnificationFilter(vtkTextureObject::Nearest);
    // The window's own depth formats (vtkOpenGLFramebufferObject::PopulateFramebuffer with
    // 32 bits): a depth blit between different formats is GL_INVALID_OPERATION, and the volume
    // mapper's CaptureDepthTexture blits into one of these two.
    if (depthStencil)
    {
      this->DepthTexture->AllocateDepthStencil(width, height);
    }
    else
    {
      this->DepthTexture->AllocateDepth(width, height, vtkTextureObject::Fixed32);
    }
    this->Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->Framebuffer->SetContext(window);
  }
  this->ColorTexture->Resize(width, height);
  this->DepthTexture->Resize(width, height);

  this->Framebuffer->SaveCurrentBindingsAndBuffers();
  this->Framebuffer->Bind();
  this->Framebuffer->AddColorAttachment(0, this->ColorTexture);
  this->Framebuffer->ActivateDrawBuffers(1);
  this->Framebuffer->AddDepthAttachment(this->DepthTexture);
  if (depthStencil)
  {
    // VTK 9.1 attaches depth only; the same texture is the stencil (vtkLabeledContourMapper
    // and other stencil users in the delegate need it).
    glFramebufferTexture2D(
      GL_DRAW_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_TEXTURE_2D, this->DepthTexture->GetHandle(), 0);
  }
  this->Framebuffer->StartNonOrtho(width, height);
  if (clear)
  {
    vtkOpenGLState* state = window->GetState();
    vtkOpenGLState::ScopedglClearColor clearColor(state);
    vtkOpenGLState::ScopedglDepthMask depthMask(state);
    vtkOpenGLState::ScopedglViewport viewport(state);
    vtkOpenGLState::ScopedglScissor scissor(state);
    state->vtkglViewport(this->Viewport[0], this->Viewport[1], this->Viewport[2], this->Viewport[3]);
    state->vtkglScissor(this->Viewport[0], this->Viewport[1], this->Viewport[2], this->Viewport[3]);
    state->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
    state->vtkglDepthMask(GL_TRUE);
    state->vtkglClearDepth(1.0);
    state->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  // Otherwise the delegate's camera pass sets the viewport and scissor to this->Viewport and
  // clears it.
  delegate->Render(s);
  if (whileBound)
  {
    this->Framebuffer->ActivateReadBuffer(0);
    whileBound();
  }
  this->Framebuffer->UnBind();
  this->Framebuffer->RestorePreviousBindingsAndBuffers();
  return delegate->GetNumberOfRenderedProps();
}

bool DelegateTarget::CopyToFramebuffer(bool black, float colorScale)
{
  if (!this->CopyQuad)
  {
    std::string fs = vtkOpenGLRenderUtilities::GetFullScreenQuadFragmentShaderTemplate();
    vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Decl",
      "uniform sampler2D pssColor;\nuniform sampler2D pssDepth;\nuniform int pssBlack;\n"
      "uniform ivec2 pssOrigin;\nuniform ivec2 pssSize;\nuniform float pssColorScale;\n");
    vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Impl",
      // The viewport's pixel (gl_FragCoord.xy, through texCoord, which VTK's quad binds).
      "  ivec2 texel = pssOrigin + ivec2(texCoord * vec2(pssSize));\n"
      "  vec4 color = texelFetch(pssColor, texel, 0);\n"
      "  gl_FragData[0] = pssBlack != 0 ? vec4(0.0, 0.0, 0.0, 1.0)\n"
      "    : vec4(pssColorScale * color.rgb, color.a);\n"
      "  gl_FragDepth = texelFetch(pssDepth, texel, 0).r;\n");
    this->CopyQuad = new vtkOpenGLQuadHelper(this->Context,
      vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fs.c_str(), "");
  }
  else
  {
    this->Context->GetShaderCache()->ReadyShaderProgram(this->CopyQuad->Program);
  }
  vtkShaderProgram* program = this->CopyQuad->Program;
  if (!program || !program->GetCompiled())
  {
    vtkGenericWarningMacro("could not build the shader that copies the scene");
    return false;
  }
  vtkOpenGLState* state = this->Context->GetState();
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_BLEND);
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglClear(GL_DEPTH_BUFFER_BIT);
  this->ColorTexture->Activate();
  this->DepthTexture->Activate();
  program->SetUniformi("pssColor", this->ColorTexture->GetTextureUnit());
  program->SetUniformi("pssDepth", this->DepthTexture->GetTextureUnit());
  program->SetUniformi("pssBlack", black ? 1 : 0);
  program->SetUniformf("pssColorScale", colorScale);
  int viewport[4];
  state->vtkglGetIntegerv(GL_VIEWPORT, viewport); // vtkOpenGLState's cache: no GL round trip
  program->SetUniform2i("pssOrigin", viewport);
  program->SetUniform2i("pssSize", viewport + 2);
  this->CopyQuad->Render();
  this->DepthTexture->Deactivate();
  this->ColorTexture->Deactivate();
  return true;
}

void DelegateTarget::MultiplyColor(float factor)
{
  if (!this->MultiplyQuad)
  {
    std::string fs = vtkOpenGLRenderUtilities::GetFullScreenQuadFragmentShaderTemplate();
    // texCoord read so that the quad's attribute stays in the program (VTK binds it).
    vtkShaderProgram::Substitute(
      fs, "//VTK::FSQ::Impl", "  gl_FragData[0] = vec4(texCoord.x < -1.0 ? 1.0 : 0.0);\n");
    this->MultiplyQuad = new vtkOpenGLQuadHelper(this->Context,
      vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fs.c_str(), "");
  }
  else
  {
    this->Context->GetShaderCache()->ReadyShaderProgram(this->MultiplyQuad->Program);
  }
  if (!this->MultiplyQuad->Program || !this->MultiplyQuad->Program->GetCompiled())
  {
    vtkGenericWarningMacro("could not build the shader that scales the scene's colour");
    return;
  }
  // The blend does the product, destination times a constant: no read of the target.
  vtkOpenGLState* state = this->Context->GetState();
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglColorMask colorMask(state);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(state);
  vtkOpenGLState::ScopedglViewport viewport(state);
  // The whole viewport: the delegate (IceT) may leave a scissor box of its own.
  vtkOpenGLState::ScopedglEnableDisable scissorTest(state, GL_SCISSOR_TEST);
  this->Framebuffer->SaveCurrentBindingsAndBuffers();
  this->Framebuffer->Bind();
  this->Framebuffer->ActivateDrawBuffers(1);
  state->vtkglViewport(this->Viewport[0], this->Viewport[1], this->Viewport[2], this->Viewport[3]);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ZERO, GL_CONSTANT_COLOR, GL_ZERO, GL_ONE);
  glBlendColor(factor, factor, factor, 1.0f);
  this->MultiplyQuad->Render();
  glBlendColor(0.0f, 0.0f, 0.0f, 0.0f);
  this->Framebuffer->UnBind();
  this->Framebuffer->RestorePreviousBindingsAndBuffers();
}

void DelegateTarget::CopyDepthFrom(vtkTextureObject* depth)
{
  const int* v = this->Viewport;
  if (!this->DepthTexture || depth->GetWidth() < unsigned(v[0] + v[2]) ||
    depth->GetHeight() < unsigned(v[1] + v[3]))
  {
    return;
  }
  glCopyImageSubData(depth->GetHandle(), GL_TEXTURE_2D, 0, v[0], v[1], 0,
    this->DepthTexture->GetHandle(), GL_TEXTURE_2D, 0, v[0], v[1], 0, v[2], v[3], 1);
}

vtkTextureObject* DelegateTarget::Color()
{
  return this->ColorTexture;
}

vtkTextureObject* DelegateTarget::Depth()
{
  return this->DepthTexture;
}

long long DelegateTarget::Bytes() const
{
  if (!this->ColorTexture)
  {
    return 0;
  }
  const long long texels = 1LL * this->ColorTexture->GetWidth() * this->ColorTexture->GetHeight();
  return texels * (this->ColorFormat == GL_RGBA32F ? 16 : 8) + 4 * texels;
}

void DelegateTarget::Release()
{
  delete this->CopyQuad;
  this->CopyQuad = nullptr;
  delete this->MultiplyQuad;
  this->MultiplyQuad = nullptr;
  this->Framebuffer = nullptr;
  this->ColorTexture = nullptr;
  this->DepthTexture = nullptr;
  this->Context = nullptr;
}

} // namespace gl
} // namespace pss
