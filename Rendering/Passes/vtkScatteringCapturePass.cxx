#include "vtkScatteringCapturePass.h"

#include "Frame/DelegateTarget.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtk_glew.h"

#include <algorithm>

vtkStandardNewMacro(vtkScatteringCapturePass);

vtkScatteringCapturePass::vtkScatteringCapturePass()
  : Target(new pss::gl::DelegateTarget(GL_RGBA32F))
{
  this->Color->SetNumberOfComponents(4);
  this->Color->SetName("Color");
  this->Depth->SetName("Depth");
}

vtkScatteringCapturePass::~vtkScatteringCapturePass() = default;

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
  const int* viewport = this->Target->GetLastViewport(); // set by Render before whileBound
  this->NumberOfRenderedProps = this->Target->Render(s, this->DelegatePass, [&] {
    const int x = viewport[0], y = viewport[1], w = viewport[2], h = viewport[3];
    this->Size[0] = w;
    this->Size[1] = h;
    this->Color->SetNumberOfTuples(vtkIdType(w) * h);
    this->Depth->SetNumberOfTuples(vtkIdType(w) * h);
    state->vtkglPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, w, h, GL_RGBA, GL_FLOAT, this->Color->GetPointer(0));
    glReadPixels(x, y, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, this->Depth->GetPointer(0));
    this->Color->Modified();
    this->Depth->Modified();
  });
  // Show what was captured: colour and depth to the framebuffer this pass was called with.
  state->vtkglViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  state->vtkglScissor(viewport[0], viewport[1], viewport[2], viewport[3]);
  this->Target->CopyToFramebuffer(false);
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
  this->Target->Release();
}

void vtkScatteringCapturePass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Size: " << this->Size[0] << " x " << this->Size[1] << "\n";
}
