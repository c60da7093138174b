#include "lab_controller.h"

#include <QUndoStack>

#include <vtkCommand.h>
#include <vtkHandleWidget.h>
#include <vtkPointHandleRepresentation3D.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkSmartPointer.h>

#include <cmath>
#include <vector>

#include "case_panel.h"
#include "verdict_panel.h"
#include "vtp/widgets/color.h"
#include "vtp/widgets/predicate_view.h"

namespace vtp::studio {

namespace {

// One undo step: the whole case before and after.
class SetCaseCommand : public QUndoCommand {
 public:
  SetCaseCommand(LabController* lab, PredicateCase before, PredicateCase after, const QString& text,
                 bool resetCamera)
      : QUndoCommand(text),
        lab_(lab),
        before_(std::move(before)),
        after_(std::move(after)),
        resetCamera_(resetCamera) {}
  void undo() override { lab_->apply(before_, resetCamera_); }
  void redo() override { lab_->apply(after_, resetCamera_); }

 private:
  LabController* lab_;
  PredicateCase before_;
  PredicateCase after_;
  bool resetCamera_;
};

// Forwards a handle widget's interaction events to the lab.
class HandleObserver : public vtkCommand {
 public:
  static HandleObserver* New() { return new HandleObserver; }
  void Execute(vtkObject* caller, unsigned long event, void*) override {
    auto* w = vtkHandleWidget::SafeDownCast(caller);
    if (!w || !lab) return;
    double p[3];
    w->GetHandleRepresentation()->GetWorldPosition(p);
    lab->handleMoved(role, event, p);
  }
  LabController* lab = nullptr;
  HandleRole role = HandleRole::Ball;
};

Vec3 handlePosition(const PredicateCase& c, HandleRole role) {
  switch (role) {
    case HandleRole::EndA:
      return c.kind == CaseKind::CircleCircle ? c.diskA.center : c.pointA;
    case HandleRole::EndB:
      return c.kind == CaseKind::PointCircle || c.kind == CaseKind::CircleCircle ? c.diskB.center
                                                                                 : c.pointB;
    case HandleRole::Ball:
      return c.kind == CaseKind::SegmentFrustum && !c.balls.empty() ? c.balls.front().center
                                                                    : c.ball.center;
    case HandleRole::Focus:
      return c.focus.value_or(Vec3{});
  }
  return {};
}

void setHandlePosition(PredicateCase& c, HandleRole role, const Vec3& p) {
  switch (role) {
    case HandleRole::EndA:
      c.pointA = p;
      c.diskA.center = p;
      break;
    case HandleRole::EndB:
      c.pointB = p;
      c.diskB.center = p;
      break;
    case HandleRole::Ball:
      if (c.kind == CaseKind::SegmentFrustum && !c.balls.empty())
        c.balls.front().center = p;
      else
        c.ball.center = p;
      break;
    case HandleRole::Focus:
      c.focus = p;
      break;
  }
}

const char* roleName(HandleRole r) {
  switch (r) {
    case HandleRole::EndA:
      return "end A";
    case HandleRole::EndB:
      return "end B";
    case HandleRole::Ball:
      return "the ball";
    case HandleRole::Focus:
      return "the focus";
  }
  return "";
}

}  // namespace

struct LabController::Handles {
  struct Handle {
    HandleRole role;
    vtkSmartPointer<vtkHandleWidget> widget;
    vtkSmartPointer<vtkPointHandleRepresentation3D> rep;
    vtkSmartPointer<HandleObserver> observer;
  };
  std::vector<Handle> all;
};

PredicateCase defaultCase() {
  PredicateCase c;
  c.id = "lab";
  c.kind = CaseKind::CircleCircle;
  const double s = std::sqrt(0.5);
  c.diskA = {{-0.4, 0.0, 0.0}, {s, 0.0, s}, 1.0};
  c.diskB = {{0.4, 0.0, 0.0}, {s, 0.0, -s}, 1.0};
  c.pointA = c.diskA.center;
  c.pointB = c.diskB.center;
  c.ball = {{0.0, 0.9, 0.4}, 0.25};
  return c;
}

LabController::LabController(PredicateView& view, vtkRenderWindowInteractor* interactor,
                             CasePanel* casePanel, VerdictPanel* verdictPanel, QUndoStack* undo,
                             QObject* parent)
    : QObject(parent),
      view_(view),
      casePanel_(casePanel),
      verdictPanel_(verdictPanel),
      undo_(undo),
      handles_(std::make_unique<Handles>()) {
  // Handles for the draggable points; colours say what they move.
  const std::pair<HandleRole, Color> roles[] = {{HandleRole::EndA, palette::kDisk},
                                                {HandleRole::EndB, palette::kDisk},
                                                {HandleRole::Ball, palette::kBall},
                                                {HandleRole::Focus, palette::kFocus}};
  for (const auto& [role, color] : roles) {
    Handles::Handle h{role, vtkSmartPointer<vtkHandleWidget>::New(),
                      vtkSmartPointer<vtkPointHandleRepresentation3D>::New(),
                      vtkSmartPointer<HandleObserver>::New()};
    h.rep->AllOff();
    h.rep->SetHandleSize(36);
    h.rep->GetProperty()->SetColor(color.r, color.g, color.b);
    h.rep->GetProperty()->SetLineWidth(2.0);
    h.rep->GetSelectedProperty()->SetColor(palette::kHighlight.r, palette::kHighlight.g,
                                           palette::kHighlight.b);
    h.widget->SetInteractor(interactor);
    h.widget->SetCurrentRenderer(view_.renderer());
    h.widget->SetRepresentation(h.rep);
    h.observer->lab = this;
    h.observer->role = role;
    for (unsigned long e : {vtkCommand::StartInteractionEvent, vtkCommand::InteractionEvent,
                            vtkCommand::EndInteractionEvent})
      h.widget->AddObserver(e, h.observer);
    handles_->all.push_back(h);
  }
}

LabController::~LabController() {
  for (auto& h : handles_->all) {
    h.widget->EnabledOff();
    h.widget->RemoveAllObservers();
  }
}

void LabController::load(const PredicateCase& c, const QString& undoText) {
  undo_->push(new SetCaseCommand(this, case_, c, undoText, true));
}

void LabController::edit(const PredicateCase& c, const QString& undoText) {
  undo_->push(new SetCaseCommand(this, case_, c, undoText, false));
}

void LabController::showInDocks(const PredicateCase& c) {
  casePanel_->setCase(c);
  verdictPanel_->showResult(view_.result(), view_.trace(), view_.step());
  verdictPanel_->showClaims(c, view_.result());
}

void LabController::apply(const PredicateCase& c, bool resetCamera) {
  case_ = c;
  view_.setCase(c);
  showInDocks(c);
  setActive(active_);
  emit shown(resetCamera, false);
}

void LabController::setActive(bool shown) {
  active_ = shown;
  for (auto& h : handles_->all) {
    const bool on = shown && (h.role != HandleRole::Focus || case_.focus.has_value());
    const Vec3 p = handlePosition(case_, h.role);
    double pos[3] = {p.x, p.y, p.z};
    h.rep->SetWorldPosition(pos);
    h.rep->SetPlaceFactor(1.0);
    h.widget->SetEnabled(on ? 1 : 0);
  }
}

void LabController::handleMoved(HandleRole role, unsigned long event, const double position[3]) {
  if (event == vtkCommand::StartInteractionEvent) {
    dragStart_ = case_;
    return;
  }
  PredicateCase c = case_;
  setHandlePosition(c, role, {position[0], position[1], position[2]});
  if (event == vtkCommand::InteractionEvent) {
    // Live update while dragging; one undo step at the end.
    case_ = c;
    view_.setCase(c);
    showInDocks(c);
    emit shown(false, true);
    return;
  }
  if (event == vtkCommand::EndInteractionEvent) {
    case_ = dragStart_;
    edit(c, QString("Move ") + roleName(role));
  }
}

}  // namespace vtp::studio
