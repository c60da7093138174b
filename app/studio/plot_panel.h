#pragma once
// PlotPanel: Qt Charts of the shown plan along the path (SPEC 6 quantities): whether the
// focus is visible, and the clearance to the static geometry and to the obstacles, the
// coarse path against the smoothed one. Chart views are named "plot.visibility" and
// "plot.clearance" for tests. A cursor marks the current step's place along the path.

#include <QString>
#include <QWidget>

#include <optional>

#include "vtp/widgets/plan_view.h"

class QLabel;

namespace QtCharts {
class QChartView;
class QLineSeries;
}  // namespace QtCharts

namespace vtp::studio {

class PlotPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PlotPanel(QWidget* parent = nullptr);
  void showRecords(const PlanRecords* records);
  // The step's place along the path: a vertical line at arc length s in both charts,
  // named `label` in their legends (the camera stage: the point the camera follows);
  // nullopt hides it.
  void setCursor(std::optional<double> s, const QString& label = {});
  std::optional<double> cursor() const { return cursor_; }
  // Number of series in the charts (for tests).
  int seriesCount() const;
  // The legend under chart 0 (visibility) or 1 (clearance), as rich text (for tests).
  QString legendText(int chart) const;

 private:
  void updateLegends();
  QtCharts::QChartView* visibility_;
  QLabel* legends_[2] = {nullptr, nullptr};  // under each chart: wraps, never cuts
  QtCharts::QChartView* clearance_;
  QtCharts::QLineSeries* cursorLines_[2] = {nullptr, nullptr};  // visibility, clearance
  double cursorRange_[2][2] = {{0.0, 1.0}, {0.0, 1.0}};         // y from, to
  std::optional<double> cursor_;
};

}  // namespace vtp::studio
