/**
 * @file Frame/StageTimer.h
 * @brief The time of each stage of a frame, by the wall clock (bracketed by glFinish) and by a
 * GL timer query (pss::gl::StageTimer). Internal to the passes.
 */
#ifndef pssFrameStageTimer_h
#define pssFrameStageTimer_h

#include <string>
#include <vector>

namespace pss
{
namespace gl
{

class StageTimer
{
public:
  /// Off: Begin and End measure nothing (and cost nothing).
  void SetEnabled(bool enabled) { this->Enabled = enabled; }
  /// Forgets the last frame's stages (their queries are reused).
  void Clear() { this->Stages.clear(); }
  void Begin(const std::string& name);
  void End();
  /// Reads the frame's timer queries (waits for them).
  void ReadQueries();

  int Count() const { return static_cast<int>(this->Stages.size()); }
  const char* Name(int i) const;
  double WallMilliseconds(int i) const;
  double QueryMilliseconds(int i) const;
  /// "timer query", or "wall clock" where the queries measured about nothing.
  const char* Kind() const;
  /// The stage's time as Kind() says.
  double Milliseconds(int i) const;

  /// Deletes the queries (only when @p contextCurrent: else they went with their context).
  void Release(bool contextCurrent);

private:
  struct Stage
  {
    std::string Name;
    double WallMilliseconds = 0.0;
    double QueryMilliseconds = 0.0;
    unsigned int Query = 0;
    double WallStart = 0.0;
  };
  bool Enabled = false;
  std::vector<Stage> Stages;
  std::vector<unsigned int> QueryPool;
};

} // namespace gl
} // namespace pss

#endif
