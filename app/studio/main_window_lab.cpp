// MainWindow's Predicate Lab: case files, the Examples menu and the disagreement search;
// the case itself, its undo steps and handles are LabController's.

#include "main_window.h"

#include <QVTKOpenGLNativeWidget.h>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QInputDialog>
#include <QSpinBox>
#include <QStatusBar>
#include <QUndoStack>

#include <vtkCamera.h>
#include <vtkCommand.h>

#include <cmath>

#include "case_panel.h"
#include "disagreement.h"
#include "plan_controller.h"
#include "plan_runner.h"
#include "stage_bar.h"
#include "studio_options.h"
#include "verdict_panel.h"
#include "vtp/camera/camera_controller.h"
#include "vtp/io/predicate_json.h"
#include "vtp/widgets/predicate_view.h"
#include "vtp/widgets/verdict_text.h"
#include "window_parts.h"

namespace vtp::studio {

// One entry per JSON file of datasets/predicate, named after the file.
void MainWindow::buildExamplesMenu(QMenu* menu) {
  const QDir dir(examplesFolder());
  const QStringList files = dir.entryList({"*.json"}, QDir::Files, QDir::Name);
  if (files.isEmpty()) {
    menu->addAction("(no examples in " + dir.path() + ")")->setEnabled(false);
    return;
  }
  menu->setToolTipsVisible(true);
  for (const QString& f : files) {
    const QString path = dir.filePath(f);
    QAction* action = menu->addAction(QFileInfo(f).completeBaseName(), this,
                                      [this, path] { openCaseFile(path); });
    // The example's description as its tooltip and status tip (the first case's).
    try {
      const std::vector<PredicateCase> cases = readPredicateCases(path.toStdString());
      if (!cases.empty() && !cases.front().description.empty()) {
        const QString d = QString::fromStdString(cases.front().description);
        action->setToolTip("<p style='white-space:normal'>" + d.toHtmlEscaped() + "</p>");
        action->setStatusTip(d);
      }
    } catch (const std::exception&) {
      // A broken example still gets its entry: opening it shows the message.
    }
  }
}

bool MainWindow::openCaseFile(const QString& path, const QString& caseId) {
  try {
    const std::vector<PredicateCase> cases = readPredicateCases(path.toStdString());
    if (cases.empty()) throw UsageError("the file has no cases");
    QString id = caseId;
    if (id.isEmpty() && cases.size() > 1 && !quiet_) {
      QStringList ids;
      for (const auto& c : cases)
        ids << QString::fromStdString(c.id);
      bool ok = false;
      id = QInputDialog::getItem(this, "Open case", "The file has several cases; show:", ids, 0,
                                 false, &ok);
      if (!ok) return false;
    }
    const PredicateCase c = studio::loadCase(path.toStdString(), id.toStdString());
    currentPath_ = path;
    setStage("predicate");
    loadCase(c, "Open " + QFileInfo(path).fileName());
    setStep(0);  // a new case opens with no step highlighted, not at the last case's step
    addRecent(path);
    statusBar()->showMessage("Opened " + path + "   " +
                             QString::fromStdString(verdictSummary(view_->result())));
    return true;
  } catch (const std::exception& e) {
    showError("Cannot open case", path + "\n" + QString::fromUtf8(e.what()));
    return false;
  }
}

bool MainWindow::saveCaseFile(const QString& path) {
  try {
    writeFileAtomically(path.toStdString(), toJson(std::vector<PredicateCase>{lab_->current()}));
    currentPath_ = path;
    statusBar()->showMessage("Saved " + path);
    return true;
  } catch (const std::exception& e) {
    showError("Cannot save case", QString::fromUtf8(e.what()));
    return false;
  }
}

void MainWindow::openDialog() {
  const QString path = QFileDialog::getOpenFileName(this, "Open case", examplesFolder(),
                                                    "Predicate cases (*.json);;All files (*)");
  if (!path.isEmpty()) openCaseFile(path);
}

void MainWindow::saveDialog() {
  const QString path = QFileDialog::getSaveFileName(
      this, "Save case",
      currentPath_.isEmpty() ? QString::fromStdString(lab_->current().id) + ".json" : currentPath_,
      "Predicate cases (*.json)");
  if (!path.isEmpty()) saveCaseFile(path);
}

void MainWindow::findDisagreementDialog() {
  QDialog dialog(this);
  dialog.setWindowTitle("Find a disagreement");
  auto* form = new QFormLayout(&dialog);
  auto* first = new QComboBox(&dialog);
  auto* second = new QComboBox(&dialog);
  for (Strategy s : kAllStrategies) {
    first->addItem(QString::fromUtf8(name(s).data()), static_cast<int>(s));
    second->addItem(QString::fromUtf8(name(s).data()), static_cast<int>(s));
  }
  first->setCurrentIndex(0);   // thesis
  second->setCurrentIndex(2);  // hull
  auto* kind = new QComboBox(&dialog);
  kind->addItem("any connection");
  kind->addItem("point-point");
  kind->addItem("point-circle");
  kind->addItem("circle-circle");
  auto* seed = new QSpinBox(&dialog);
  seed->setRange(0, 1'000'000'000);
  seed->setValue(1);
  auto* tries = new QSpinBox(&dialog);
  tries->setRange(1, 10'000'000);
  tries->setValue(200'000);
  form->addRow("First strategy", first);
  form->addRow("Second strategy", second);
  form->addRow("Kind", kind);
  form->addRow("Seed", seed);
  form->addRow("Give up after", tries);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  if (dialog.exec() != QDialog::Accepted) return;

  const auto a = static_cast<Strategy>(first->currentData().toInt());
  const auto b = static_cast<Strategy>(second->currentData().toInt());
  std::optional<CaseKind> k;
  if (kind->currentIndex() > 0) k = static_cast<CaseKind>(kind->currentIndex() - 1);
  QApplication::setOverrideCursor(Qt::WaitCursor);
  const auto found =
      findDisagreement(a, b, static_cast<std::uint64_t>(seed->value()), tries->value(), k);
  QApplication::restoreOverrideCursor();
  if (!found) {
    showError("Find a disagreement", QString("%1 and %2 agree on all %3 cases of seed %4.")
                                         .arg(first->currentText(), second->currentText())
                                         .arg(tries->value())
                                         .arg(seed->value()));
    return;
  }
  loadCase(found->found, "Find a disagreement");
  statusBar()->showMessage(QString("Found after %1 cases: ").arg(found->tries) +
                           QString::fromStdString(verdictSummary(view_->result())));
}

void MainWindow::loadCase(const PredicateCase& c, const QString& undoText) {
  lab_->load(c, undoText);
}

void MainWindow::editCase(const PredicateCase& c, const QString& undoText) {
  lab_->edit(c, undoText);
}

void MainWindow::applyCase(const PredicateCase& c, bool resetCamera) {
  lab_->apply(c, resetCamera);
}

const PredicateCase& MainWindow::currentCase() const {
  return lab_->current();
}

void MainWindow::updateHandles() {
  lab_->setActive(stage() == "predicate");
  planController_->setHandlesEnabled(isPlanStage());
}

}  // namespace vtp::studio
