#pragma once
// PlanPanel: the plan stages' dock — strategy (the five of SPEC 3.2), alpha, camera radius,
// Plan; the obstacles (list, radius, velocity, Add, Delete); the metrics of the shown plan
// (SPEC 6), coarse against smoothed. Widgets are named "plan.*" for tests.

#include <QWidget>

#include <memory>
#include <vector>

#include "vtp/planning/planner.h"
#include "vtp/widgets/plan_view.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPushButton;

namespace vtp::studio {

class PlanPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PlanPanel(QWidget* parent = nullptr);

  // The scene's length unit (buildSettingsOf's): the camera radius, obstacle radius and velocity
  // fields in it (ranges, steps, labels). Before setQuery; no signal.
  void setLengthUnit(double unit);
  // Shows the query's parameters and obstacles (no signals).
  void setQuery(const Query& q, const std::vector<Obstacle>& obstacles);
  void showRecords(const PlanRecords* records, bool busy);
  // Compare mode: both plans' metrics side by side.
  void showComparison(const PlanRecords& a, const PlanRecords& b);
  // Forgets the comparison (another scene or roadmap: its numbers no longer apply).
  void clearComparison();
  // Emits compareRequested with the panel's strategy B and alpha B (the Compare button).
  void requestCompare();
  int selectedObstacle() const;

 signals:
  void planRequested();
  void parametersChanged(Strategy strategy, double alpha, double cameraRadius);
  void heuristicChanged(Heuristic heuristic);
  void addObstacleRequested();
  void deleteObstacleRequested(int index);
  void obstacleEdited(int index, double radius, const Vec3& velocity);
  void openInLabRequested();
  void compareRequested(Strategy strategy, double alpha);

 private:
  void showObstacle(int k);
  void emitParameters();
  void emitObstacle();

  QComboBox* strategy_;
  QComboBox* heuristic_;
  QDoubleSpinBox* alpha_;
  QDoubleSpinBox* radius_;
  QLabel* radiusLabel_;
  QPushButton* plan_;
  QListWidget* obstacles_;
  QDoubleSpinBox* obstacleRadius_;
  QDoubleSpinBox* velocity_[3];
  QLabel* obstacleRadiusLabel_;
  QLabel* velocityLabel_;
  QLabel* motion_;  // how a keyframed obstacle moves (its velocity boxes read 0)
  QPushButton* add_;
  QPushButton* delete_;
  QLabel* metrics_;
  QComboBox* compareStrategy_;
  QDoubleSpinBox* compareAlpha_;
  QLabel* comparison_;
  std::vector<Obstacle> shownObstacles_;
  bool updating_ = false;
};

// Rich-text table of two plans' smoothed-path metrics, side by side.
QString comparisonHtml(const PlanRecords& a, const PlanRecords& b);

// Rich-text table of a plan's metrics (SPEC 6), coarse against smoothed.
QString metricsHtml(const PlanRecords& r);

}  // namespace vtp::studio
