#include "case_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>

#include <cmath>

namespace vtp::studio {
namespace {

constexpr CaseKind kEditableKinds[] = {CaseKind::PointPoint, CaseKind::PointCircle,
                                       CaseKind::CircleCircle};

QDoubleSpinBox* makeSpin(QWidget* parent, double lo, double hi) {
  auto* s = new QDoubleSpinBox(parent);
  s->setRange(lo, hi);
  s->setDecimals(4);
  s->setSingleStep(0.05);
  s->setKeyboardTracking(false);
  s->setMinimumWidth(64);
  return s;
}

}  // namespace

CasePanel::CasePanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* top = new QFormLayout;
  id_ = new QLineEdit(this);
  id_->setObjectName("id");
  kind_ = new QComboBox(this);
  kind_->setObjectName("kind");
  for (CaseKind k : kEditableKinds)
    kind_->addItem(QString::fromUtf8(kindName(k).data()));
  kind_->addItem("segment-frustum");
  top->addRow("Case id", id_);
  top->addRow("Connection", kind_);
  layout->addLayout(top);

  groupA_ = makeGroup("End A", "a", true);
  groupB_ = makeGroup("End B", "b", true);
  layout->addWidget(groupA_);
  layout->addWidget(groupB_);
  layout->addWidget(makeGroup("Obstacle ball (inflated)", "ball", false));
  parentBox_ = makeGroup("Parent sphere (for 'sphere')", "parent", false);
  parentBox_->setCheckable(true);
  parentBox_->setObjectName("parentBox");
  layout->addWidget(parentBox_);
  focusBox_ = makeGroup("Focus point (shadow frustum)", "focus", false);
  focusBox_->setCheckable(true);
  focusBox_->setObjectName("focusBox");
  layout->addWidget(focusBox_);
  note_ = new QLabel(this);
  note_->setWordWrap(true);
  layout->addWidget(note_);
  layout->addStretch(1);

  connect(id_, &QLineEdit::editingFinished, this, &CasePanel::emitEdited);
  connect(kind_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
    updateEnabled();
    emitEdited();
  });
  connect(parentBox_, &QGroupBox::toggled, this, &CasePanel::emitEdited);
  connect(focusBox_, &QGroupBox::toggled, this, &CasePanel::emitEdited);
  updateEnabled();
}

// Center (or point) x y z, and for disks normal x y z and radius; balls: center, radius.
QGroupBox* CasePanel::makeGroup(const QString& title, const QString& prefix, bool withDisk) {
  auto* box = new QGroupBox(title, this);
  auto* grid = new QGridLayout(box);
  grid->setContentsMargins(6, 4, 6, 4);
  const bool isFocus = prefix == "focus";
  grid->addWidget(new QLabel(isFocus ? "point" : (withDisk ? "center" : "center"), box), 0, 0);
  const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    auto* s = makeSpin(box, -1000.0, 1000.0);
    s->setObjectName(prefix + "." + axes[i]);
    spins_[s->objectName()] = s;
    grid->addWidget(s, 0, i + 1);
  }
  int row = 1;
  if (withDisk) {
    grid->addWidget(new QLabel("normal", box), row, 0);
    const char* n[3] = {"nx", "ny", "nz"};
    for (int i = 0; i < 3; ++i) {
      auto* s = makeSpin(box, -1.0, 1.0);
      s->setObjectName(prefix + "." + n[i]);
      spins_[s->objectName()] = s;
      grid->addWidget(s, row, i + 1);
    }
    ++row;
  }
  if (!isFocus) {
    grid->addWidget(new QLabel("radius", box), row, 0);
    auto* s = makeSpin(box, 0.0, 1000.0);
    s->setObjectName(prefix + ".radius");
    spins_[s->objectName()] = s;
    grid->addWidget(s, row, 1);
  }
  for (auto& [name, spin] : spins_)
    if (name.startsWith(prefix + "."))
      connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &CasePanel::emitEdited,
              Qt::UniqueConnection);
  return box;
}

QDoubleSpinBox* CasePanel::spinBox(const QString& name) const {
  auto it = spins_.find(name);
  return it == spins_.end() ? nullptr : it->second;
}

Vec3 CasePanel::vec(const QString& prefix) const {
  return {spinBox(prefix + ".x")->value(), spinBox(prefix + ".y")->value(),
          spinBox(prefix + ".z")->value()};
}

void CasePanel::setVec(const QString& prefix, const Vec3& v) {
  spinBox(prefix + ".x")->setValue(v.x);
  spinBox(prefix + ".y")->setValue(v.y);
  spinBox(prefix + ".z")->setValue(v.z);
}

void CasePanel::setCase(const PredicateCase& c) {
  updating_ = true;
  base_ = c;
  id_->setText(QString::fromStdString(c.id));
  kind_->setCurrentIndex(static_cast<int>(c.kind));
  const bool diskA = c.kind == CaseKind::CircleCircle;
  const bool diskB = c.kind != CaseKind::PointPoint && c.kind != CaseKind::SegmentFrustum;
  auto setDisk = [&](const QString& p, const Disk& d) {
    setVec(p, d.center);
    spinBox(p + ".nx")->setValue(d.normal.x);
    spinBox(p + ".ny")->setValue(d.normal.y);
    spinBox(p + ".nz")->setValue(d.normal.z);
    spinBox(p + ".radius")->setValue(d.radius);
  };
  // Every field shows this case: the disabled ones too (a disk's normal and radius for a
  // point end, the parent sphere and focus when the case has none), so ticking a box uses
  // a value made for this case, never the previous case's.
  const Vec3 endA = diskA ? c.diskA.center : c.pointA;
  const Vec3 endB = diskB ? c.diskB.center : c.pointB;
  if (diskA) {
    setDisk("a", c.diskA);
  } else {
    setDisk("a", Disk{c.pointA, {0, 0, 1}, 0.0});
    setVec("a", c.pointA);
  }
  if (diskB) {
    setDisk("b", c.diskB);
  } else {
    setDisk("b", Disk{c.pointB, {0, 0, 1}, 0.0});
    setVec("b", c.pointB);
  }
  const Vec3 mid = (endA + endB) * 0.5;
  const double reach =
      std::max(0.5, 0.5 * distance(endA, endB) +
                        std::max(diskA ? c.diskA.radius : 0.0, diskB ? c.diskB.radius : 0.0));
  const Ball ball =
      c.kind == CaseKind::SegmentFrustum && !c.balls.empty() ? c.balls.front() : c.ball;
  setVec("ball", ball.center);
  spinBox("ball.radius")->setValue(ball.radius);
  parentBox_->setChecked(c.parent.has_value());
  const Ball parent = c.parent.value_or(Ball{mid, reach});  // default: around the connection
  setVec("parent", parent.center);
  spinBox("parent.radius")->setValue(parent.radius);
  focusBox_->setChecked(c.focus.has_value());
  // Default focus: above the connection's middle, two reaches up (+Z).
  setVec("focus", c.focus.value_or(mid + Vec3{0, 0, 2.0 * reach}));
  updateEnabled();
  updating_ = false;
}

PredicateCase CasePanel::currentCase() const {
  PredicateCase c = base_;
  c.id = id_->text().toStdString();
  c.kind = static_cast<CaseKind>(kind_->currentIndex());
  auto disk = [&](const QString& p, const Disk& old) {
    Disk d;
    d.center = vec(p);
    const Vec3 n{spinBox(p + ".nx")->value(), spinBox(p + ".ny")->value(),
                 spinBox(p + ".nz")->value()};
    d.normal =
        length(n) > 1e-12 ? normalized(n) : (length(old.normal) > 0 ? old.normal : Vec3{0, 0, 1});
    d.radius = spinBox(p + ".radius")->value();
    return d;
  };
  if (c.kind == CaseKind::CircleCircle) {
    c.diskA = disk("a", base_.diskA);
  } else {
    c.pointA = vec("a");
    c.diskA = {c.pointA, base_.diskA.normal, 0.0};
  }
  if (c.kind == CaseKind::PointCircle || c.kind == CaseKind::CircleCircle) {
    c.diskB = disk("b", base_.diskB);
  } else {
    c.pointB = vec("b");
    c.diskB = {c.pointB, base_.diskB.normal, 0.0};
  }
  const Ball ball{vec("ball"), spinBox("ball.radius")->value()};
  if (c.kind == CaseKind::SegmentFrustum) {
    if (!c.balls.empty()) c.balls.front() = ball;
  } else {
    c.ball = ball;
  }
  c.parent.reset();
  if (parentBox_->isChecked()) c.parent = Ball{vec("parent"), spinBox("parent.radius")->value()};
  c.focus.reset();
  if (focusBox_->isChecked()) c.focus = vec("focus");
  if (c.kind == CaseKind::SegmentFrustum) {
    // The frusta need a focus and at least one occluder.
    if (c.balls.empty()) c.balls.push_back(ball);
    if (!c.focus) c.focus = vec("focus");
  }
  return c;
}

void CasePanel::emitEdited() {
  if (updating_) return;
  emit caseEdited(currentCase());
}

// Disk fields only for the ends that are disks; segment-frustum shows its first ball.
void CasePanel::updateEnabled() {
  const auto kind = static_cast<CaseKind>(kind_->currentIndex());
  const bool diskA = kind == CaseKind::CircleCircle;
  const bool diskB = kind == CaseKind::CircleCircle || kind == CaseKind::PointCircle;
  for (const char* n : {".nx", ".ny", ".nz", ".radius"}) {
    spinBox(QString("a") + n)->setEnabled(diskA);
    spinBox(QString("b") + n)->setEnabled(diskB);
  }
  groupA_->setTitle(diskA ? "End A: disk D1" : "End A: point");
  groupB_->setTitle(diskB ? (diskA ? "End B: disk D2" : "End B: disk D") : "End B: point");
  parentBox_->setEnabled(kind != CaseKind::SegmentFrustum);
  note_->setText(kind == CaseKind::SegmentFrustum
                     ? "Segment-frustum case: the ball fields edit its first occluder."
                     : "Drag the handles in the view to move the end points, disk "
                       "centers, the ball and the focus.");
}

}  // namespace vtp::studio
