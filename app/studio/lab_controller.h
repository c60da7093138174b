#pragma once
// LabController: the Predicate Lab's case. It holds the case shown, makes every change one
// undo step (a new case resets the camera, an edit keeps it), shows the case in the view and
// in the Case and Verdicts docks, and owns the view's draggable handles (ends, ball, focus):
// a drag updates everything live and ends as one undo step. The window says when the lab
// is the stage shown (setActive) and frames, renders and steps on shown().

#include <QObject>
#include <QString>

#include <memory>

#include "vtp/geometry/predicate_case.h"

class QUndoStack;
class vtkRenderWindowInteractor;

namespace vtp {
class PredicateView;
}

namespace vtp::studio {

class CasePanel;
class VerdictPanel;

// Which point of the case a view handle moves.
enum class HandleRole { EndA, EndB, Ball, Focus };

class LabController : public QObject {
  Q_OBJECT

 public:
  LabController(PredicateView& view, vtkRenderWindowInteractor* interactor, CasePanel* casePanel,
                VerdictPanel* verdictPanel, QUndoStack* undo, QObject* parent);
  ~LabController() override;

  const PredicateCase& current() const { return case_; }
  // A new case (file, example, disagreement): one undo step, the camera reset.
  void load(const PredicateCase& c, const QString& undoText);
  // An edit of the current case: one undo step.
  void edit(const PredicateCase& c, const QString& undoText);
  // Shows c everywhere, no undo entry (the undo steps call this).
  void apply(const PredicateCase& c, bool resetCamera);
  // The handles are on only while the lab is shown (the focus's only with a focus).
  void setActive(bool shown);
  // A handle's drag (its observer calls this with VTK's interaction events).
  void handleMoved(HandleRole role, unsigned long event, const double position[3]);

 signals:
  // The case shown changed: a whole new state (`live` false: frame it when `resetCamera`,
  // render, step) or a drag's live update (`live` true: the docks and view are current).
  void shown(bool resetCamera, bool live);

 private:
  void showInDocks(const PredicateCase& c);

  struct Handles;
  PredicateView& view_;
  CasePanel* casePanel_;
  VerdictPanel* verdictPanel_;
  QUndoStack* undo_;
  PredicateCase case_;
  PredicateCase dragStart_;
  std::unique_ptr<Handles> handles_;
  bool active_ = true;
};

// The default case shown at start: overlapping disks with all four regions.
PredicateCase defaultCase();

}  // namespace vtp::studio
