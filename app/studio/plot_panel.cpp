#include "plot_panel.h"

#include <QtCharts/QCategoryAxis>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLegend>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include <QLabel>
#include <QStringList>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

#include "length_field.h"

namespace vtp::studio {

using namespace QtCharts;

namespace {

QChartView* makeView(QWidget* parent, const char* name, const QString& title) {
  auto* chart = new QChart;
  chart->setTitle(title);
  QFont f;
  f.setPointSizeF(8.5);
  f.setBold(true);
  chart->setTitleFont(f);
  QFont l;
  l.setPointSizeF(7.5);
  chart->legend()->setFont(l);
  // QtCharts lays a bottom legend out on one line and cuts its entries ("smoothed (6...")
  // in a narrow dock: the legend is a wrapping label under the chart instead.
  chart->legend()->hide();
  chart->setMargins(QMargins(2, 2, 2, 2));
  auto* view = new QChartView(chart, parent);
  view->setObjectName(name);
  view->setRenderHint(QPainter::Antialiasing);
  view->setMinimumHeight(170);
  return view;
}

// Okabe-Ito colours, as in the 3D view: coarse grey, smoothed yellow-orange.
QLineSeries* series(const QString& name, const std::vector<double>& s, const std::vector<double>& v,
                    const QColor& color, bool dashed, double offset = 0.0) {
  auto* out = new QLineSeries;
  out->setName(name);
  QPen pen(color);
  pen.setWidthF(2.0);
  if (dashed) pen.setStyle(Qt::DashLine);
  out->setPen(pen);
  for (std::size_t i = 0; i < s.size() && i < v.size(); ++i)
    if (std::isfinite(v[i])) out->append(s[i], v[i] + offset);
  return out;
}

// Labels with as many decimals as the axis's span needs (a scene in millimetres has arc
// lengths in the thousands, one scaled by 0.001 below 1).
QString labelFormat(double span) {
  return span >= 10.0 ? "%.0f" : span >= 1.0 ? "%.1f" : "%.3g";
}

QFont axisFont() {
  QFont small;
  small.setPointSizeF(7.5);
  return small;
}

// A value axis from yMin to yMax at nice numbers (ticks at 0, 1, 2, ...: they fell at 1.2,
// 2.3, 3.5, 4.6).
QValueAxis* valueAxis(double yMin, double yMax, const QString& title) {
  auto* y = new QValueAxis;
  y->setLabelsFont(axisFont());
  y->setTitleFont(axisFont());
  y->setLabelFormat(labelFormat(yMax - yMin));
  y->setRange(yMin, yMax);
  y->applyNiceNumbers();
  y->setTitleText(title);
  return y;
}

// The arc-length axis and `y`, attached to every series of the chart.
void setAxes(QChart* chart, double xMax, QAbstractAxis* y, const QString& units) {
  auto* x = new QValueAxis;
  x->setLabelsFont(axisFont());
  x->setTitleFont(axisFont());
  x->setRange(0.0, std::max(xMax, 1e-3));
  x->setTitleText("arc length (" + units + ")");
  x->setLabelFormat(labelFormat(xMax));
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  for (QAbstractSeries* s : chart->series()) {
    s->attachAxis(x);
    s->attachAxis(y);
  }
}

void clear(QChart* chart) {
  chart->removeAllSeries();
  for (QAbstractAxis* a : chart->axes()) {
    chart->removeAxis(a);
    delete a;
  }
}

}  // namespace

PlotPanel::PlotPanel(QWidget* parent) : QWidget(parent) {
  visibility_ = makeView(this, "plot.visibility", "Focus visible along the path");
  clearance_ = makeView(this, "plot.clearance", "Clearance along the path");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  for (int k = 0; k < 2; ++k) {
    legends_[k] = new QLabel(this);
    legends_[k]->setObjectName(k == 0 ? "plot.visibility.legend" : "plot.clearance.legend");
    legends_[k]->setWordWrap(true);
    // As narrow as the dock: the words wrap (a long entry never widens the dock).
    legends_[k]->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    legends_[k]->setTextFormat(Qt::RichText);
    QFont f = legends_[k]->font();
    f.setPointSizeF(8.0);
    legends_[k]->setFont(f);
    layout->addWidget(k == 0 ? static_cast<QWidget*>(visibility_) : clearance_);
    layout->addWidget(legends_[k]);
  }
}

// A chart's legend as a label: each visible series' line (solid, dashed or dotted, in its
// colour) and name; the words wrap at the dock's width, none is cut.
void PlotPanel::updateLegends() {
  QChartView* views[2] = {visibility_, clearance_};
  for (int k = 0; k < 2; ++k) {
    QStringList items;
    for (QAbstractSeries* a : views[k]->chart()->series()) {
      auto* line = qobject_cast<QLineSeries*>(a);
      if (line == nullptr || line->name().isEmpty()) continue;
      if (line == cursorLines_[k] && !cursor_) continue;
      const QPen pen = line->pen();
      const QString stroke = pen.style() == Qt::DashLine  ? "-&nbsp;-&nbsp;-"
                             : pen.style() == Qt::DotLine ? "&middot;&middot;&middot;&middot;"
                                                          : "&#x2501;&#x2501;";
      // One unbreakable item: the line's mark was left at a line's end with its name on the
      // next (a new user's trial: an orange dash and "obst. coarse" below it).
      QString name = line->name().toHtmlEscaped();
      name.replace(' ', "&nbsp;");
      items << QString(
                   "<span style=\"white-space:nowrap\"><b style=\"color:%1\">%2</b>&nbsp;%3</span>")
                   .arg(pen.color().name(), stroke, name);
    }
    legends_[k]->setText(items.join("&nbsp;&nbsp; "));
  }
}

QString PlotPanel::legendText(int chart) const {
  return legends_[chart == 0 ? 0 : 1]->text();
}

int PlotPanel::seriesCount() const {
  return static_cast<int>(visibility_->chart()->series().size() +
                          clearance_->chart()->series().size());
}

void PlotPanel::showRecords(const PlanRecords* r) {
  QChart* vc = visibility_->chart();
  QChart* cc = clearance_->chart();
  clear(vc);
  clear(cc);
  cursorLines_[0] = cursorLines_[1] = nullptr;
  cursor_.reset();
  updateLegends();
  if (r == nullptr || r->result.status != PlanResult::Status::Ok) return;
  // The cursor's lines, empty until setCursor, drawn last (on top).
  auto cursorLine = [] {
    auto* line = new QLineSeries;
    QPen pen(QColor(0xCC, 0x79, 0xA7));  // reddish purple: not a path's colour
    pen.setWidthF(2.0);
    line->setPen(pen);
    return line;
  };
  // Grey dashed: the coarse path, orange: the smoothed one; the obstacles' clearance blue
  // (dashed coarse, solid smoothed): its vermilion beside the smoothed orange was hard to
  // tell apart (a new user's trial).
  const QColor coarse(0x9A, 0x9A, 0x9A), smoothed(0xE6, 0x9F, 0x00), obstacle(0x00, 0x72, 0xB2);
  const PathProfile& c = r->coarseProfile;
  const PathProfile& s = r->smoothedProfile;
  // Visibility: 0/1 steps, the coarse one drawn slightly lower so both stay readable.
  vc->addSeries(series(QString("coarse (%1 %)").arg(r->coarseMetrics.visibility * 100, 0, 'f', 0),
                       c.s, c.visible, coarse, true, -0.03));
  vc->addSeries(
      series(QString("smoothed (%1 %)").arg(r->smoothedMetrics.visibility * 100, 0, 'f', 0), s.s,
             s.visible, smoothed, false));
  const double xMax = std::max(c.s.empty() ? 0.0 : c.s.back(), s.s.empty() ? 0.0 : s.s.back());
  cursorLines_[0] = cursorLine();
  vc->addSeries(cursorLines_[0]);
  cursorRange_[0][0] = -0.1;
  cursorRange_[0][1] = 1.1;
  const double unit = r->lengthUnit;  // the scene's (Planner::lengthUnit)
  const QString units = lengthUnitText(unit);
  // The steps are 0 or 1: named, not on a scale whose ticks at -0.1, 0.2, ..., 1.1 made the
  // coarse path's line (drawn just below 1) read as 96 % (a new user's trial).
  auto* seen = new QCategoryAxis;
  seen->setLabelsFont(axisFont());
  seen->setRange(-0.1, 1.1);
  seen->append("hidden", 0.0);
  seen->append("seen", 1.0);
  seen->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
  setAxes(vc, xMax, seen, units);
  // Clearance: static geometry, and obstacles when there are some.
  // (At least 0.5 and at most 5 units: a scene in millimetres drew its clearances of 700
  // above an axis that ended at 5.)
  double yMax = 0.5 * unit, highest = 0.0;
  for (const auto* v :
       {&c.clearanceStatic, &s.clearanceStatic, &c.clearanceObstacles, &s.clearanceObstacles})
    for (double x : *v)
      if (std::isfinite(x)) {
        yMax = std::max(yMax, std::min(x, 5.0 * unit));
        highest = std::max(highest, x);
      }
  cc->addSeries(series("geom. coarse", c.s, c.clearanceStatic, coarse, true));
  cc->addSeries(series("geom. smoothed", s.s, s.clearanceStatic, smoothed, false));
  if (!s.clearanceObstacles.empty()) {
    cc->addSeries(series("obst. coarse", c.s, c.clearanceObstacles, obstacle, true));
    cc->addSeries(series("obst. smoothed", s.s, s.clearanceObstacles, obstacle, false));
  }
  auto* rc = new QLineSeries;
  rc->setName("rc");
  QPen pen(QColor(0x56, 0xB4, 0xE9));
  pen.setStyle(Qt::DotLine);
  rc->setPen(pen);
  rc->append(0.0, r->query.cameraRadius);
  rc->append(xMax, r->query.cameraRadius);
  cc->addSeries(rc);
  cursorLines_[1] = cursorLine();
  cc->addSeries(cursorLines_[1]);
  QValueAxis* distanceAxis = valueAxis(0.0, yMax * 1.05, "distance (" + units + ")");
  if (highest > distanceAxis->max())  // (its end after its nice numbers): the title says so
    distanceAxis->setTitleText(
        QString("distance (%1; above %2 cut)").arg(units).arg(distanceAxis->max(), 0, 'g', 3));
  setAxes(cc, xMax, distanceAxis, units);
  // The cursor spans the axis as its nice numbers made it.
  cursorRange_[1][0] = distanceAxis->min();
  cursorRange_[1][1] = distanceAxis->max();
  updateLegends();  // the cursor has no entry until it shows
}

void PlotPanel::setCursor(std::optional<double> s, const QString& label) {
  cursor_ = cursorLines_[0] != nullptr ? s : std::nullopt;
  for (int k = 0; k < 2; ++k) {
    QLineSeries* line = cursorLines_[k];
    if (line == nullptr) continue;
    if (!cursor_) {
      line->clear();
    } else {
      line->replace(
          QVector<QPointF>{{*cursor_, cursorRange_[k][0]}, {*cursor_, cursorRange_[k][1]}});
      line->setName(label);
    }
  }
  updateLegends();
}

}  // namespace vtp::studio
