#pragma once
// PlotPanel: Qt Charts of the shown plan along the path (SPEC 6 quantities): whether the
// focus is visible, and the clearance to the static geometry and to the obstacles, the
// coarse path against the smoothed one. Chart views are named "plot.visibility" and
// "plot.clearance" for tests.

#include <QWidget>

#include "vtp/widgets/plan_view.h"

namespace QtCharts {
class QChartView;
}

namespace vtp::studio {

class PlotPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PlotPanel(QWidget* parent = nullptr);
  void showRecords(const PlanRecords* records);
  // Number of series in the charts (for tests).
  int seriesCount() const;

 private:
  QtCharts::QChartView* visibility_;
  QtCharts::QChartView* clearance_;
};

}  // namespace vtp::studio
