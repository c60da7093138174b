#pragma once
// CasePanel: the Predicate Lab's editor for one connection and one obstacle ball, by
// numbers. Every spin box has an object name ("a.x", "b.radius", "ball.radius",
// "focus.z", ...) so tests can drive it. Spin boxes report when editing is finished
// (no keyboard tracking), so one edit is one undo step.

#include <QWidget>

#include <map>

#include "vtp/geometry/predicate_case.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;

namespace vtp::studio {

class CasePanel : public QWidget {
  Q_OBJECT

 public:
  explicit CasePanel(QWidget* parent = nullptr);

  // Shows c without emitting caseEdited.
  void setCase(const PredicateCase& c);
  // The case as the panel shows it (normals normalised; a zero normal keeps the old one).
  PredicateCase currentCase() const;

  QDoubleSpinBox* spinBox(const QString& name) const;

 signals:
  void caseEdited(const vtp::PredicateCase& c);

 private:
  QGroupBox* makeGroup(const QString& title, const QString& prefix, bool withDisk);
  void emitEdited();
  void updateEnabled();
  Vec3 vec(const QString& prefix) const;
  void setVec(const QString& prefix, const Vec3& v);

  PredicateCase base_;  // fields the panel does not edit (segment-frustum balls)
  bool updating_ = false;
  QComboBox* kind_ = nullptr;
  QLineEdit* id_ = nullptr;
  QGroupBox* groupA_ = nullptr;
  QGroupBox* groupB_ = nullptr;
  QGroupBox* parentBox_ = nullptr;
  QGroupBox* focusBox_ = nullptr;
  QLabel* note_ = nullptr;
  std::map<QString, QDoubleSpinBox*> spins_;
};

}  // namespace vtp::studio
