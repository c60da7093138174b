#include "timeline_scrub.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkRenderWindowInteractor.h>

namespace vtp::studio {

TimelineScrub::TimelineScrub(vtkRenderWindowInteractor* interactor,
                             std::function<int(int, int)> frameAt, std::function<void(int)> seek)
    : interactor_(interactor), frameAt_(std::move(frameAt)), seek_(std::move(seek)) {
  command_->SetCallback(&TimelineScrub::onEvent);
  command_->SetClientData(this);
  // Ahead of the interactor style (priority 0) and the handle widgets (0.5).
  for (unsigned long e : {vtkCommand::LeftButtonPressEvent, vtkCommand::MouseMoveEvent,
                          vtkCommand::LeftButtonReleaseEvent})
    interactor_->AddObserver(e, command_, 1.0f);
}

TimelineScrub::~TimelineScrub() {
  interactor_->RemoveObserver(command_);
}

void TimelineScrub::onEvent(vtkObject*, unsigned long event, void* self, void*) {
  auto* s = static_cast<TimelineScrub*>(self);
  const int* p = s->interactor_->GetEventPosition();
  if (event == vtkCommand::LeftButtonPressEvent) {
    const int frame = s->frameAt_(p[0], p[1]);
    if (frame < 0) return;
    s->scrubbing_ = true;
    s->command_->AbortFlagOn();
    s->seek_(frame);
  } else if (event == vtkCommand::MouseMoveEvent && s->scrubbing_) {
    s->command_->AbortFlagOn();
    // Off the strip, the last frame sought stays.
    const int frame = s->frameAt_(p[0], p[1]);
    if (frame >= 0) s->seek_(frame);
  } else if (event == vtkCommand::LeftButtonReleaseEvent && s->scrubbing_) {
    s->scrubbing_ = false;
    s->command_->AbortFlagOn();
  }
}

}  // namespace vtp::studio
