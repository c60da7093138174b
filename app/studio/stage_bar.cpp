#include "stage_bar.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QStyle>
#include <QTimer>
#include <QToolButton>
#include <cmath>

#include <algorithm>

namespace vtp::studio {

StageBar::StageBar(QWidget* parent) : QWidget(parent) {
  stages_ = new QComboBox(this);
  stages_->setObjectName("stageCombo");
  stages_->setToolTip(
      "Stage: the Predicate Lab, a stage of the roadmap or of the plan (Help > "
      "This stage explains the one shown)");
  for (const char* s : {"predicate", "scene", "spheres", "portals", "graph", "visibility", "search",
                        "obstacles", "cones", "smoothing", "camera"})
    stages_->addItem(s);
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName("stepSlider");
  slider_->setMinimumWidth(200);
  spin_ = new QSpinBox(this);
  spin_->setObjectName("stepSpin");
  spin_->setKeyboardTracking(false);
  play_ = new QToolButton(this);
  play_->setObjectName("playButton");
  play_->setCheckable(true);
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  play_->setToolTip("Play / pause the steps");
  of_ = new QLabel(this);
  of_->setObjectName("stepOf");
  of_->setMinimumWidth(110);
  timer_ = new QTimer(this);
  timer_->setInterval(100);
  speed_ = new QSpinBox(this);
  speed_->setObjectName("playSpeed");
  speed_->setRange(0, 1000);
  speed_->setSpecialValueText("auto speed");
  speed_->setSuffix(" steps/s");
  speed_->setToolTip(
      "Play speed in steps per second; auto plays any stage in about 20 s (a lecture may want "
      "2 steps per second for the thesis steps, 50 for the sampler)");

  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->addWidget(new QLabel("Stage", this));
  layout->addWidget(stages_);
  layout->addSpacing(8);
  layout->addWidget(play_);
  layout->addWidget(speed_);
  layout->addWidget(slider_, 1);
  layout->addWidget(spin_);
  layout->addWidget(of_);

  connect(stages_, &QComboBox::currentTextChanged, this, [this](const QString& s) {
    setPlaying(false);
    clearPlayRange();
    emit stageChanged(s);
  });
  connect(slider_, &QSlider::valueChanged, this, [this](int v) {
    if (!updating_) setStep(v);
  });
  connect(spin_, qOverload<int>(&QSpinBox::valueChanged), this, [this](int v) {
    if (!updating_) setStep(v);
  });
  connect(play_, &QToolButton::toggled, this, &StageBar::setPlaying);
  connect(timer_, &QTimer::timeout, this, &StageBar::tick);
  connect(speed_, qOverload<int>(&QSpinBox::valueChanged), this, [this](int) {
    updateInterval();
    if (playing()) {  // a new speed counts from now
      clock_.restart();
      playStart_ = step();
    }
  });
  setRange(0, 0);
}

QString StageBar::stage() const {
  return stages_->currentText();
}

void StageBar::setStage(const QString& name) {
  const int i = stages_->findText(name);
  if (i >= 0) stages_->setCurrentIndex(i);
}

int StageBar::step() const {
  return spin_->value();
}

void StageBar::setCountNote(const QString& note) {
  countNote_ = note;
  showStep(step());
}

void StageBar::showStep(int step) {
  updating_ = true;
  slider_->setValue(step);
  spin_->setValue(step);
  QString text = QString("%1 of %2").arg(step).arg(slider_->maximum()) + countNote_;
  if (hasPlayRange()) text += QString(", plays %1-%2").arg(playFrom_).arg(playTo_);
  of_->setText(text);
  updating_ = false;
}

void StageBar::setRange(int last, int step) {
  if (last != slider_->maximum() || playTo_ > last) {  // other steps: the range no longer applies
    playFrom_ = playTo_ = -1;
  }
  updating_ = true;
  slider_->setRange(0, std::max(0, last));
  spin_->setRange(0, std::max(0, last));
  slider_->setPageStep(std::max(1, last / 20));
  updating_ = false;
  showStep(std::clamp(step, 0, std::max(0, last)));
  slider_->setEnabled(last > 0);
  spin_->setEnabled(last > 0);
  play_->setEnabled(last > 0);
}

void StageBar::setStep(int step) {
  step = std::clamp(step, 0, slider_->maximum());
  const bool changed = step != spin_->value() || step != slider_->value();
  showStep(step);
  if (changed) emit stepChanged(step);
}

int StageBar::last() const {
  return slider_->maximum();
}

bool StageBar::playing() const {
  return timer_->isActive();
}

bool StageBar::realTime() const {
  return speed_->value() <= 0 && naturalRate_ > 0.0;
}

void StageBar::updateInterval() {
  // At most 60 ticks a second; faster speeds take several steps a tick.
  const int perSecond = speed_->value();
  if (realTime())
    timer_->setInterval(std::max(16, static_cast<int>(1000.0 / naturalRate_)));
  else
    timer_->setInterval(perSecond <= 0 ? 100 : std::max(16, 1000 / perSecond));
}

void StageBar::setNaturalRate(double stepsPerSecond) {
  naturalRate_ = stepsPerSecond > 0.0 && std::isfinite(stepsPerSecond) ? stepsPerSecond : 0.0;
  updateInterval();
  speed_->setSpecialValueText(naturalRate_ > 0.0 ? "real time" : "auto speed");
}

void StageBar::setPlayFrom(int step) {
  step = std::clamp(step, 0, last());
  playTo_ = hasPlayRange() && playTo_ > step ? playTo_ : last();
  playFrom_ = step;
  showStep(this->step());
}

void StageBar::setPlayTo(int step) {
  step = std::clamp(step, 0, last());
  playFrom_ = hasPlayRange() && playFrom_ < step ? playFrom_ : 0;
  playTo_ = step;
  showStep(this->step());
}

void StageBar::clearPlayRange() {
  playFrom_ = playTo_ = -1;
  showStep(step());
}

void StageBar::setPlaying(bool on) {
  // Play starts at the range's first step unless the step shown is inside it, before its end.
  if (on && (step() < playFrom() || step() >= playTo())) setStep(playFrom());
  if (on) {
    clock_.start();
    playStart_ = step();
    timer_->start();
  } else {
    timer_->stop();
  }
  const QSignalBlocker block(play_);
  play_->setChecked(on);
  play_->setIcon(style()->standardIcon(on ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
}

int StageBar::playStride() const {
  const int perSecond = speed_->value();
  if (perSecond <= 0) return std::max(1, slider_->maximum() / 200);  // auto: 20 s a stage
  return std::max(1, static_cast<int>(std::lround(perSecond * timer_->interval() / 1000.0)));
}

void StageBar::tick() {
  const int advanced =
      realTime() ? static_cast<int>(
                       std::floor(static_cast<double>(clock_.elapsed()) * naturalRate_ / 1000.0)) +
                       playStart_
                 : step() + playStride();
  const int next = std::min(std::max(advanced, step()), playTo());
  setStep(next);
  if (next >= playTo()) setPlaying(false);
}

int StageBar::stepsPerSecond() const {
  return speed_ != nullptr ? speed_->value() : 0;
}

}  // namespace vtp::studio
