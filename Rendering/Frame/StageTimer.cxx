#include "Frame/StageTimer.h"

#include "vtk_glew.h"

#include <algorithm>
#include <chrono>

namespace pss
{
namespace gl
{
namespace
{
double NowMilliseconds()
{
  return std::chrono::duration<double, std::milli>(
    std::chrono::steady_clock::now().time_since_epoch())
    .count();
}
}

void StageTimer::Begin(const std::string& name)
{
  if (!this->Enabled)
  {
    return;
  }
  Stage stage;
  stage.Name = name;
  if (this->QueryPool.size() <= this->Stages.size())
  {
    GLuint q = 0;
    glGenQueries(1, &q);
    this->QueryPool.push_back(q);
  }
  stage.Query = this->QueryPool[this->Stages.size()];
  glFinish();
  stage.WallStart = NowMilliseconds();
  glBeginQuery(GL_TIME_ELAPSED, stage.Query);
  this->Stages.push_back(stage);
}

void StageTimer::End()
{
  if (!this->Enabled || this->Stages.empty())
  {
    return;
  }
  glEndQuery(GL_TIME_ELAPSED);
  glFinish();
  this->Stages.back().WallMilliseconds = NowMilliseconds() - this->Stages.back().WallStart;
}

void StageTimer::ReadQueries()
{
  for (Stage& stage : this->Stages)
  {
    GLuint64 ns = 0;
    glGetQueryObjectui64v(stage.Query, GL_QUERY_RESULT, &ns);
    stage.QueryMilliseconds = 1e-6 * double(ns);
  }
}

const char* StageTimer::Name(int i) const
{
  return i >= 0 && i < this->Count() ? this->Stages[i].Name.c_str() : nullptr;
}

double StageTimer::WallMilliseconds(int i) const
{
  return i >= 0 && i < this->Count() ? this->Stages[i].WallMilliseconds : 0.0;
}

double StageTimer::QueryMilliseconds(int i) const
{
  return i >= 0 && i < this->Count() ? this->Stages[i].QueryMilliseconds : 0.0;
}

const char* StageTimer::Kind() const
{
  // A timer query that reads about 0 while the wall clock measured the stage measures
  // nothing (Mesa llvmpipe runs compute synchronously, outside its queries); one that reads
  // more than the wall clock, which brackets the stage with glFinish, was broken by a query of
  // VTK's own inside it (the GPU volume mapper's in the scene stage read 44,506 s, a
  // timestamp). Trust the queries only when every stage's lies between the two.
  const bool queries = !this->Stages.empty() &&
    std::all_of(this->Stages.begin(), this->Stages.end(), [](const Stage& s) {
      return s.QueryMilliseconds >= 0.05 * s.WallMilliseconds &&
        s.QueryMilliseconds <= 1.05 * s.WallMilliseconds + 0.5;
    });
  return queries ? "timer query" : "wall clock";
}

double StageTimer::Milliseconds(int i) const
{
  if (i < 0 || i >= this->Count())
  {
    return 0.0;
  }
  return std::string(this->Kind()) == "timer query" ? this->Stages[i].QueryMilliseconds
                                                     : this->Stages[i].WallMilliseconds;
}

void StageTimer::Release(bool contextCurrent)
{
  if (!this->QueryPool.empty() && contextCurrent)
  {
    glDeleteQueries(static_cast<GLsizei>(this->QueryPool.size()), this->QueryPool.data());
  }
  this->QueryPool.clear();
  this->Stages.clear();
}

} // namespace gl
} // namespace pss
