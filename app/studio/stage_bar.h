#pragma once
// StageBar: the step player of SPEC 7 — a stage selector, a step slider, a step spin box,
// play/pause (a QTimer that advances the step) at a chosen speed, and "k of n". Widgets are
// named "stageCombo", "stepSlider", "stepSpin", "playButton", "playSpeed", "stepOf".
// A play range (Tools > Play from here / Play to here) makes play start at its first step
// and stop at its last; "k of n, plays a-b" shows it; a new stage or range of steps clears it.

#include <QElapsedTimer>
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
  // The steps play covers: [from, to], or the whole stage (no range: from 0, to last()).
  void setPlayFrom(int step);  // keeps the end when it is after `step`, else plays to the last
  void setPlayTo(int step);    // keeps the start when it is before `step`, else plays from 0
  void clearPlayRange();
  // The stage's own rate in steps per second (the camera stage: the flight's frame rate), or
  // 0. With the speed on auto, play then runs in real time: the step follows the clock, not
  // the timer's ticks, so a slow frame skips frames rather than slowing the flight down.
  void setNaturalRate(double stepsPerSecond);
  // A word after the count ("3 of 7 steps taken"): what the steps are where they are not
  // the stage's own numbering (the Lab's caption says "Step 7 of 8", the thesis's numbers).
  void setCountNote(const QString& note);
  double naturalRate() const { return naturalRate_; }
  bool hasPlayRange() const { return playFrom_ >= 0; }
  int playFrom() const { return playFrom_ >= 0 ? playFrom_ : 0; }
  int playTo() const { return playFrom_ >= 0 ? playTo_ : last(); }
  // The speed box: steps per second, 0 on auto.
  int stepsPerSecond() const;

 signals:
  void stageChanged(const QString& name);
  void stepChanged(int step);

 private:
  QString countNote_;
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
  int playFrom_ = -1, playTo_ = -1;  // -1: no range
  void updateInterval();
  bool realTime() const;
  double naturalRate_ = 0.0;
  QElapsedTimer clock_;  // real-time play: since the play started at playStart_
  int playStart_ = 0;
};

}  // namespace vtp::studio
