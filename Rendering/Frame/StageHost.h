// What a stage object asks of the pass that runs it (pss::gl::StageHost): its context, its
// timer, its warnings and errors. Internal to the passes; C++ only.
#ifndef pssFrameStageHost_h
#define pssFrameStageHost_h

#include <string>

class vtkOpenGLRenderWindow;

namespace pss
{
namespace gl
{
struct FrameInput;

class StageHost
{
public:
  virtual ~StageHost() = default;
  virtual vtkOpenGLRenderWindow* Context() = 0;
  /// Brackets a stage for the frame's timing; a further light's is named "light N name".
  virtual void BeginStage(const char* name) = 0;
  virtual void EndStage() = 0;
  /// @p size, or the largest texture this OpenGL makes where that is smaller (one warning
  /// naming @p what).
  virtual int ClampTextureSize(const char* what, int size, const FrameInput& frame) = 0;
  /// A warning, once until a parameter of the pass changes (@p key for varying messages).
  virtual void WarnOnce(const std::string& message, const char* key = nullptr) = 0;
  /// An error, reported by the pass (vtkErrorMacro); ErrorOnce as WarnOnce warns.
  virtual void Error(const std::string& message) = 0;
  virtual void ErrorOnce(const std::string& message, const std::string& key) = 0;
};

} // namespace gl
} // namespace pss

#endif
