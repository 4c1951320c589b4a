#include "vtkScatteringDelegateTarget.h"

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
}

int DelegateTarget::Render(const vtkRenderState* s, vtkRenderPass* delegate, int width,
  int height, const std::function<void()>& whileBound)
{
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(s->GetRenderer()->GetRenderWindow());
  if (!this->Framebuffer || window != this->Context)
  {
    this->Release();
    this->Context = window;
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
    this->DepthTexture->AllocateDepth(width, height, vtkTextureObject::Float32);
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
  this->Framebuffer->StartNonOrtho(width, height);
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

bool DelegateTarget::CopyToFramebuffer(bool black)
{
  if (!this->CopyQuad)
  {
    std::string fs = vtkOpenGLRenderUtilities::GetFullScreenQuadFragmentShaderTemplate();
    vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Decl",
      "uniform sampler2D pssColor;\nuniform sampler2D pssDepth;\nuniform int pssBlack;\n");
    vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Impl",
      "  gl_FragData[0] = pssBlack != 0 ? vec4(0.0, 0.0, 0.0, 1.0) : texture(pssColor, texCoord);\n"
      "  gl_FragDepth = texture(pssDepth, texCoord).r;\n");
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
  this->CopyQuad->Render();
  this->DepthTexture->Deactivate();
  this->ColorTexture->Deactivate();
  return true;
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
  this->Framebuffer = nullptr;
  this->ColorTexture = nullptr;
  this->DepthTexture = nullptr;
  this->Context = nullptr;
}

} // namespace gl
} // namespace pss
