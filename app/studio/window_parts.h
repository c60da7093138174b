#pragma once
// What the files of MainWindow (main_window*.cpp) share: menu entries and scrolling dock
// panels. Private to vtp-studio.

#include <QAction>
#include <QKeySequence>
#include <QMenu>
#include <QObject>
#include <QScrollArea>
#include <QString>

#include "main_window.h"

namespace vtp::studio {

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
