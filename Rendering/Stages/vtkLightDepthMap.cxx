#include "Stages/vtkLightDepthMap.h"

#include "vtkCamera.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpaquePass.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkProp.h"
#include "vtkPropCollection.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "Frame/Parallel.h"
#include "Stages/vtkScatteringVolumeShadow.h"
#include "vtkActor.h"
#include "vtkVolume.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <vector>

vtkStandardNewMacro(vtkLightDepthMap);

vtkLightDepthMap::vtkLightDepthMap()
{
  // View transform identity: the explicit projection carries the whole world-to-clip matrix.
  this->LightCamera->SetPosition(0, 0, 0);
  this->LightCamera->SetFocalPoint(0, 0, -1);
  this->LightCamera->SetViewUp(0, 1, 0);
  this->LightCamera->UseExplicitProjectionTransformMatrixOn();
}

vtkLightDepthMap::~vtkLightDepthMap() = default;

int vtkLightDepthMap::Render(
  vtkRenderer* renderer, const glm::dmat4& worldToClip, int width, int height, bool drawProps)
{
  vtkOpenGLClearErrorMacro();
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();

  if (!this->DepthTexture)
  {
    this->DepthTexture = vtkSmartPointer<vtkTextureObject>::New();
    this->DepthTexture->SetContext(window);
    this->DepthTexture->SetMinificationFilter(vtkTextureObject::Nearest);
    this->DepthTexture->SetMagnificationFilter(vtkTextureObject::Nearest);
    this->DepthTexture->SetWrapS(vtkTextureObject::ClampToEdge);
    this->DepthTexture->SetWrapT(vtkTextureObject::ClampToEdge);
    this->DepthTexture->AllocateDepth(width, height, vtkTextureObject::Float32);
    this->Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->Framebuffer->SetContext(window);
  }
  this->DepthTexture->Resize(width, height);

  vtkNew<vtkMatrix4x4> projection; // vtkMatrix4x4 is row-major, glm column-major
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      projection->SetElement(r, c, worldToClip[c][r]);
    }
  }
  this->LightCamera->SetExplicitProjectionTransformMatrix(projection);

  // Every visible prop can cast a shadow into the view, culled or not; a volume through its
  // caster, an opaque surface drawn in its place.
  std::vector<vtkProp*> props;
  vtkCollectionSimpleIterator it;
  vtkPropCollection* viewProps = renderer->GetViewProps();
  viewProps->InitTraversal(it);
  while (vtkProp* p = viewProps->GetNextProp(it))
  {
    if (!p->GetVisibility())
    {
      continue;
    }
    if (auto* volume = vtkVolume::SafeDownCast(p))
    {
      if (vtkActor* caster = this->VolumeShadow ? this->VolumeShadow->GetCaster(volume) : nullptr)
      {
        props.push_back(caster);
      }
      continue;
    }
    props.push_back(p);
  }

  vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglColorMask colorMask(state);
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglViewport viewport(state);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglDisable(GL_BLEND);
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  // GL_DEPTH_CLAMP is not in VTK's state cache: set and restore it here.
  const GLboolean depthClamp = glIsEnabled(GL_DEPTH_CLAMP);
  glEnable(GL_DEPTH_CLAMP);

  this->Framebuffer->SaveCurrentBindingsAndBuffers();
  this->Framebuffer->Bind();
  this->Framebuffer->AddDepthAttachment(this->DepthTexture);
  this->Framebuffer->DeactivateDrawBuffers();
  this->Framebuffer->StartNonOrtho(width, height);
  state->vtkglViewport(0, 0, width, height);
  state->vtkglClearDepth(1.0);
  state->vtkglClear(GL_DEPTH_BUFFER_BIT);

  int rendered = 0;
  if (drawProps && !props.empty())
  {
    // As vtkShadowMapBakerPass does: draw the props through a camera of our own, and keep VTK
    // from creating a headlight for it meanwhile.
    vtkSmartPointer<vtkCamera> viewCamera = renderer->GetActiveCamera();
    const vtkTypeBool autoLight = renderer->GetAutomaticLightCreation();
    renderer->SetAutomaticLightCreation(false);
    renderer->SetActiveCamera(this->LightCamera);
    vtkRenderState propsState(renderer);
    propsState.SetPropArrayAndCount(props.data(), static_cast<int>(props.size()));
    propsState.SetFrameBuffer(this->Framebuffer);
    this->Opaque->Render(&propsState);
    rendered = this->Opaque->GetNumberOfRenderedProps();
    renderer->SetActiveCamera(viewCamera);
    renderer->SetAutomaticLightCreation(autoLight);
    // The props' shader programs cache their lighting uniforms (light directions in view
    // coordinates) by time stamp (vtkOpenGLRenderer::UpdateLightingUniforms): drawn through
    // the light camera they may now hold its view of the lights, and a view camera older than
    // it would not refresh them. A modified light collection makes the next frame's lights
    // pass refresh them for the view camera.
    renderer->GetLights()->Modified();
  }

  this->Framebuffer->UnBind();
  this->Framebuffer->RestorePreviousBindingsAndBuffers();
  if (!depthClamp)
  {
    glDisable(GL_DEPTH_CLAMP);
  }
  if (drawProps)
  {
    // Under MPI each rank drew its own pieces: the map of all of them is the minimum
    // (collective; every rank gets here alike, since drawProps and the decision to render
    // come from global bounds and a global change count, Frame/Parallel.h).
    this->ReducedBytes = pss::parallel::ReduceDepthMinimum(this->Controller, this->DepthTexture);
  }
  vtkOpenGLCheckErrorMacro("failed after rendering the light depth map");
  return rendered;
}

void vtkLightDepthMap::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Opaque->ReleaseGraphicsResources(window);
  // Deleted, not released with the window: they free themselves through their resource
  // callbacks, also when the window has been finalized before (ParaView's view teardown).
  this->Framebuffer = nullptr;
  this->DepthTexture = nullptr;
}

void vtkLightDepthMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DepthTexture: " << (this->DepthTexture ? "allocated" : "(none)") << "\n";
}
