#pragma once
// What the files of MainWindow (main_window*.cpp) share: the view's draggable handles,
// menu entries and scrolling dock panels. Private to vtp-studio.

#include <QAction>
#include <QKeySequence>
#include <QMenu>
#include <QObject>
#include <QScrollArea>
#include <QString>

#include <vtkCommand.h>
#include <vtkHandleWidget.h>
#include <vtkPointHandleRepresentation3D.h>
#include <vtkSmartPointer.h>

#include <vector>

#include "main_window.h"

namespace vtp::studio {

// Forwards a handle widget's interaction events to the window.
class HandleObserver : public vtkCommand {
 public:
  static HandleObserver* New() { return new HandleObserver; }
  void Execute(vtkObject* caller, unsigned long event, void*) override {
    auto* w = vtkHandleWidget::SafeDownCast(caller);
    if (!w || !window) return;
    double p[3];
    w->GetHandleRepresentation()->GetWorldPosition(p);
    window->handleMoved(role, event, p);
  }
  MainWindow* window = nullptr;
  HandleRole role = HandleRole::Ball;
};

struct ViewHandles {
  struct Handle {
    HandleRole role;
    vtkSmartPointer<vtkHandleWidget> widget;
    vtkSmartPointer<vtkPointHandleRepresentation3D> rep;
    vtkSmartPointer<HandleObserver> observer;
  };
  std::vector<Handle> handles;
};

// A menu entry with a shortcut calling f.
template <typename Ctx, typename F>
QAction* addItem(QMenu* menu, const QString& text, const QKeySequence& key, Ctx* ctx, F f) {
  QAction* a = menu->addAction(text);
  a->setShortcut(key);
  QObject::connect(a, &QAction::triggered, ctx, f);
  return a;
}

// A dock's panel inside a scroll area: a tall or wide panel scrolls instead of growing
// the window past the screen (at 1280 x 800 every stage fits).
inline QScrollArea* scrolling(QWidget* panel) {
  auto* area = new QScrollArea;
  area->setWidget(panel);
  area->setWidgetResizable(true);
  area->setFrameShape(QFrame::NoFrame);
  return area;
}

}  // namespace vtp::studio
