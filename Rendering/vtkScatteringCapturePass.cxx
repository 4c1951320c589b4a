#include "vtkScatteringCapturePass.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>

vtkStandardNewMacro(vtkScatteringCapturePass);

vtkScatteringCapturePass::vtkScatteringCapturePass()
{
  this->Color->SetNumberOfComponents(4);
  this->Color->SetName("Color");
  this->Depth->SetName("Depth");
}

vtkScatteringCapturePass::~vtkScatteringCapturePass()
{
  delete this->CopyQuad;
}

void vtkScatteringCapturePass::Render(const vtkRenderState* s)
{
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  if (!this->DelegatePass)
  {
    vtkWarningMacro("no delegate pass: nothing to capture");
    return;
  }
  vtkRenderer* renderer = s->GetRenderer();
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  int x, y, w, h;
  renderer->GetTiledSizeAndOrigin(&w, &h, &x, &y);
  if (!this->Framebuffer)
  {
    this->ColorTexture = vtkSmartPointer<vtkTextureObject>::New();
    this->ColorTexture->SetContext(window);
    this->ColorTexture->SetFormat(GL_RGBA);
    this->ColorTexture->SetInternalFormat(GL_RGBA32F);
    this->ColorTexture->SetDataType(GL_FLOAT);
    this->ColorTexture->Allocate2D(w, h, 4, VTK_FLOAT);
    this->DepthTexture = vtkSmartPointer<vtkTextureObject>::New();
    this->DepthTexture->SetContext(window);
    this->DepthTexture->AllocateDepth(w, h, vtkTextureObject::Float32);
    this->Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->Framebuffer->SetContext(window);
  }
  this->ColorTexture->Resize(w, h);
  this->DepthTexture->Resize(w, h);

  this->Framebuffer->SaveCurrentBindingsAndBuffers();
  this->Framebuffer->Bind();
  this->Framebuffer->AddColorAttachment(0, this->ColorTexture);
  this->Framebuffer->ActivateDrawBuffers(1);
  this->Framebuffer->AddDepthAttachment(this->DepthTexture);
  this->Framebuffer->StartNonOrtho(w, h);
  this->DelegatePass->Render(s);
  this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
  this->Framebuffer->ActivateReadBuffer(0);
  this->Size[0] = w;
  this->Size[1] = h;
  this->Color->SetNumberOfTuples(vtkIdType(w) * h);
  this->Depth->SetNumberOfTuples(vtkIdType(w) * h);
  state->vtkglPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, this->Color->GetPointer(0));
  glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, this->Depth->GetPointer(0));
  this->Color->Modified();
  this->Depth->Modified();
  this->Framebuffer->UnBind();
  this->Framebuffer->RestorePreviousBindingsAndBuffers();

  // Show what was captured: colour and depth to the framebuffer this pass was called with.
  if (!this->CopyQuad)
  {
    std::string fs = vtkOpenGLRenderUtilities::GetFullScreenQuadFragmentShaderTemplate();
    vtkShaderProgram::Substitute(
      fs, "//VTK::FSQ::Decl", "uniform sampler2D pssColor;\nuniform sampler2D pssDepth;\n");
    vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Impl",
      "  gl_FragData[0] = texture(pssColor, texCoord);\n"
      "  gl_FragDepth = texture(pssDepth, texCoord).r;\n");
    this->CopyQuad = new vtkOpenGLQuadHelper(
      window, vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fs.c_str(), "");
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(this->CopyQuad->Program);
  }
  if (!this->CopyQuad->Program || !this->CopyQuad->Program->GetCompiled())
  {
    vtkErrorMacro("could not build the copy shader program");
    return;
  }
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  state->vtkglViewport(x, y, w, h);
  state->vtkglScissor(x, y, w, h);
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_BLEND);
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglClear(GL_DEPTH_BUFFER_BIT);
  this->ColorTexture->Activate();
  this->DepthTexture->Activate();
  this->CopyQuad->Program->SetUniformi("pssColor", this->ColorTexture->GetTextureUnit());
  this->CopyQuad->Program->SetUniformi("pssDepth", this->DepthTexture->GetTextureUnit());
  this->CopyQuad->Render();
  this->DepthTexture->Deactivate();
  this->ColorTexture->Deactivate();
  vtkOpenGLCheckErrorMacro("failed after Render");
}

bool vtkScatteringCapturePass::GetColorImage(vtkImageData* image, int components)
{
  if (!image || components < 1 || components > 4 || this->Size[0] <= 0)
  {
    vtkErrorMacro("GetColorImage needs an image, 1 to 4 components, and a rendered frame");
    return false;
  }
  const vtkIdType n = vtkIdType(this->Size[0]) * this->Size[1];
  vtkNew<vtkFloatArray> scalars;
  scalars->SetNumberOfComponents(components);
  scalars->SetNumberOfTuples(n);
  const float* rgba = this->Color->GetPointer(0);
  float* out = scalars->GetPointer(0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    std::copy_n(rgba + 4 * i, components, out + components * i);
  }
  image->SetDimensions(this->Size[0], this->Size[1], 1);
  image->GetPointData()->SetScalars(scalars);
  return true;
}

void vtkScatteringCapturePass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Superclass::ReleaseGraphicsResources(w);
  delete this->CopyQuad;
  this->CopyQuad = nullptr;
  // Deleted rather than released with @p w: they free themselves through their resource
  // callbacks, also after the window was finalized.
  this->Framebuffer = nullptr;
  this->ColorTexture = nullptr;
  this->DepthTexture = nullptr;
}

void vtkScatteringCapturePass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Size[0] << " x " << this->Size[1] << "\n";
}
