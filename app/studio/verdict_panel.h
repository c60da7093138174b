#pragma once
// VerdictPanel: every strategy's verdict on the lab's case, the gap, and the thesis's
// steps as a list with back / forward buttons. Object names for tests: "verdicts"
// (QLabel), "steps" (QListWidget), "stepBack", "stepForward", "stepNone" (buttons),
// "description" (QLabel: an example's description and whether its claims hold).

#include <QWidget>

#include "vtp/geometry/predicate_case.h"

class QLabel;
class QListWidget;
class QPushButton;

namespace vtp::studio {

class VerdictPanel : public QWidget {
  Q_OBJECT

 public:
  explicit VerdictPanel(QWidget* parent = nullptr);

  void showResult(const PredicateResult& r, const ThesisTrace& trace, int step);
  // The case's description and claims checked against r (hidden when it has neither).
  void showClaims(const PredicateCase& c, const PredicateResult& r);
  QString verdictText() const;

 signals:
  // 0 = no step highlighted.
  void stepRequested(int step);

 private:
  QLabel* description_ = nullptr;
  QLabel* verdicts_ = nullptr;
  QLabel* stepInfo_ = nullptr;
  QListWidget* steps_ = nullptr;
  QPushButton* back_ = nullptr;
  QPushButton* forward_ = nullptr;
  QPushButton* none_ = nullptr;
  int step_ = 0;
  int count_ = 0;
  bool updating_ = false;
};

}  // namespace vtp::studio
