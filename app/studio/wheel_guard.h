#pragma once
// WheelGuard: a spin box or combo box in a dock takes the mouse wheel only when it has the
// keyboard focus (a click or Tab gave it); otherwise the wheel scrolls the dock it sits in.
// Without it, scrolling the Plan dock edited whatever field passed under the pointer and
// replanned (the newcomer's walk-through). Installed on the application by the window.

#include <QAbstractScrollArea>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QEvent>
#include <QObject>
#include <QWidget>

namespace vtp::studio {

class WheelGuard : public QObject {
 public:
  using QObject::QObject;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    // The wheel alone must not give these fields the focus (their default, Qt::WheelFocus).
    if (event->type() == QEvent::Polish) {
      if (auto* f = qobject_cast<QWidget*>(watched);
          f != nullptr && (qobject_cast<QAbstractSpinBox*>(f) || qobject_cast<QComboBox*>(f)))
        f->setFocusPolicy(Qt::StrongFocus);
      return false;
    }
    if (event->type() != QEvent::Wheel) return false;
    auto* w = qobject_cast<QWidget*>(watched);
    // The spin box's own line edit gets the wheel first: judge the box.
    if (w != nullptr && qobject_cast<QAbstractSpinBox*>(w->parentWidget()) != nullptr)
      w = w->parentWidget();
    if (w == nullptr || w->hasFocus() ||
        (qobject_cast<QAbstractSpinBox*>(w) == nullptr && qobject_cast<QComboBox*>(w) == nullptr))
      return false;
    // Unfocused: the scroll area around it scrolls instead.
    for (QWidget* p = w->parentWidget(); p != nullptr; p = p->parentWidget())
      if (auto* area = qobject_cast<QAbstractScrollArea*>(p)) {
        QApplication::sendEvent(area->viewport(), event);
        break;
      }
    return true;
  }
};

}  // namespace vtp::studio
