// A counter of VTK error and warning events, for tests that assert what a class reports.
#ifndef pssTestEvents_h
#define pssTestEvents_h

#include "vtkCommand.h"

#include <string>

namespace pss
{
namespace test
{

/// Counts the error and warning events of the objects it observes.
class EventCounter : public vtkCommand
{
public:
  static EventCounter* New() { return new EventCounter; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings)++;
    this->Last = data ? static_cast<const char*>(data) : "";
  }
  void Observe(vtkObject* o)
  {
    o->AddObserver(vtkCommand::ErrorEvent, this);
    o->AddObserver(vtkCommand::WarningEvent, this);
  }
  int Errors = 0;
  int Warnings = 0;
  std::string Last;
};

} // namespace test
} // namespace pss

#endif
