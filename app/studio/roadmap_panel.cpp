#include "roadmap_panel.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QThread>
#include <QVBoxLayout>

#include "length_field.h"

namespace vtp::studio {
namespace {

QDoubleSpinBox* doubleBox(QWidget* parent, const char* name, double lo, double hi, double step,
                          int decimals, const QString& suffix, const QString& tip) {
  auto* b = new QDoubleSpinBox(parent);
  b->setObjectName(name);
  b->setRange(lo, hi);
  b->setSingleStep(step);
  b->setDecimals(decimals);
  b->setSuffix(suffix);
  b->setToolTip(tip);
  b->setKeyboardTracking(false);
  return b;
}

// The length fields in a scene in metres (applyLengthUnit scales them).
constexpr LengthField kRMinField{0.001, 1000.0, 0.05, 3};
constexpr LengthField kRMaxField{0.001, 10000.0, 0.1, 3};
constexpr LengthField kCameraRadiusField{0.0, 1000.0, 0.05, 3};

QDoubleSpinBox* doubleBox(QWidget* parent, const char* name, const LengthField& f,
                          const QString& tip) {
  QDoubleSpinBox* b = doubleBox(parent, name, f.lo, f.hi, f.step, f.decimals, "", tip);
  applyLengthUnit(b, f, 1.0, true);
  return b;
}

QSpinBox* intBox(QWidget* parent, const char* name, int lo, int hi, const QString& tip) {
  auto* b = new QSpinBox(parent);
  b->setObjectName(name);
  b->setRange(lo, hi);
  b->setToolTip(tip);
  b->setKeyboardTracking(false);
  return b;
}

}  // namespace

RoadmapPanel::RoadmapPanel(QWidget* parent) : QWidget(parent) {
  rMin_ =
      doubleBox(this, "param.rMin", kRMinField, "Spheres smaller than this are rejected (r_min).");
  rMax_ = doubleBox(this, "param.rMax", kRMaxField, "Radius cap (r_max).");
  coverage_ = doubleBox(this, "param.coverage", 0.01, 1.0, 0.05, 2, "",
                        "Target fraction of free domain volume inside a sphere.");
  seed_ = intBox(this, "param.seed", 0, 2'000'000'000, "Seed of the candidate sequence.");
  budget_ = intBox(this, "param.rejectionBudget", 1, 100'000'000,
                   "Stop after this many consecutive rejected candidates.");
  cameraRadius_ =
      doubleBox(this, "param.cameraRadius", kCameraRadiusField,
                "Camera radius rc_b of the roadmap: its usable balls keep rc_b from the "
                "geometry; it serves plans with a camera radius up to rc_b.");
  rays_ = intBox(this, "param.visibilityRays", 0, 65536,
                 "Visibility rays K per sphere pair (0 skips the table).");
  threads_ = intBox(this, "param.threads", 0, 1024,
                    "Worker threads (0: all cores); the roadmap does not depend on it.");
  threads_->setSpecialValueText("all cores");

  auto* form = new QFormLayout;
  form->addRow("r min", rMin_);
  form->addRow("r max", rMax_);
  form->addRow("coverage", coverage_);
  form->addRow("seed", seed_);
  form->addRow("rejection budget", budget_);
  form->addRow("camera radius", cameraRadius_);
  form->addRow("visibility rays K", rays_);
  form->addRow("threads", threads_);
  build_ = new QPushButton("&Build roadmap", this);
  build_->setObjectName("buildButton");
  build_->setToolTip("Build the roadmap of the current scene in the background (Ctrl+B).");
  summary_ = new QLabel(this);
  summary_->setObjectName("buildSummary");
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  description_ = new QLabel(this);
  description_->setObjectName("scenarioDescription");
  description_->setWordWrap(true);
  description_->setVisible(false);
  notice_ = new QLabel(this);
  notice_->setObjectName("upAxisNotice");
  notice_->setWordWrap(true);
  notice_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  noticeAction_ = new QPushButton(this);
  noticeAction_->setObjectName("upAxisButton");
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(notice_);
  layout->addWidget(noticeAction_);
  layout->addWidget(description_);
  layout->addLayout(form);
  layout->addWidget(build_);
  layout->addWidget(summary_);
  layout->addStretch(1);
  connect(build_, &QPushButton::clicked, this, &RoadmapPanel::buildRequested);
  connect(noticeAction_, &QPushButton::clicked, this, &RoadmapPanel::noticeAccepted);
  setNotice({}, {});
  auto edited = [this](const QString& field) {
    if (setting_) return;
    const BuildSettings before = shown_;
    shown_ = settings();
    emit settingsEdited(before, field);
  };
  for (const auto& [box, field] :
       {std::pair{rMin_, "r min"}, std::pair{rMax_, "r max"}, std::pair{coverage_, "coverage"},
        std::pair{cameraRadius_, "camera radius"}})
    connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            [edited, f = QString(field)] { edited(f); });
  for (const auto& [box, field] :
       {std::pair{seed_, "seed"}, std::pair{budget_, "rejection budget"},
        std::pair{rays_, "visibility rays K"}, std::pair{threads_, "threads"}})
    connect(box, qOverload<int>(&QSpinBox::valueChanged), this,
            [edited, f = QString(field)] { edited(f); });
  setSettings(BuildSettings{});
}

BuildSettings RoadmapPanel::settings() const {
  BuildSettings s;
  s.sampler.rMin = rMin_->value();
  s.sampler.rMinHalvings = s.sampler.rMin == given_.sampler.rMin ? given_.sampler.rMinHalvings : 0;
  s.sampler.rMax = rMax_->value();
  s.sampler.coverage = coverage_->value();
  s.sampler.seed = static_cast<std::uint64_t>(seed_->value());
  s.sampler.rejectionBudget = budget_->value();
  s.cameraRadius = cameraRadius_->value();
  s.visibilityRays = rays_->value();
  s.threads = threads_->value();
  return s;
}

void RoadmapPanel::setLengthUnit(double unit) {
  setting_ = true;  // a range that clamps a value is not the user's edit
  applyLengthUnit(rMin_, kRMinField, unit, true);
  applyLengthUnit(rMax_, kRMaxField, unit, true);
  applyLengthUnit(cameraRadius_, kCameraRadiusField, unit, true);
  setting_ = false;
}

void RoadmapPanel::setSettings(const BuildSettings& s) {
  setting_ = true;
  given_ = s;
  rMin_->setValue(s.sampler.rMin);
  rMax_->setValue(s.sampler.rMax);
  coverage_->setValue(s.sampler.coverage);
  seed_->setValue(static_cast<int>(std::min<std::uint64_t>(s.sampler.seed, 2'000'000'000)));
  budget_->setValue(s.sampler.rejectionBudget);
  cameraRadius_->setValue(s.cameraRadius);
  rays_->setValue(s.visibilityRays);
  threads_->setValue(s.threads);
  setting_ = false;
  shown_ = settings();
}

void RoadmapPanel::setBuilding(bool building) {
  build_->setEnabled(!building);
  build_->setText(building ? "Building..." : "&Build roadmap");
}

void RoadmapPanel::setDescription(const QString& text) {
  description_->setText(text.isEmpty() ? QString() : "<i>" + text.toHtmlEscaped() + "</i>");
  description_->setVisible(!text.isEmpty());
}

void RoadmapPanel::setNotice(const QString& text, const QString& action) {
  notice_->setText(text.isEmpty() ? QString() : "<b>Note:</b> " + text.toHtmlEscaped());
  notice_->setVisible(!text.isEmpty());
  noticeAction_->setText(action);
  noticeAction_->setVisible(!text.isEmpty() && !action.isEmpty());
}

void RoadmapPanel::setSummary(const QString& text) {
  summary_->setText(text);
}

}  // namespace vtp::studio
