#pragma once
// TimelineScrub: click and drag on the camera stage's timeline strip (PlanView) seeks the
// flight. Observes the interactor's left button and mouse moves ahead of the interactor
// style (higher priority) and swallows the events that land on the strip, so the camera does
// not orbit while scrubbing. Use from the GUI thread; removes its observers when destroyed.

#include <functional>

#include <vtkNew.h>

class vtkCallbackCommand;
class vtkObject;
class vtkRenderWindowInteractor;

namespace vtp::studio {

class TimelineScrub {
 public:
  // frameAt(x, y): the frame under a display point, -1 off the strip; seek(frame).
  TimelineScrub(vtkRenderWindowInteractor* interactor, std::function<int(int, int)> frameAt,
                std::function<void(int)> seek);
  ~TimelineScrub();
  TimelineScrub(const TimelineScrub&) = delete;
  TimelineScrub& operator=(const TimelineScrub&) = delete;

  bool scrubbing() const { return scrubbing_; }

 private:
  static void onEvent(vtkObject* caller, unsigned long event, void* self, void*);
  vtkRenderWindowInteractor* interactor_;
  std::function<int(int, int)> frameAt_;
  std::function<void(int)> seek_;
  vtkNew<vtkCallbackCommand> command_;
  bool scrubbing_ = false;
};

}  // namespace vtp::studio
