#pragma once
// Typing into a field as a user does (real key events), for the GUI tests.

#include <QAbstractSpinBox>
#include <QString>
#include <QtTest>

namespace vtp::testing_support {

// Replaces the field's text by typing `text`, then Enter.
inline void typeInto(QAbstractSpinBox* box, const QString& text) {
  box->setFocus();
  box->selectAll();
  QTest::keyClicks(box, text);
  QTest::keyClick(box, Qt::Key_Enter);
}

}  // namespace vtp::testing_support
