// vtp-studio: the GUI (main window with the Predicate Lab), or with --screenshot a
// headless renderer of the same view for the screenshot tests.

#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QSurfaceFormat>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "headless.h"
#include "main_window.h"
#include "studio_options.h"
#include "vtp/widgets/offscreen.h"
#include "x_display.h"

int main(int argc, char** argv) {
  using namespace vtp::studio;
  StudioOptions options;
  try {
    options = parseOptions(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const UsageError& e) {
    std::cerr << "vtp-studio: " << e.what() << '\n' << usage();
    return 2;
  }
  if (options.help) {
    std::cout << usage();
    return 0;
  }
  if (!options.screenshot.empty()) return runScreenshot(options, std::cerr);
  if (!options.explain.empty()) return runExplain(options, std::cout, std::cerr);
  if (!options.shots.empty()) return runShots(options.shots, options.outDir, std::cout, std::cerr);

  // The window on X (Qt's default platform here): without an X server Qt aborts.
  const char* platform = std::getenv("QT_QPA_PLATFORM");
  const bool otherPlatform =
      (platform != nullptr && *platform != '\0' && std::string(platform) != "xcb") ||
      std::any_of(argv + 1, argv + argc, [](const char* a) {
        return std::string(a) == "-platform" || std::string(a) == "-display";  // Qt's
      });
  if (!otherPlatform) {
    const std::string problem = xDisplayProblem();
    if (!problem.empty()) {
      std::cerr << "vtp-studio: the window's " << problem << '\n';
      return 2;
    }
  }
  // Before any window and before QApplication (STACK-NOTES).
  vtp::disableMultisampling();
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setApplicationName("VTP Studio");
  QApplication::setOrganizationName("vtp");  // QSettings: recent files
  MainWindow window;
  if (isRoadmapStage(options.stage)) {
    if (!options.scenario.empty()) window.openAnyFile(QString::fromStdString(options.scenario));
    window.setStage(QString::fromStdString(options.stage));
  } else if (isPlanStage(options.stage)) {
    // The plan stages need the roadmap: a scenario without a roadmap file is built (the
    // plan follows when the build ends).
    if (!options.scenario.empty() && window.openAnyFile(QString::fromStdString(options.scenario)) &&
        !window.roadmap())
      window.startBuild();
    window.setStage(QString::fromStdString(options.stage));
    if (options.stepGiven) window.setStepOfNextPlan(options.step);
  } else if (!options.scenario.empty()) {
    window.openCaseFile(QString::fromStdString(options.scenario),
                        QString::fromStdString(options.caseId));
  }
  window.setStep(options.step);
  window.show();
  return QApplication::exec();
}
