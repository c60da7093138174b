#pragma once
// MainWindow of vtp-studio. One 3D view (a QVTKOpenGLNativeWidget) shows either the
// Predicate Lab (stage `predicate`: PredicateView with draggable handles, the case and
// verdict docks, undo/redo) or a roadmap stage (`scene`, `spheres`, `portals`, `graph`,
// `visibility`: RoadmapView with the roadmap parameters, inspector and layer docks) or a
// plan stage (`search`, `obstacles`, `cones`, `smoothing`, `camera`: PlanView over the
// roadmap view, the Plan dock, handles for focus, start, goal and obstacles, live replans;
// compare mode replaces the view by two plans side by side, setCompareMode). A
// stage bar selects the stage and plays its steps. Menus: File (cases, scenes, scenarios,
// roadmaps, recent files, screenshots), Edit, Scenes (procedural scenes and the scenarios
// of datasets/scenarios/), Examples, Tools, View. Files can be dropped on the window.
// The window keeps the layout, the menus and the docks in step; the work is its
// controllers': LabController (the lab's case, undo, handles), DocumentController (the scene
// shown, bookmarks, recent files), BuildController (roadmap builds with progress and Cancel),
// StageController (stage and step, which view shows them), CompareController (compare
// mode) and PlanController (queries, live replans). Its definitions are split by concern:
// main_window.cpp (layout, menus), main_window_lab.cpp, main_window_documents.cpp,
// main_window_roadmap.cpp, main_window_stages.cpp and main_window_plan.cpp.

#include <QByteArray>
#include <QMainWindow>
#include <QPoint>
#include <QStringList>

#include <memory>
#include <optional>
#include <vector>

#include "lab_controller.h"
#include "scene_document.h"
#include "vtp/geometry/predicate_case.h"
#include "vtp/io/scenario.h"
#include "vtp/widgets/roadmap_view.h"

class QDockWidget;
class QDragEnterEvent;
class QDropEvent;
class QPlainTextEdit;
class QProgressDialog;
class QSettings;
class QStackedWidget;
class QTimer;
class QTextBrowser;
class QAction;
class QUndoGroup;
class QUndoStack;
class QVTKOpenGLNativeWidget;
class QMenu;

namespace vtp {
class PredicateView;
struct PlanRecords;
}  // namespace vtp

namespace vtp::studio {

class CasePanel;
class CompareController;
class DocumentController;
class StageController;
class CompareWidget;
class PlanController;
class PlanPanel;
struct PlanQueryState;
class PlotPanel;
class VerdictPanel;
class BuildController;
class RoadmapPanel;
class StageBar;
class TimelineScrub;
class LabController;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // File operations; on error a message box (or, when quiet, lastError()) and false.
  bool openCaseFile(const QString& path, const QString& caseId = {});
  bool saveCaseFile(const QString& path);
  bool exportScreenshot(const QString& path);
  // The current stage's steps from, from + by, ... to as FOLDER/STAGE_0042.png, with a
  // progress dialog (Cancel stops); the step shown is restored. Returns the images written.
  int exportStageImages(const QString& folder, int from, int to, int by = 1);
  // The same steps as one video (Ogg Theora, .ogv) at fps frames per second (0: the stage's
  // own rate, the camera stage's real time, else 10), with a progress dialog (Cancel leaves
  // no file). Returns the frames written (0 when cancelled or on an error, with a message).
  int exportStageVideo(const QString& path, int from, int to, int by = 1, int fps = 0);

  // A new case (file, example, disagreement): undoable, resets the camera.
  void loadCase(const PredicateCase& c, const QString& undoText);
  // An edit of the current case: undoable.
  void editCase(const PredicateCase& c, const QString& undoText);
  // Shows c everywhere, no undo entry (the undo commands call this).
  void applyCase(const PredicateCase& c, bool resetCamera);
  // A plan edit done (query and obstacles now as the Plan dock shows them): one undo step
  // back to `before`. Undoing it after another scene was opened does nothing (and drops it).
  void recordPlanEdit(const QString& text, const PlanQueryState& before);
  // Sets the plan's query and obstacles, no undo entry (the undo commands call this); false
  // when a scene other than document `generation` is open now.
  bool applyPlanState(const PlanQueryState& s, int generation);
  int documentGeneration() const;

  // The current stage's step (the thesis step in the predicate stage).
  void setStep(int step);
  int step() const;
  // The step a plan stage shows when its next plan arrives, once (--step N at start-up: the
  // plan is computed after the window opens, and a new plan showed its stage's end). Call it
  // after setStage: a change of stage forgets it.
  void setStepOfNextPlan(int step) { stepOfNextPlan_ = step; }

  // Stages: "predicate", a roadmap stage or a plan stage (SPEC 7 names).
  void setStage(const QString& name);
  const QString& stage() const;

  // Scenes, scenarios and roadmaps; on error a message box (or, when quiet, lastError())
  // and false. A new scene clears the roadmap and shows the `scene` stage.
  bool openSceneFile(const QString& path);
  // The mesh opened again with the up axis the Roadmap dock's notice names (a floor plan
  // standing on its side); false when there is none or it cannot be read.
  bool turnSceneUp();
  // Where the export dialogs start: the last export's folder (QSettings), else the home
  // folder; rememberExportFolder keeps the folder of `path` (a file, or a folder ending "/").
  QString exportFolder() const;
  void rememberExportFolder(const QString& path);
  bool openProceduralScene(const QString& name, std::uint64_t seed = 1);
  bool openScenarioFile(const QString& path);
  bool saveScenarioFile(const QString& path);
  bool openRoadmapFile(const QString& path);
  bool saveRoadmapFile(const QString& path);
  // By content: a roadmap file (magic), a JSON scenario or predicate cases, else a mesh.
  bool openAnyFile(const QString& path);

  // Builds the current scene's roadmap with the panel's parameters on a worker thread;
  // false (with a message) when there is no scene, the parameters are bad or a build runs.
  bool startBuild();
  void cancelBuild();
  bool isBuilding() const;
  void setRoadmap(std::shared_ptr<const Roadmap> map);
  const std::shared_ptr<const Roadmap>& roadmap() const { return roadmap_; }
  const SceneDocument& document() const;

  // Picks at a display point of the view (VTK pixels, origin bottom left), shows it in
  // the inspector; in the visibility stage a picked sphere becomes the source.
  RoadmapPick pickAt(int x, int y);
  QStringList recentFiles() const;
  const PredicateCase& currentCase() const;

  // For tests and tools.
  CasePanel* casePanel() const { return casePanel_; }
  VerdictPanel* verdictPanel() const { return verdictPanel_; }
  QVTKOpenGLNativeWidget* viewWidget() const { return vtkWidget_; }
  PredicateView& predicateView() const { return *view_; }
  RoadmapView& roadmapView() const { return *roadmapView_; }
  RoadmapPanel* roadmapPanel() const { return roadmapPanel_; }
  StageBar* stageBar() const { return stageBar_; }
  PlanController* planController() const { return planController_; }
  PlanPanel* planPanel() const { return planPanel_; }
  PlotPanel* plotPanel() const { return plotPanel_; }
  // The obstacles stage's shown edge test as a case in the Predicate Lab; false (with a
  // message) when there is none.
  bool openEdgeTestInLab();
  // Compare mode (plan stages): the central view becomes plan A and plan B of the last
  // comparison side by side (CompareWidget), the stage bar steps both; leaving it (button,
  // Esc, View > Compare mode, or any non-plan stage) shows the single view again with the
  // camera as it was orbited. Entering needs a comparison (Plan dock > Compare): false
  // without one, or outside the plan stages.
  bool setCompareMode(bool on);
  bool compareMode() const;
  CompareWidget* compareWidget() const;
  bool isPlanStage() const;
  QProgressDialog* progressDialog() const;
  QPlainTextEdit* inspector() const { return inspector_; }
  // The Explain dock's text (HTML): the current step of the stage shown, in words.
  QTextBrowser* explainPanel() const { return explain_; }
  // The undo history of what the window shows: the Predicate Lab's cases in the `predicate`
  // stage, the scene's edits (plan query, obstacles, roadmap parameters) in the others.
  // Edit > Undo and Ctrl+Z act on it; the other history waits for its stages.
  QUndoStack* undoStack() const;
  QUndoStack* labUndoStack() const { return labUndo_; }
  QUndoStack* sceneUndoStack() const { return sceneUndo_; }
  // Camera bookmarks of the scene stages (View > Camera > Bookmarks; Alt+1 to Alt+9 go to
  // the first nine), saved with the scenario. addBookmark keeps the roadmap view's camera
  // under `name` (replacing a bookmark of that name); false, with a message, in the
  // Predicate Lab or for a name the scenario format refuses.
  bool addBookmark(const QString& name);
  bool goToBookmark(const QString& name);
  const std::vector<ScenarioBookmark>& bookmarks() const;
  // Presentation mode (View menu, F5): texts in the view and the docks 1.4 times larger, a
  // black background behind the scene.
  void setPresentationMode(bool on);
  bool presentationMode() const;
  static constexpr double kPresentationScale = 1.4;
  // Widens the visible side docks to their panels (no horizontal scrolling), each to at
  // most a third of the window.
  void fitSideDocks();
  QImage grabView();
  // Errors go to lastError() and the status bar instead of message boxes.
  void setQuiet(bool quiet) { quiet_ = quiet; }
  const QString& lastError() const { return lastError_; }

 protected:
  // Clicks on the 3D view (press and release within 3 px) pick: seen here, before VTK's
  // trackball style grabs the mouse and swallows the release.
  bool eventFilter(QObject* watched, QEvent* event) override;
  // A window made larger again widens the side docks to their panels (fitSideDocks, once
  // the resizes have settled): they had stayed as narrow as a smaller window had made them.
  void resizeEvent(QResizeEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void buildRoadmapDocks();
  void buildPlanDock();
  void onPlanned();
  void onCompared(std::shared_ptr<const PlanRecords> a, std::shared_ptr<const PlanRecords> b);
  // The scenario's query (or one in the middle of the domain) for a new scene.
  void resetPlanQuery();
  void buildScenesMenu(QMenu* menu);
  void rebuildRecentMenu();
  void addRecent(const QString& path);
  bool loadDocument(SceneDocument doc, const QString& path);
  void updateStageBar();
  void updateDocks();
  void resetRoadmapCamera();
  void showRoadmapStatus();
  void buildMenus();
  void buildExamplesMenu(QMenu* menu);
  // View > Camera: look down, from the front, from the side or from a corner at what the
  // stage shows (the lab's cases are Z up, scenes Y up).
  enum class CameraPreset { Top, Front, Side, Isometric };
  void setCameraPreset(CameraPreset preset);
  // A Help dialog (object name "helpDialog", its text "helpText"), not modal.
  void showHelp(const QString& title, const QString& html);
  void openDialog();
  void saveDialog();
  void exportDialog();
  void findDisagreementDialog();
  void showError(const QString& title, const QString& text);
  void updateHandles();
  // Refreshes the Explain dock for the stage and step shown (render() calls it).
  void updateExplain();
  // The Plots dock's cursor: in the camera stage, where along the path the camera is.
  void updatePlotCursor();
  void render();

  std::unique_ptr<PredicateView> view_;
  LabController* lab_ = nullptr;  // the case, its undo steps and handles
  QVTKOpenGLNativeWidget* vtkWidget_ = nullptr;
  CasePanel* casePanel_ = nullptr;
  VerdictPanel* verdictPanel_ = nullptr;
  QUndoGroup* undoGroup_ = nullptr;
  QUndoStack* labUndo_ = nullptr;
  QUndoStack* sceneUndo_ = nullptr;
  QAction* presentationAction_ = nullptr;
  QMenu* bookmarksMenu_ = nullptr;
  void rebuildBookmarksMenu();
  QByteArray layoutBeforePresentation_;  // saveState() when presentation mode began
  QString currentPath_;
  QString lastError_;
  std::optional<int> stepOfNextPlan_;
  bool quiet_ = false;
  // The open scene's length unit (buildSettingsOf's): the panels' lengths and the texts in it.
  double lengthUnit_ = 1.0;
  // The query a scene without a scenario started with, until a roadmap moves it onto free
  // space (queryOnRoadmap) or the user edits it.
  std::optional<Query> placeholderQuery_;

  // Roadmap stages.
  std::unique_ptr<StageController> stages_;  // the stage shown, its step, which view shows it
  DocumentController* docs_ = nullptr;       // the scene, its generation, bookmarks, recent files
  std::shared_ptr<const Roadmap> roadmap_;
  std::unique_ptr<RoadmapView> roadmapView_;
  QTimer* fitDocksTimer_ = nullptr;  // resizeEvent: fitSideDocks once the resizes settle
  QPoint clickStart_{-1000, -1000};  // where a press on the 3D view started (eventFilter)
  BuildController* builds_ = nullptr;
  RoadmapPanel* roadmapPanel_ = nullptr;
  StageBar* stageBar_ = nullptr;
  QPlainTextEdit* inspector_ = nullptr;
  QDockWidget* caseDock_ = nullptr;
  QDockWidget* verdictDock_ = nullptr;
  QDockWidget* roadmapDock_ = nullptr;
  QDockWidget* inspectorDock_ = nullptr;
  QDockWidget* layersDock_ = nullptr;
  QDockWidget* planDock_ = nullptr;
  PlanController* planController_ = nullptr;
  PlanPanel* planPanel_ = nullptr;
  PlotPanel* plotPanel_ = nullptr;
  QDockWidget* plotDock_ = nullptr;
  QDockWidget* explainDock_ = nullptr;
  QTextBrowser* explain_ = nullptr;
  QString explainHtml_;  // what explain_ shows
  QMenu* recentMenu_ = nullptr;
  QSettings* settings_ = nullptr;

  // Compare mode and the camera stage's timeline.
  CompareController* compare_ = nullptr;
  std::unique_ptr<TimelineScrub> scrub_;
};

// The folder of the scenario files (datasets/scenarios), like examplesFolder().
QString scenariosFolder();

// The folder of the example cases (datasets/predicate): $VTP_DATASETS/predicate when set,
// else the source tree's.
QString examplesFolder();

}  // namespace vtp::studio
