#include "vtkScatteringColorRangePass.h"

#include "vtkInformation.h"
#include "vtkInformationDoubleKey.h"
#include "vtkInformationObjectBaseKey.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "Frame/DelegateTarget.h"
#include "GL/GLObjects.h"
#include "GL/ShaderSource.h"
#include "Frame/Parallel.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"


#include <algorithm>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkScatteringColorRangePass);
vtkCxxSetObjectMacro(vtkScatteringColorRangePass, DelegatePass, vtkRenderPass);
vtkCxxSetObjectMacro(vtkScatteringColorRangePass, Controller, vtkMultiProcessController);
vtkInformationKeyMacro(vtkScatteringColorRangePass, COLOR_SCALE, Double);
vtkInformationKeyMacro(vtkScatteringColorRangePass, SCENE_DEPTH, ObjectBase);

struct vtkScatteringColorRangePass::Resources
{
  // Float: the delegate's shaded values above 1 are what this pass exists to keep.
  pss::gl::DelegateTarget Scene{ GL_RGBA16F };
  pss::gl::ComputeProgram Largest;
  pss::gl::StorageBuffer LargestValue;
};

vtkScatteringColorRangePass::vtkScatteringColorRangePass()
  : GL(new Resources)
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkScatteringColorRangePass::~vtkScatteringColorRangePass()
{
  this->SetDelegatePass(nullptr);
  this->SetController(nullptr);
}

void vtkScatteringColorRangePass::Render(const vtkRenderState* s)
{
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  this->LastScale = 1.0;
  vtkRenderer* renderer = s->GetRenderer();
  renderer->GetInformation()->Remove(COLOR_SCALE());
  renderer->GetInformation()->Remove(SCENE_DEPTH());
  if (!this->DelegatePass)
  {
    vtkWarningMacro("no delegate pass: nothing to render");
    return;
  }
  const pss::gl::Capabilities caps = pss::gl::QueryCapabilities();
  const bool compute = caps.HasComputeShaders();
  if (!compute && !this->Warned)
  {
    vtkWarningMacro("OpenGL " << caps.Major << "." << caps.Minor
                              << " has no compute shaders (4.3): colours above 1 are clamped by "
                                 "the parallel compositing");
    this->Warned = true;
  }
  // The same decision on every rank: the process count, selection and the GL version.
  if (!pss::parallel::IsParallel(this->Controller) || renderer->GetSelector() || !compute)
  {
    this->DelegatePass->Render(s);
    this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
    return;
  }
  vtkOpenGLState* state =
    vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow())->GetState();
  pss::gl::DelegateTarget& scene = this->GL->Scene;
  // IceT cleared the framebuffer it reads; the target is this pass's own.
  this->NumberOfRenderedProps = scene.Render(s, this->DelegatePass, {}, true);
  const double local = this->LargestColor();
  const double largest = pss::parallel::Maximum(this->Controller, std::max(local, 0.0));
  this->LastScale = std::max(1.0, largest);
  if (this->ReduceDepth)
  {
    // ParaView clears the depth when it displays a blended composite: the scattering pass
    // takes this texture instead.
    pss::parallel::ReduceWindowDepthMinimum(this->Controller, scene.Depth(), scene.IsDepthStencil());
    renderer->GetInformation()->Set(SCENE_DEPTH(), scene.Depth());
  }
  const int* viewport = scene.GetLastViewport();
  vtkOpenGLState::ScopedglViewport viewportSaver(state);
  state->vtkglViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  scene.CopyToFramebuffer(false, float(1.0 / this->LastScale));
  renderer->GetInformation()->Set(COLOR_SCALE(), this->LastScale);
  vtkOpenGLCheckErrorMacro("failed after Render");
}

double vtkScatteringColorRangePass::LargestColor()
{
  Resources& gl = *this->GL;
  std::string error;
  if (!gl.Largest.Ready(pss::gl::ComputeSource("pssLargestColor.comp.glsl"), error))
  {
    if (!this->Warned)
    {
      vtkErrorMacro("could not build the shader that finds the largest colour:\n" << error);
      this->Warned = true;
    }
    return -1.0;
  }
  std::vector<float> value(1, 0.0f); // the bits of 0.0f are 0u, the atomic maximum's start
  gl.LargestValue.Upload(value);
  vtkTextureObject* color = gl.Scene.Color();
  gl.Largest.Use(color->GetContext());
  color->Activate();
  gl.Largest.SetInt("pssColor", color->GetTextureUnit());
  const int* viewport = gl.Scene.GetLastViewport();
  gl.Largest.SetIVec2("pssOrigin", viewport);
  gl.Largest.SetIVec2("pssSize", viewport + 2);
  gl.LargestValue.Bind(5);
  gl.Largest.Dispatch2D(viewport[2], viewport[3], 16);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  color->Deactivate();
  gl.LargestValue.Read(value); // the shader's uint is the float's bit pattern
  return double(value[0]);
}

void vtkScatteringColorRangePass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Superclass::ReleaseGraphicsResources(w);
  if (this->DelegatePass)
  {
    this->DelegatePass->ReleaseGraphicsResources(w);
  }
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(w);
  Resources& gl = *this->GL;
  gl.Scene.Release();
  if (window && window->IsCurrent())
  {
    gl.Largest.Release();
    gl.LargestValue.Release();
  }
  else
  {
    gl.Largest.Abandon();
    gl.LargestValue.Abandon();
  }
}

void vtkScatteringColorRangePass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LastScale: " << this->LastScale << "\n";
  os << indent << "ReduceDepth: " << this->ReduceDepth << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "DelegatePass: " << this->DelegatePass << "\n";
}
