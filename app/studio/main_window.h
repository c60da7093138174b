#pragma once
// MainWindow of vtp-studio: the 3D view (PredicateView on a QVTKOpenGLNativeWidget) with
// draggable handles, the case panel and the verdict panel as docks, menus (File, Edit
// with undo/redo, Examples from datasets/predicate/, Tools with "Find a disagreement"),
// and a status bar with the verdicts. Every edit goes through one QUndoStack.

#include <QMainWindow>

#include <memory>
#include <vector>

#include "vtp/geometry/predicate_case.h"

class QUndoStack;
class QVTKOpenGLNativeWidget;
class QMenu;

namespace vtp {
class PredicateView;
}

namespace vtp::studio {

class CasePanel;
class VerdictPanel;
struct ViewHandles;

// Which point of the case a view handle moves.
enum class HandleRole { EndA, EndB, Ball, Focus };

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // File operations; on error a message box (or, when quiet, lastError()) and false.
  bool openCaseFile(const QString& path, const QString& caseId = {});
  bool saveCaseFile(const QString& path);
  bool exportScreenshot(const QString& path);

  // A new case (file, example, disagreement): undoable, resets the camera.
  void loadCase(const PredicateCase& c, const QString& undoText);
  // An edit of the current case: undoable.
  void editCase(const PredicateCase& c, const QString& undoText);
  // Shows c everywhere, no undo entry (the undo commands call this).
  void applyCase(const PredicateCase& c, bool resetCamera);

  void setStep(int step);
  int step() const;
  const PredicateCase& currentCase() const { return case_; }

  // For tests and tools.
  CasePanel* casePanel() const { return casePanel_; }
  VerdictPanel* verdictPanel() const { return verdictPanel_; }
  QVTKOpenGLNativeWidget* viewWidget() const { return vtkWidget_; }
  PredicateView& predicateView() const { return *view_; }
  QUndoStack* undoStack() const { return undo_; }
  QImage grabView();
  // Errors go to lastError() and the status bar instead of message boxes.
  void setQuiet(bool quiet) { quiet_ = quiet; }
  const QString& lastError() const { return lastError_; }

  // Handle drags (called by the handle observers).
  void handleMoved(HandleRole role, unsigned long event, const double position[3]);

 private:
  void buildMenus();
  void buildExamplesMenu(QMenu* menu);
  void openDialog();
  void saveDialog();
  void exportDialog();
  void findDisagreementDialog();
  void showError(const QString& title, const QString& text);
  void updateHandles();
  void render();

  PredicateCase case_;
  PredicateCase dragStart_;
  std::unique_ptr<PredicateView> view_;
  std::unique_ptr<ViewHandles> handles_;
  QVTKOpenGLNativeWidget* vtkWidget_ = nullptr;
  CasePanel* casePanel_ = nullptr;
  VerdictPanel* verdictPanel_ = nullptr;
  QUndoStack* undo_ = nullptr;
  QString currentPath_;
  QString lastError_;
  bool quiet_ = false;
};

// The folder of the example cases (datasets/predicate): $VTP_DATASETS/predicate when set,
// else the source tree's.
QString examplesFolder();

// The default case shown at start: overlapping disks with all four regions.
PredicateCase defaultCase();

}  // namespace vtp::studio
