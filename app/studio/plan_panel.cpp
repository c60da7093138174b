#include "plan_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <cmath>

#include "length_field.h"
#include "vtp/roadmap/scene_scale.h"
#include "vtp/support/input_limits.h"
#include "vtp/widgets/compare_view.h"

namespace vtp::studio {

namespace {

QDoubleSpinBox* spin(QWidget* parent, const char* name, double lo, double hi, double step,
                     int decimals) {
  auto* s = new QDoubleSpinBox(parent);
  s->setObjectName(name);
  s->setRange(lo, hi);
  s->setSingleStep(step);
  s->setDecimals(decimals);
  s->setKeyboardTracking(false);
  return s;
}

// The length fields in a scene in metres (PlanPanel::setLengthUnit scales them).
// Ranges as wide as a scenario's values are likely to be (a scenario's alpha of 150 or
// obstacle of radius 30 m was clamped by the field, and the window planned another query than
// vtp plan). Velocities stay within 50 m/s a component: three wider fields in a row made the
// dock scroll sideways in presentation mode.
constexpr LengthField kRadiusField{0.01, 1000.0, 0.05, 3};
constexpr LengthField kObstacleRadiusField{0.01, 1000.0, 0.05, 2};
constexpr LengthField kVelocityField{-50.0, 50.0, 0.1, 2};

QString num(double v, int digits = 2) {
  if (std::isinf(v)) return "none";
  return QString::number(v, 'f', digits);
}

}  // namespace

PlanPanel::PlanPanel(QWidget* parent) : QWidget(parent) {
  strategy_ = new QComboBox(this);
  strategy_->setObjectName("plan.strategy");
  for (Strategy s : kAllStrategies)
    strategy_->addItem(QString::fromUtf8(name(s).data(), static_cast<int>(name(s).size())));
  strategy_->setToolTip(
      "Obstacle test of every edge: hull (the convex hull of the disks, safe), thesis (its 8 "
      "steps), regions13 (regions 1 and 3 exactly), sphere (the whole parent sphere), segment "
      "(the segment between the nodes). Help > Glossary explains each.");
  heuristic_ = new QComboBox(this);
  heuristic_->setObjectName("plan.heuristic");
  for (Heuristic h : kAllHeuristics)
    heuristic_->addItem(QString::fromUtf8(name(h).data(), static_cast<int>(name(h).size())));
  heuristic_->setToolTip(
      "A* heuristic: all three find paths of the same cost; visibility expands the fewest "
      "nodes, euclidean uses the straight-line distance only, dijkstra none (docs/planning.md)");
  alpha_ = spin(this, "plan.alpha", 0.0, kMaxAlpha, 0.5, 2);  // vtp plan's limit
  alpha_->setToolTip("Visibility weight: cost = length * (1 + alpha * (1 - v))");
  radius_ = spin(this, "plan.cameraRadius", kRadiusField.lo, kRadiusField.hi, kRadiusField.step,
                 kRadiusField.decimals);
  radius_->setToolTip("Camera radius rc: obstacles are inflated by it");
  plan_ = new QPushButton("Plan", this);
  plan_->setObjectName("plan.planButton");

  auto* query = new QGroupBox("Query", this);
  auto* form = new QFormLayout(query);
  form->addRow("strategy", strategy_);
  form->addRow("alpha", alpha_);
  form->addRow("heuristic", heuristic_);
  radiusLabel_ = new QLabel("camera radius (m)", this);
  form->addRow(radiusLabel_, radius_);
  form->addRow(plan_);
  auto* lab = new QPushButton("Open edge test in the Lab", this);
  lab->setObjectName("plan.openInLab");
  lab->setToolTip(
      "Open the edge test shown in the obstacles stage (its portals, obstacle and parent sphere) "
      "in the Predicate Lab as a case");
  form->addRow(lab);
  connect(lab, &QPushButton::clicked, this, &PlanPanel::openInLabRequested);

  obstacles_ = new QListWidget(this);
  obstacles_->setObjectName("plan.obstacles");
  obstacles_->setMaximumHeight(110);
  obstacleRadius_ =
      spin(this, "plan.obstacleRadius", kObstacleRadiusField.lo, kObstacleRadiusField.hi,
           kObstacleRadiusField.step, kObstacleRadiusField.decimals);
  auto* vel = new QHBoxLayout;
  const char* vnames[3] = {"plan.vx", "plan.vy", "plan.vz"};
  for (int i = 0; i < 3; ++i) {
    velocity_[i] = spin(this, vnames[i], kVelocityField.lo, kVelocityField.hi, kVelocityField.step,
                        kVelocityField.decimals);
    vel->addWidget(velocity_[i]);
  }
  add_ = new QPushButton("Add obstacle", this);
  add_->setObjectName("plan.addObstacle");
  delete_ = new QPushButton("Delete obstacle", this);
  delete_->setObjectName("plan.deleteObstacle");
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(add_);
  buttons->addWidget(delete_);
  auto* obs = new QGroupBox("Obstacles", this);
  obs->setToolTip(
      "Drag an obstacle's orange handle in the view: it slides in the horizontal "
      "plane and keeps its height.");
  auto* obsForm = new QFormLayout(obs);
  obsForm->setRowWrapPolicy(QFormLayout::WrapLongRows);  // fields below labels when narrow
  auto* dragHint = new QLabel("Drag the orange handles in the view to move them.", this);
  dragHint->setWordWrap(true);
  obsForm->addRow(dragHint);
  obsForm->addRow(obstacles_);
  obstacleRadiusLabel_ = new QLabel("radius (m)", this);
  velocityLabel_ = new QLabel("velocity (m/s)", this);
  obsForm->addRow(obstacleRadiusLabel_, obstacleRadius_);
  obsForm->addRow(velocityLabel_, vel);
  motion_ = new QLabel(this);
  motion_->setObjectName("plan.motion");
  motion_->setWordWrap(true);
  obsForm->addRow(motion_);
  obsForm->addRow(buttons);

  metrics_ = new QLabel(this);
  metrics_->setObjectName("plan.metrics");
  metrics_->setTextFormat(Qt::RichText);
  metrics_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  metrics_->setWordWrap(true);
  metrics_->setText("No plan yet.");
  auto* metricsBox = new QGroupBox("Metrics", this);
  auto* mb = new QVBoxLayout(metricsBox);
  mb->addWidget(metrics_);

  compareStrategy_ = new QComboBox(this);
  compareStrategy_->setObjectName("plan.compareStrategy");
  for (Strategy st : kAllStrategies)
    compareStrategy_->addItem(
        QString::fromUtf8(name(st).data(), static_cast<int>(name(st).size())));
  compareAlpha_ = spin(this, "plan.compareAlpha", 0.0, kMaxAlpha, 0.5, 2);
  auto* compare = new QPushButton("Compare", this);
  compare->setObjectName("plan.compareButton");
  comparison_ = new QLabel(this);
  comparison_->setObjectName("plan.comparison");
  comparison_->setTextFormat(Qt::RichText);
  comparison_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* compareBox = new QGroupBox("Compare with a plan B", this);
  compareBox->setToolTip("The same query planned again with strategy B and alpha B");
  auto* cf = new QFormLayout(compareBox);
  cf->setRowWrapPolicy(QFormLayout::WrapLongRows);
  cf->addRow("strategy B", compareStrategy_);
  cf->addRow("alpha B", compareAlpha_);
  cf->addRow(compare);
  cf->addRow(comparison_);
  compare->setToolTip(
      "Plan the query again with strategy B and alpha B, and show both plans "
      "side by side (compare mode)");
  connect(compare, &QPushButton::clicked, this, &PlanPanel::requestCompare);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(query);
  layout->addWidget(obs);
  layout->addWidget(metricsBox);
  layout->addWidget(compareBox);
  layout->addStretch(1);

  connect(plan_, &QPushButton::clicked, this, &PlanPanel::planRequested);
  connect(strategy_, &QComboBox::currentTextChanged, this, [this] { emitParameters(); });
  connect(heuristic_, &QComboBox::currentTextChanged, this, [this](const QString& text) {
    if (updating_) return;
    if (const auto h = heuristicFromName(text.toStdString())) emit heuristicChanged(*h);
  });
  connect(alpha_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this] { emitParameters(); });
  connect(radius_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this] { emitParameters(); });
  connect(obstacles_, &QListWidget::currentRowChanged, this, [this](int k) { showObstacle(k); });
  connect(obstacleRadius_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this] { emitObstacle(); });
  for (auto* v : velocity_)
    connect(v, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this] { emitObstacle(); });
  connect(add_, &QPushButton::clicked, this, &PlanPanel::addObstacleRequested);
  connect(delete_, &QPushButton::clicked, this, [this] {
    if (obstacles_->currentRow() >= 0) emit deleteObstacleRequested(obstacles_->currentRow());
  });
}

void PlanPanel::setLengthUnit(double unit) {
  const bool was = updating_;
  updating_ = true;  // a range that clamps a value is not the user's edit
  applyLengthUnit(radius_, kRadiusField, unit, false);
  applyLengthUnit(obstacleRadius_, kObstacleRadiusField, unit, false);
  for (auto* v : velocity_)
    applyLengthUnit(v, kVelocityField, unit, false);
  const QString u = lengthUnitText(unit);
  radiusLabel_->setText("camera radius (" + u + ")");
  obstacleRadiusLabel_->setText("radius (" + u + ")");
  velocityLabel_->setText("velocity (" + u + "/s)");
  updating_ = was;
}

void PlanPanel::setQuery(const Query& q, const std::vector<Obstacle>& obstacles) {
  updating_ = true;
  strategy_->setCurrentText(
      QString::fromUtf8(name(q.strategy).data(), static_cast<int>(name(q.strategy).size())));
  alpha_->setValue(q.alpha);
  heuristic_->setCurrentText(
      QString::fromUtf8(name(q.heuristic).data(), static_cast<int>(name(q.heuristic).size())));
  radius_->setValue(q.cameraRadius);
  // One obstacle more (Add obstacle): select the new one, so the fields edit it.
  const int row = obstacles.size() == shownObstacles_.size() + 1
                      ? static_cast<int>(obstacles.size()) - 1
                      : obstacles_->currentRow();
  shownObstacles_ = obstacles;
  obstacles_->clear();
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const Vec3& c = obstacles[k].ball.center;
    obstacles_->addItem(QString("O%1  (%2, %3, %4)  r %5")
                            .arg(k)
                            .arg(c.x, 0, 'f', 2)
                            .arg(c.y, 0, 'f', 2)
                            .arg(c.z, 0, 'f', 2)
                            .arg(obstacles[k].ball.radius, 0, 'f', 2));
  }
  const int n = static_cast<int>(obstacles.size());
  obstacles_->setCurrentRow(n == 0 ? -1 : std::min(std::max(row, 0), n - 1));
  showObstacle(obstacles_->currentRow());
  delete_->setEnabled(n > 0);
  updating_ = false;
}

void PlanPanel::showObstacle(int k) {
  const bool was = updating_;
  updating_ = true;
  const bool on = k >= 0 && k < static_cast<int>(shownObstacles_.size());
  obstacleRadius_->setEnabled(on);
  for (auto* v : velocity_)
    v->setEnabled(on);
  if (on) {
    const Obstacle& o = shownObstacles_[static_cast<std::size_t>(k)];
    obstacleRadius_->setValue(o.ball.radius);
    velocity_[0]->setValue(o.velocity.x);
    velocity_[1]->setValue(o.velocity.y);
    velocity_[2]->setValue(o.velocity.z);
  }
  // A keyframed obstacle shows a velocity of 0: say how it moves instead.
  if (on && !shownObstacles_[static_cast<std::size_t>(k)].keyframes.empty()) {
    const auto& f = shownObstacles_[static_cast<std::size_t>(k)].keyframes;
    motion_->setText(QString("Moves along %1 keyframe%2 (t = %3 to %4 s); a velocity replaces "
                             "them.")
                         .arg(f.size())
                         .arg(f.size() == 1 ? "" : "s")
                         .arg(f.front().t, 0, 'g', 4)
                         .arg(f.back().t, 0, 'g', 4));
    motion_->show();
  } else {
    motion_->clear();
    motion_->hide();
  }
  updating_ = was;
}

int PlanPanel::selectedObstacle() const {
  return obstacles_->currentRow();
}

void PlanPanel::emitParameters() {
  if (updating_) return;
  const auto s = strategyFromName(strategy_->currentText().toStdString());
  emit parametersChanged(s.value_or(Strategy::Hull), alpha_->value(), radius_->value());
}

void PlanPanel::emitObstacle() {
  if (updating_ || obstacles_->currentRow() < 0) return;
  emit obstacleEdited(obstacles_->currentRow(), obstacleRadius_->value(),
                      Vec3{velocity_[0]->value(), velocity_[1]->value(), velocity_[2]->value()});
}

QString metricsHtml(const PlanRecords& r) {
  const PlanResult& p = r.result;
  if (p.status != PlanResult::Status::Ok)
    return "<b>No path</b>: " + QString::fromStdString(p.reason).toHtmlEscaped();
  const PathMetrics& c = r.coarseMetrics;
  const PathMetrics& s = r.smoothedMetrics;
  auto row = [](const QString& n, const QString& a, const QString& b) {
    return "<tr><td>" + n + "</td><td align=right>" + a + "</td><td align=right>" + b +
           "</td></tr>";
  };
  QString h;
  if (r.verdict.status != PlanVerdict::Status::Ok) {
    h += QString("<p style='color:#b00020'><b>%1</b>: %2</p>")
             .arg(r.verdict.status == PlanVerdict::Status::InternalError ? "Certificate failed"
                                                                         : "Obstacle hit")
             .arg(QString::fromStdString(r.verdict.reason).toHtmlEscaped());
  }
  h += "<table cellspacing=3><tr><th></th><th>coarse</th><th>smoothed</th></tr>";
  const QString u = lengthUnitText(r.lengthUnit);
  const QString per = QString::fromLatin1(perLengthUnitName(r.lengthUnit));
  const int d2 = lengthDecimals(2, r.lengthUnit), d3 = lengthDecimals(3, r.lengthUnit);
  h += row("length (" + u + ")", num(c.length, d2), num(s.length, d2));
  h += row("visibility", num(c.visibility * 100, 1) + " %", num(s.visibility * 100, 1) + " %");
  h += row("clearance static (" + u + ")", num(c.clearanceStatic, d3), num(s.clearanceStatic, d3));
  h += row("clearance obstacles (" + u + ")", num(c.clearanceObstacles, d3),
           num(s.clearanceObstacles, d3));
  h += row("smoothness (rad/" + per + ")", num(c.smoothness, 3), num(s.smoothness, 3));
  h += "</table><p>";
  h += QString("expanded %1, edges tested %2, blocked %3<br>")
           .arg(p.expanded)
           .arg(p.edgesTested)
           .arg(p.edgesBlocked);
  h += QString("search %1 ms, smoothing %2 ms (%3 iterations, %4 subDivide), total %5 ms")
           .arg(p.searchMs, 0, 'f', 2)
           .arg(r.smoothed.ms, 0, 'f', 2)
           .arg(r.smoothed.iterations)
           .arg(r.smoothed.subdivisions)
           .arg(r.totalMs, 0, 'f', 1);
  return h;
}

QString comparisonHtml(const PlanRecords& a, const PlanRecords& b) {
  // A header on two lines ("A: hull," over "alpha 2.0"): the table stays as narrow as the
  // dock (on one line it could give the Plan dock a horizontal scroll bar).
  auto head = [](int side, const PlanRecords& r) {
    return "<th style='color:" + QString::fromStdString(hexName(kCompareColor[side])) + "'>" +
           QString(kCompareLabel[side]) + ": " +
           QString::fromStdString(planLabel(r)).toHtmlEscaped().replace(", ", ",<br>") + "</th>";
  };
  // Padded cells: the two headers ("A: hull, alpha 2.0", "B: ...") never run together.
  QString h =
      "<table cellspacing=0 cellpadding=5><tr><th></th>" + head(0, a) + head(1, b) + "</tr>";
  for (const ComparisonRow& r : comparisonRows(a, b))
    h += "<tr><td>" + QString::fromStdString(r.name).toHtmlEscaped() + "</td><td align=right>" +
         QString::fromStdString(r.a) + "</td><td align=right>" + QString::fromStdString(r.b) +
         "</td></tr>";
  return h + "</table>";
}

void PlanPanel::requestCompare() {
  const auto st = strategyFromName(compareStrategy_->currentText().toStdString());
  emit compareRequested(st.value_or(Strategy::Hull), compareAlpha_->value());
}

void PlanPanel::showComparison(const PlanRecords& a, const PlanRecords& b) {
  comparison_->setText(comparisonHtml(a, b));
}

void PlanPanel::clearComparison() {
  comparison_->clear();
}

void PlanPanel::showRecords(const PlanRecords* records, bool busy) {
  QString t = records ? metricsHtml(*records) : QString("No plan yet.");
  if (busy) t = "<i>planning...</i><br>" + t;
  metrics_->setText(t);
}

}  // namespace vtp::studio
