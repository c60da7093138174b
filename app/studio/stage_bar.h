#pragma once
// StageBar: the step player of SPEC 7 — a stage selector, a step slider, a step spin box,
// play/pause (a QTimer that advances the step) at a chosen speed, and "k of n". Widgets are
// named "stageCombo", "stepSlider", "stepSpin", "playButton", "playSpeed", "stepOf".

#include <QWidget>

class QComboBox;
class QLabel;
class QSlider;
class QSpinBox;
class QTimer;
class QToolButton;

namespace vtp::studio {

class StageBar : public QWidget {
  Q_OBJECT

 public:
  explicit StageBar(QWidget* parent = nullptr);

  QString stage() const;
  void setStage(const QString& name);  // emits stageChanged when it changes
  int step() const;
  int last() const;  // the last step of the range
  // The range 0..last and the current step, without emitting stepChanged.
  void setRange(int last, int step);
  void setStep(int step);  // emits stepChanged when it changes
  bool playing() const;
  void setPlaying(bool on);
  // Steps per timer tick while playing (a play of a stage takes about 200 ticks).
  int playStride() const;

 signals:
  void stageChanged(const QString& name);
  void stepChanged(int step);

 private:
  void tick();
  void showStep(int step);
  QComboBox* stages_;
  QSlider* slider_;
  QSpinBox* spin_;
  QSpinBox* speed_ = nullptr;  // steps per second; 0: auto
  QToolButton* play_;
  QLabel* of_;
  QTimer* timer_;
  bool updating_ = false;
};

}  // namespace vtp::studio
