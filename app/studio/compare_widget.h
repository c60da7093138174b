#pragma once
// CompareWidget: the central area in compare mode — a banner that says so (with "Leave
// compare mode"), plan A's and plan B's 3D views side by side (a CompareView in two
// QVTKOpenGLNativeWidgets, one shared camera: orbiting one re-renders the other) and the
// metrics table under them. Widgets are named "compare.banner", "compare.leave",
// "compare.viewA", "compare.viewB", "compare.table" for tests. Use from the GUI thread.

#include <QWidget>

#include <array>
#include <memory>

#include "vtp/widgets/compare_view.h"

class QLabel;
class QPushButton;
class QVTKOpenGLNativeWidget;
class vtkCallbackCommand;
class vtkCamera;
class vtkObject;

namespace vtp::studio {

class TimelineScrub;

class CompareWidget : public QWidget {
  Q_OBJECT

 public:
  explicit CompareWidget(QWidget* parent = nullptr);
  ~CompareWidget() override;

  CompareView& view() { return *view_; }
  QVTKOpenGLNativeWidget* viewWidget(int side) const { return widgets_[side]; }

  // The scene and roadmap both sides draw on (set again only when they change).
  void setScene(std::shared_ptr<const TriangleMesh> mesh, const Aabb& domain,
                const std::string& name);
  void setRoadmap(std::shared_ptr<const Roadmap> map);
  // The two plans, their captions and table.
  void showPlans(std::shared_ptr<const PlanRecords> a, std::shared_ptr<const PlanRecords> b);
  void setBusy(bool busy);

  void render();
  // Renders of one side made to follow a camera change in the other (for tests).
  int syncRenders() const { return syncRenders_; }

  // Takes over a single view's camera (of a view with the given aspect, width / height).
  // The panes are narrower: the view angle widens so they show the same width of the
  // scene (kept on resize); referenceAngle() is the single view's angle, to give back.
  void matchCamera(vtkCamera* from, double aspect);
  double referenceAngle() const { return referenceAngle_; }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 signals:
  void leaveRequested();
  void seekRequested(int frame);

 private:
  static void onRendered(vtkObject* caller, unsigned long, void* self, void*);
  void updateTexts();
  void fitViewAngle();
  void syncFrom(int side);

  std::unique_ptr<CompareView> view_;
  std::array<QVTKOpenGLNativeWidget*, 2> widgets_{};
  std::array<std::unique_ptr<TimelineScrub>, 2> scrubs_;
  std::array<vtkCallbackCommand*, 2> renderObservers_{};
  QLabel* banner_ = nullptr;
  QLabel* table_ = nullptr;
  QPushButton* leave_ = nullptr;
  std::shared_ptr<const TriangleMesh> mesh_;
  std::shared_ptr<const Roadmap> map_;
  unsigned long syncedCamera_ = 0;  // the camera's MTime both sides were rendered with
  bool syncing_ = false;
  bool syncQueued_ = false;
  bool busy_ = false;
  int syncRenders_ = 0;
  double referenceAngle_ = 30.0;
  double referenceAspect_ = 0.0;  // 0: no single view matched yet
};

}  // namespace vtp::studio
