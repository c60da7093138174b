// Drives the Predicate Lab like a user: opens an example, edits a spin box, undoes,
// steps through the thesis steps, checks the verdict panel and grabs a screenshot.

#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QDialog>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QLabel>
#include <QListWidget>
#include <QMap>
#include <QMenu>
#include <QMenuBar>
#include <QProgressDialog>
#include <QPushButton>
#include <QRegularExpression>
#include <QSet>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>
#include <functional>

#include <vtkCommand.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <cmath>
#include <fstream>

#include "case_panel.h"
#include "disagreement.h"
#include "main_window.h"
#include "verdict_panel.h"
#include "vtp/widgets/offscreen.h"
#include "vtp/widgets/predicate_view.h"
#include "vtp/widgets/verdict_text.h"
#include "widget_point.h"

using namespace vtp;
using namespace vtp::studio;

class PredicateLabTest : public QObject {
  Q_OBJECT

 private slots:
  void init();
  void cleanup();
  void editingAValueChangesTheVerdicts();
  void steppingHighlightsTheSteps();
  void screenshotIsNotTrivial();
  void badFilesAreRefusedWithoutACrash();
  void saveAndReopen();
  void findDisagreementFindsOne();
  void draggingAHandleIsOneUndoStep();
  void examplesMenuListsTheDatasets();
  void editingAnExampleShowsWhichClaimsNoLongerHold();
  void anExampleOpensWithNoStepHighlighted();
  void tickingFocusUsesAFocusMadeForThisCase();
  void verdictColoursAreReadableOnThePanel();
  void helpExplainsTheStageAndTheWords();
  void aStageExportsAsAnImageSequence();
  void explainGivesEachThesisStepsNumbers();
  void presentationModeNeverNarrowsTheDocks();

 private:
  QString example(const QString& name) const { return QDir(examplesFolder()).filePath(name); }
  QString verdicts() const { return window_->findChild<QLabel*>("verdicts")->text(); }
  MainWindow* window_ = nullptr;
};

void PredicateLabTest::init() {
  window_ = new MainWindow;
  window_->setQuiet(true);
  window_->resize(1200, 800);
  window_->show();
  QVERIFY(QTest::qWaitForWindowExposed(window_));
  QVERIFY(window_->openCaseFile(example("ball-in-region-1.json")));
}

void PredicateLabTest::cleanup() {
  delete window_;
  window_ = nullptr;
}

void PredicateLabTest::editingAValueChangesTheVerdicts() {
  const QString before = verdicts();
  QVERIFY(before.contains("region 1"));
  QVERIFY(before.contains("HIT"));
  const int undoBefore = window_->undoStack()->count();

  // Move the ball far away along x: every strategy misses.
  QDoubleSpinBox* x = window_->findChild<QDoubleSpinBox*>("ball.x");
  QVERIFY(x);
  x->setValue(5.0);
  QCOMPARE(window_->currentCase().ball.center.x, 5.0);
  const QString after = verdicts();
  QVERIFY(after != before);
  QVERIFY(after.contains("outside"));
  QVERIFY(!after.contains("HIT"));
  QCOMPARE(window_->undoStack()->count(), undoBefore + 1);

  // Undo restores the case, the panel and the verdicts; redo repeats the edit.
  window_->undoStack()->undo();
  QCOMPARE(window_->currentCase().ball.center.x, 0.0);
  QCOMPARE(x->value(), 0.0);
  QCOMPARE(verdicts(), before);
  window_->undoStack()->redo();
  QCOMPARE(x->value(), 5.0);
}

void PredicateLabTest::steppingHighlightsTheSteps() {
  auto* forward = window_->findChild<QPushButton*>("stepForward");
  auto* back = window_->findChild<QPushButton*>("stepBack");
  auto* steps = window_->findChild<QListWidget*>("steps");
  QVERIFY(forward && back && steps);
  const int count = window_->predicateView().stepCount();
  QVERIFY(count >= 2);
  QCOMPARE(steps->count(), count);
  QCOMPARE(window_->step(), 0);
  QVERIFY(!back->isEnabled());

  QTest::mouseClick(forward, Qt::LeftButton);
  QCOMPARE(window_->step(), 1);
  QCOMPARE(steps->currentRow(), 0);
  QTest::mouseClick(forward, Qt::LeftButton);
  QCOMPARE(window_->step(), 2);
  QCOMPARE(steps->currentRow(), 1);
  QTest::mouseClick(back, Qt::LeftButton);
  QCOMPARE(window_->step(), 1);

  // Selecting a row in the list highlights that step; forward stops at the last one.
  steps->setCurrentRow(count - 1);
  QCOMPARE(window_->step(), count);
  QVERIFY(!forward->isEnabled());
}

void PredicateLabTest::screenshotIsNotTrivial() {
  window_->setStep(3);
  const QImage image = window_->grabView().convertToFormat(QImage::Format_RGB32);
  QVERIFY(!image.isNull());
  QVERIFY(image.width() > 200 && image.height() > 200);
  QSet<QRgb> colours;
  int yellowish = 0;
  for (int y = 0; y < image.height(); y += 2)
    for (int x = 0; x < image.width(); x += 2) {
      const QRgb c = image.pixel(x, y);
      colours.insert(c);
      if (qRed(c) > 180 && qGreen(c) > 170 && qBlue(c) < 120) ++yellowish;
    }
  QVERIFY2(colours.size() > 200, qPrintable(QString("only %1 colours").arg(colours.size())));
  QVERIFY2(yellowish > 20, "the highlighted step (yellow) is not in the picture");

  // The whole window, for a person to look at (not compared).
  window_->grab().save("predicate_lab_window.png");

  QTemporaryDir dir;
  const QString path = dir.filePath("shot.png");
  QVERIFY(window_->exportScreenshot(path));
  QVERIFY(QImage(path).size() == image.size());
}

void PredicateLabTest::badFilesAreRefusedWithoutACrash() {
  QTemporaryDir dir;
  const QString bad = dir.filePath("bad.json");
  std::ofstream(bad.toStdString()) << R"({"cases": [{"id": "q", "kind": "circle-circle"}]})";
  const PredicateCase before = window_->currentCase();
  QVERIFY(!window_->openCaseFile(bad));
  QVERIFY(window_->lastError().contains("bad.json"));
  QVERIFY(!window_->openCaseFile(dir.filePath("missing.json")));
  QVERIFY(!window_->openCaseFile(example("ball-in-region-1.json"), "no-such-id"));
  QCOMPARE(window_->currentCase().ball.radius, before.ball.radius);
}

void PredicateLabTest::saveAndReopen() {
  window_->findChild<QDoubleSpinBox*>("ball.radius")->setValue(0.4);
  QTemporaryDir dir;
  const QString path = dir.filePath("saved.json");
  QVERIFY(window_->saveCaseFile(path));
  QVERIFY(window_->openCaseFile(example("ccc-disjoint.json")));
  QVERIFY(window_->openCaseFile(path));
  QCOMPARE(window_->currentCase().ball.radius, 0.4);
  QCOMPARE(window_->currentCase().id, std::string("ball-in-region-1"));
}

void PredicateLabTest::findDisagreementFindsOne() {
  const auto found = findDisagreement(Strategy::Hull, Strategy::Segment, 7, 10'000);
  QVERIFY(found.has_value());
  QVERIFY(strategiesDisagree(evaluate(found->found), Strategy::Hull, Strategy::Segment));
  window_->loadCase(found->found, "Find a disagreement");
  QVERIFY(strategiesDisagree(window_->predicateView().result(), Strategy::Hull, Strategy::Segment));
  // Deterministic in the seed.
  const auto again = findDisagreement(Strategy::Hull, Strategy::Segment, 7, 10'000);
  QCOMPARE(again->tries, found->tries);
}

// The ball's handle dragged with the mouse on the 3D view (press on it, five moves,
// release): the Case dock follows live, the drag is one undo step, Ctrl+Z takes it back.
void PredicateLabTest::draggingAHandleIsOneUndoStep() {
  const int undoBefore = window_->undoStack()->count();
  QVTKOpenGLNativeWidget* w = window_->viewWidget();
  QVERIFY(!window_->grabView().isNull());  // rendered: the handles are placed
  vtkRenderer* ren = window_->predicateView().renderer();
  const Vec3 b0 = window_->currentCase().ball.center;
  const QPoint at = testing_support::widgetPointOf(ren, w, b0);
  QTest::mouseMove(w, at);
  QTest::mousePress(w, Qt::LeftButton, Qt::NoModifier, at);
  double live = b0.x;
  for (int k = 1; k <= 5; ++k) {
    QTest::mouseMove(w, at + QPoint(12 * k, 0));
    live = window_->findChild<QDoubleSpinBox*>("ball.x")->value();
  }
  QTest::mouseRelease(w, Qt::LeftButton, Qt::NoModifier, at + QPoint(60, 0));
  QVERIFY2(std::abs(live - b0.x) > 1e-3, "the Case dock did not follow the drag");
  const Vec3 b1 = window_->currentCase().ball.center;
  QVERIFY2(distance(b1, b0) > 1e-3, "the ball's handle did not follow the drag");
  QCOMPARE(window_->undoStack()->count(), undoBefore + 1);
  QCOMPARE(window_->undoStack()->text(undoBefore), QString("Move the ball"));
  w->setFocus();
  QTest::keyClick(w, Qt::Key_Z, Qt::ControlModifier);
  QCOMPARE(window_->currentCase().ball.center, b0);
}

void PredicateLabTest::examplesMenuListsTheDatasets() {
  QMenu* examples = nullptr;
  for (QAction* a : window_->menuBar()->actions())
    if (a->text().remove('&') == "Examples") examples = a->menu();
  QVERIFY(examples);
  const QStringList files = QDir(examplesFolder()).entryList({"*.json"}, QDir::Files);
  QVERIFY(files.size() >= 10);
  QCOMPARE(examples->actions().size(), files.size());
  auto* description = window_->findChild<QLabel*>("description");
  QVERIFY(description);
  for (QAction* a : examples->actions()) {
    a->trigger();
    QVERIFY2(window_->lastError().isEmpty(), qPrintable(a->text() + ": " + window_->lastError()));
    QCOMPARE(QString::fromStdString(window_->currentCase().id), a->text());
    // Each example says what it shows (the menu's tooltip and the Verdicts panel), and
    // that its claims hold.
    QVERIFY2(a->toolTip().size() > 40, qPrintable(a->text()));
    QVERIFY2(description->isVisible(), qPrintable(a->text()));
    QVERIFY2(description->text().contains("claims hold"), qPrintable(description->text()));
  }
}

// Typing a new ball center into the Case panel moves ball-in-region-2's ball out of the
// hull: the panel then names the claims that no longer hold.
void PredicateLabTest::editingAnExampleShowsWhichClaimsNoLongerHold() {
  QVERIFY(window_->openCaseFile(example("ball-in-region-2.json")));
  auto* description = window_->findChild<QLabel*>("description");
  QVERIFY(description && description->text().contains("claims hold"));
  auto* x = window_->findChild<QDoubleSpinBox*>("ball.x");
  QVERIFY(x);
  x->setFocus();
  x->selectAll();
  QTest::keyClicks(x, "9");
  QTest::keyClick(x, Qt::Key_Return);
  QCOMPARE(window_->currentCase().ball.center.x, 9.0);
  QVERIFY2(description->text().contains("do not hold"), qPrintable(description->text()));
  QVERIFY2(description->text().contains("hull: claimed HIT, got miss"),
           qPrintable(description->text()));
}

// Stepping one example with the keyboard (Ctrl+Right on the 3D view: the step keys did
// nothing while the view had the focus), then opening another: the new one opens with no
// step highlighted (it opened at "8 of 8").
void PredicateLabTest::anExampleOpensWithNoStepHighlighted() {
  QVERIFY(window_->openCaseFile(example("ball-in-region-1.json")));
  QWidget* viewWidget = window_->findChild<QVTKOpenGLNativeWidget*>();
  QVERIFY(viewWidget);
  viewWidget->setFocus();
  for (int k = 0; k < 8; ++k)
    QTest::keyClick(viewWidget, Qt::Key_Right, Qt::ControlModifier);
  QCOMPARE(window_->step(), 8);
  // The count is of the steps the case takes (the caption numbers them as the thesis does:
  // "3 of 7" beside "Step 3 of 8" read as a contradiction).
  auto* of = window_->findChild<QLabel*>("stepOf");
  QVERIFY(of);
  QVERIFY2(of->text().endsWith("of 8 steps taken"), qPrintable(of->text()));
  QVERIFY(window_->openCaseFile(example("ball-in-region-2.json")));
  QCOMPARE(window_->step(), 0);
}

// A case without a focus, opened after one with a focus: ticking "Focus point" (Space on
// the box) gives a focus placed for this case, not the previous case's (it silently was).
void PredicateLabTest::tickingFocusUsesAFocusMadeForThisCase() {
  QVERIFY(window_->openCaseFile(example("shadow-frustum.json")));
  QVERIFY(window_->currentCase().focus.has_value());
  const Vec3 oldFocus = *window_->currentCase().focus;
  QVERIFY(window_->openCaseFile(example("ball-in-region-1.json")));
  QVERIFY(!window_->currentCase().focus.has_value());
  auto* box = window_->findChild<QGroupBox*>("focusBox");
  QVERIFY(box);
  box->setFocus();
  QTest::keyClick(box, Qt::Key_Space);
  QVERIFY(box->isChecked());
  QVERIFY(window_->currentCase().focus.has_value());
  const Vec3 f = *window_->currentCase().focus;
  QVERIFY2(distance(f, oldFocus) > 1e-6, "the previous case's focus was used");
  const PredicateCase c = window_->currentCase();
  const Vec3 mid = (c.diskA.center + c.diskB.center) * 0.5;
  QVERIFY(std::abs(f.x - mid.x) < 1e-4 && std::abs(f.y - mid.y) < 1e-4);  // the fields' 4 decimals
  QVERIFY(f.z > mid.z);
}

// WCAG 2 contrast ratio of two colours.
double contrast(const QColor& a, const QColor& b) {
  auto luminance = [](const QColor& c) {
    auto lin = [](double v) {
      return v <= 0.03928 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
    };
    return 0.2126 * lin(c.redF()) + 0.7152 * lin(c.greenF()) + 0.0722 * lin(c.blueF());
  };
  const double la = luminance(a), lb = luminance(b);
  return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

// The Verdicts panel's HIT and miss colours read on its background (WCAG AA, 4.5:1): the
// pale green "miss" was 1.55:1 and the salmon "HIT" 1.98:1 on the panel.
void PredicateLabTest::verdictColoursAreReadableOnThePanel() {
  QVERIFY(window_->openCaseFile(example("ball-in-region-2.json")));  // HIT and miss both
  auto* verdicts = window_->findChild<QLabel*>("verdicts");
  QVERIFY(verdicts);
  const QColor background = verdicts->palette().color(QPalette::Window);
  const QRegularExpression colour("color:(#[0-9a-fA-F]{6})");
  int seen = 0;
  for (auto it = colour.globalMatch(verdicts->text()); it.hasNext(); ++seen) {
    const QColor c(it.next().captured(1));
    QVERIFY2(contrast(c, background) >= 4.5,
             qPrintable(QString("%1 on %2: %3:1")
                            .arg(c.name(), background.name())
                            .arg(contrast(c, background), 0, 'f', 2)));
  }
  QVERIFY(seen >= 2);
}

// Help: F1 on the 3D view explains the stage shown; Shift+F1 opens the glossary, which
// explains every word the issue lists. No visible text or tooltip speaks of "SPEC".
void PredicateLabTest::helpExplainsTheStageAndTheWords() {
  QWidget* viewWidget = window_->findChild<QVTKOpenGLNativeWidget*>();
  viewWidget->setFocus();
  auto shownHelp = [&]() -> QDialog* {
    for (QDialog* d : window_->findChildren<QDialog*>("helpDialog"))
      if (d->isVisible()) return d;
    return nullptr;
  };
  QTest::keyClick(viewWidget, Qt::Key_F1);
  auto* dialog = shownHelp();
  QVERIFY(dialog);
  auto* text = dialog->findChild<QTextBrowser*>("helpText");
  QVERIFY(text->toPlainText().contains("Predicate Lab"));
  dialog->close();
  QApplication::processEvents();
  QTest::keyClick(viewWidget, Qt::Key_F1, Qt::ShiftModifier);
  dialog = shownHelp();
  QVERIFY(dialog);
  const QString glossary = dialog->findChild<QTextBrowser*>("helpText")->toPlainText();
  for (const char* term : {"portal", "CCC", "regions 1 to 4", "frustum", "occlusion map", "texel",
                           "subDivide", "alpha", "rc", "regions13", "hull"})
    QVERIFY2(glossary.contains(term), term);
  dialog->close();
  for (QWidget* w : window_->findChildren<QWidget*>()) {
    QString shown = w->toolTip();
    if (auto* l = qobject_cast<QLabel*>(w)) shown += l->text();
    if (auto* g = qobject_cast<QGroupBox*>(w)) shown += g->title();
    QVERIFY2(!shown.contains("SPEC "), qPrintable(w->objectName() + ": " + shown));
  }
}

// File > Export stage as images: every step of the lab's case as predicate_0000.png, ...;
// the first and last differ (the highlighted step), and the step shown is kept.
void PredicateLabTest::aStageExportsAsAnImageSequence() {
  QVERIFY(window_->openCaseFile(example("ball-in-region-1.json")));
  window_->setStep(3);
  QTemporaryDir dir;
  QCOMPARE(window_->exportStageImages(dir.path(), 0, 8), 9);
  QCOMPARE(window_->step(), 3);
  const QStringList files = QDir(dir.path()).entryList({"predicate_*.png"}, QDir::Files);
  QCOMPARE(files.size(), 9);
  const QImage first(dir.filePath("predicate_0000.png")), last(dir.filePath("predicate_0008.png"));
  QVERIFY(!first.isNull() && first.size() == last.size());
  QVERIFY(first != last);
  // Cancelled part way (the dialog's Cancel clicked after a few images): the folder is as
  // it was, the earlier export's images untouched, no new image and no temporary left
  // (Cancel had left the images written so far and said "Exported 49 images").
  const QByteArray before = [&] {
    QFile f(dir.filePath("predicate_0002.png"));
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
  }();
  QTemporaryDir fresh;
  bool clicked = false;
  std::function<void()> cancelSoon = [&] {
    auto* dialog = window_->findChild<QProgressDialog*>();
    if (dialog != nullptr && dialog->isVisible() && dialog->value() >= 3) {
      for (QPushButton* b : dialog->findChildren<QPushButton*>())
        if (b->text().contains("Cancel")) {
          QTest::mouseClick(b, Qt::LeftButton);
          clicked = true;
          return;
        }
    }
    QTimer::singleShot(5, cancelSoon);
  };
  QTimer::singleShot(0, cancelSoon);
  QCOMPARE(window_->exportStageImages(fresh.path(), 0, 7, 1), 0);
  QVERIFY(clicked);
  QCOMPARE(QDir(fresh.path()).entryList(QDir::Files | QDir::Hidden).size(), 0);
  QVERIFY2(window_->statusBar()->currentMessage().contains("cancelled"),
           qPrintable(window_->statusBar()->currentMessage()));
  QFile again(dir.filePath("predicate_0002.png"));
  QVERIFY(again.open(QIODevice::ReadOnly) && again.readAll() == before);
  // The export dialogs start where the last export went (each began in its own place).
  window_->rememberExportFolder(fresh.filePath("shot.png"));
  QCOMPARE(QDir(window_->exportFolder()), QDir(fresh.path()));
  window_->rememberExportFolder(dir.path() + "/");
  QCOMPARE(QDir(window_->exportFolder()), QDir(dir.path()));
}

// The Explain dock, stepped with the keyboard on the 3D view: each thesis step's words carry
// the numbers that decided it, recomputed here from the step's recorded points (step 1: the
// centers' distance against R + r; step 7: |Pm| against |PQ|, P the foot on the axis, Q the
// closest approach), and say whether the step decides.
void PredicateLabTest::explainGivesEachThesisStepsNumbers() {
  QVERIFY(window_->openCaseFile(example("ball-in-region-1.json")));  // thesis HIT at step 8
  QTextBrowser* explain = window_->explainPanel();
  QVERIFY(explain);
  QVERIFY(explain->isVisible());
  QVERIFY2(explain->toPlainText().contains("The thesis's procedure says hit, decided at step 8"),
           qPrintable(explain->toPlainText()));
  const ThesisTrace& trace = window_->predicateView().trace();
  QVERIFY(trace.size() >= 8);
  const Ball& ball = window_->currentCase().ball;
  auto g4 = [](double v) { return QString::asprintf("%.4g", v); };
  QWidget* viewWidget = window_->findChild<QVTKOpenGLNativeWidget*>();
  viewWidget->setFocus();
  QTest::keyClick(viewWidget, Qt::Key_Right, Qt::ControlModifier);
  QCOMPARE(window_->step(), 1);
  QString text = explain->toPlainText();
  QVERIFY2(text.contains(
               "Thesis step 1 (bounding sphere of the CCC against the obstacle): they meet; goes "
               "on to step 2"),
           qPrintable(text));
  const Ball& bound = trace[0].balls.at(0);
  QVERIFY2(text.contains("d = " + g4(distance(bound.center, ball.center))), qPrintable(text));
  QVERIFY2(text.contains("R + r = " + g4(bound.radius + ball.radius)), qPrintable(text));
  QVERIFY2(text.contains("does not decide"), qPrintable(text));
  for (int k = 1; k < 7; ++k)
    QTest::keyClick(viewWidget, Qt::Key_Right, Qt::ControlModifier);
  QCOMPARE(window_->step(), 7);
  text = explain->toPlainText();
  const ThesisStep& seven = trace[6];
  QCOMPARE(seven.number, 7);
  QVERIFY(seven.points.size() >= 2);
  const Vec3 p = seven.points[0], q = seven.points[1];
  QVERIFY2(text.contains("|Pm| = " + g4(distance(p, ball.center))), qPrintable(text));
  QVERIFY2(text.contains("|PQ| = " + g4(distance(p, q))), qPrintable(text));
  QVERIFY2(text.contains("inside the volume"), qPrintable(text));
  QVERIFY2(text.contains("thesis 3.4.1, step 7") && text.contains("appendix A.3"),
           qPrintable(text));
  QTest::keyClick(viewWidget, Qt::Key_Right, Qt::ControlModifier);
  text = explain->toPlainText();
  QVERIFY2(text.contains("region 1") && text.contains("This step decides: hit"), qPrintable(text));
}

int main(int argc, char** argv) {
  vtp::disableMultisampling();
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  PredicateLabTest test;
  return QTest::qExec(&test, argc, argv);
}

// F5 in the Lab at 1280 x 800 (the newcomer's walk-through: the Case and Verdicts docks got
// narrower, 410 to 330 px, and their texts were cut): every side dock is at least as wide
// as before; F5 again restores the layout.
void PredicateLabTest::presentationModeNeverNarrowsTheDocks() {
  window_->resize(1280, 800);
  QApplication::processEvents();
  QTest::qWait(200);  // a wider window fits its side docks once the resizes settle (80 ms)
  // The user widened the docks (as the newcomer's were, 410 and 390 px).
  QList<QDockWidget*> sides;
  for (QDockWidget* d : window_->findChildren<QDockWidget*>()) {
    const Qt::DockWidgetArea area = window_->dockWidgetArea(d);
    if (d->isVisible() && (area == Qt::LeftDockWidgetArea || area == Qt::RightDockWidgetArea))
      sides << d;
  }
  QList<int> wide;
  for (int k = 0; k < sides.size(); ++k)
    wide << 400;
  window_->resizeDocks(sides, wide, Qt::Horizontal);
  QApplication::processEvents();
  QMap<QString, int> before;
  for (QDockWidget* d : window_->findChildren<QDockWidget*>()) {
    const Qt::DockWidgetArea area = window_->dockWidgetArea(d);
    if (d->isVisible() && (area == Qt::LeftDockWidgetArea || area == Qt::RightDockWidgetArea))
      before[d->objectName()] = d->width();
  }
  QVERIFY(!before.isEmpty());
  QWidget* view = window_->viewWidget();
  view->setFocus();
  QTest::keyClick(view, Qt::Key_F5);
  QVERIFY(window_->presentationMode());
  QTest::qWait(50);  // the docks are fitted once laid out
  for (auto it = before.begin(); it != before.end(); ++it) {
    auto* d = window_->findChild<QDockWidget*>(it.key());
    QVERIFY2(
        d->width() >= it.value(),
        qPrintable(QString("%1: %2 px, was %3").arg(it.key()).arg(d->width()).arg(it.value())));
  }
  QTest::keyClick(view, Qt::Key_F5);
  QVERIFY(!window_->presentationMode());
  QTest::qWait(50);
  for (auto it = before.begin(); it != before.end(); ++it)
    QCOMPARE(window_->findChild<QDockWidget*>(it.key())->width(), it.value());
}

#include "predicate_lab_test.moc"
