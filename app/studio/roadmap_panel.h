#pragma once
// RoadmapPanel: the roadmap build parameters (r_min, r_max, coverage, seed, rejection
// budget, camera radius, visibility rays K, threads) and the Build button. Widgets are
// named "param.<field>" and "buildButton" for tests. A user's edit of a field says what the
// parameters were before it (settingsEdited: the window's undo step); setSettings does not.

#include <QWidget>

#include "scene_document.h"

class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace vtp::studio {

class RoadmapPanel : public QWidget {
  Q_OBJECT

 public:
  explicit RoadmapPanel(QWidget* parent = nullptr);

  BuildSettings settings() const;
  void setSettings(const BuildSettings& s);
  // The scene's length unit (buildSettingsOf's): r_min, r_max and the camera radius in it
  // (ranges, steps and the " m" or " units" suffix). Before setSettings; no signal.
  void setLengthUnit(double unit);
  // While a build runs the button is disabled.
  void setBuilding(bool building);
  // One line under the button: the last build's figures, or an error.
  void setSummary(const QString& text);
  // The scenario's description above the parameters (hidden when empty).
  void setDescription(const QString& text);
  // A notice about the scene at the top ("upAxisNotice") with a button that acts on it
  // ("upAxisButton", `action` its text; noticeAccepted when pressed); hidden when `text` is
  // empty.
  void setNotice(const QString& text, const QString& action);

 signals:
  void buildRequested();
  void noticeAccepted();
  // The user changed `field` (its label, "r min"); `before` is the parameters before.
  void settingsEdited(const vtp::studio::BuildSettings& before, const QString& field);

 private:
  QDoubleSpinBox* rMin_;
  QDoubleSpinBox* rMax_;
  QDoubleSpinBox* coverage_;
  QSpinBox* seed_;
  QSpinBox* budget_;
  QDoubleSpinBox* cameraRadius_;
  QSpinBox* rays_;
  QSpinBox* threads_;
  QPushButton* build_;
  QLabel* description_ = nullptr;
  QLabel* notice_ = nullptr;
  QPushButton* noticeAction_ = nullptr;
  QLabel* summary_;
  BuildSettings shown_;  // what the fields held after the last edit or setSettings
  // What setSettings was given: a default r_min (one that may be halved where the free
  // space is narrower, build_recipe.h) stays one while its field is not edited.
  BuildSettings given_;
  bool setting_ = false;  // setSettings is filling the fields
};

}  // namespace vtp::studio
