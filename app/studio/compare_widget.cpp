#include "compare_widget.h"

#include <QVTKOpenGLNativeWidget.h>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QTimer>
#include <QVBoxLayout>

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindowInteractor.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "plan_panel.h"
#include "timeline_scrub.h"

namespace vtp::studio {

namespace {

QString sideLabel(int side, const PlanRecords* r) {
  const QString text = QString("%1 (%2)").arg(kCompareLabel[side], side == 0 ? "left" : "right") +
                       (r != nullptr ? ": " + QString::fromStdString(planLabel(*r)) : QString());
  return "<span style='color:" + QString::fromStdString(hexName(kCompareColor[side])) + "'><b>" +
         text.toHtmlEscaped() + "</b></span>";
}

}  // namespace

CompareWidget::CompareWidget(QWidget* parent)
    : QWidget(parent), view_(std::make_unique<CompareView>()) {
  banner_ = new QLabel(this);
  banner_->setObjectName("compare.banner");
  banner_->setTextFormat(Qt::RichText);
  banner_->setWordWrap(true);
  leave_ = new QPushButton("Leave compare mode", this);
  leave_->setObjectName("compare.leave");
  leave_->setToolTip("Back to the single view of the current plan (Esc)");
  leave_->setShortcut(QKeySequence(Qt::Key_Escape));
  connect(leave_, &QPushButton::clicked, this, &CompareWidget::leaveRequested);
  auto* bannerBox = new QWidget(this);
  bannerBox->setObjectName("compare.bannerBox");
  bannerBox->setStyleSheet(
      "#compare\\.bannerBox { background: #2b3038; border-bottom: 2px solid #f0e442; }"
      "#compare\\.bannerBox QLabel { color: #f0f0f0; }");
  auto* top = new QHBoxLayout(bannerBox);
  top->setContentsMargins(8, 4, 8, 4);
  top->addWidget(banner_, 1);
  top->addWidget(leave_);

  auto* split = new QSplitter(Qt::Horizontal, this);
  split->setChildrenCollapsible(false);
  for (int side = 0; side < 2; ++side) {
    auto* w = new QVTKOpenGLNativeWidget(split);
    w->setObjectName(side == 0 ? "compare.viewA" : "compare.viewB");
    w->setMinimumSize(200, 150);
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    w->setRenderWindow(window);
    vtkNew<vtkInteractorStyleTrackballCamera> style;
    w->interactor()->SetInteractorStyle(style);
    view_->attach(side, window);
    style->SetDefaultRenderer(view_->base(side).renderer());
    widgets_[static_cast<std::size_t>(side)] = w;
    split->addWidget(w);
    // After a render of this side: when the shared camera moved, the other side follows.
    auto* observer = vtkCallbackCommand::New();
    observer->SetCallback(&CompareWidget::onRendered);
    observer->SetClientData(this);
    window->AddObserver(vtkCommand::EndEvent, observer);
    renderObservers_[static_cast<std::size_t>(side)] = observer;
    scrubs_[static_cast<std::size_t>(side)] = std::make_unique<TimelineScrub>(
        w->interactor(),
        [this, side](int x, int y) { return view_->view(side).timelineFrameAt(x, y); },
        [this](int frame) { emit seekRequested(frame); });
  }
  split->setSizes({1, 1});
  widgets_[0]->installEventFilter(this);

  table_ = new QLabel(this);
  table_->setObjectName("compare.table");
  table_->setTextFormat(Qt::RichText);
  table_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  table_->setAlignment(Qt::AlignHCenter | Qt::AlignTop);

  // The table under the views in a pane of its own, which scrolls: below the views at its
  // full height it left them some 290 px square at the default window (a new user's trial:
  // legends over half of each, texts too small to read). The views take three quarters of
  // the height to begin with; the splitter's handle gives the table more. (The Plan dock
  // carries the same table.)
  auto* tableArea = new QScrollArea(this);
  tableArea->setObjectName("compare.tableArea");
  tableArea->setWidget(table_);
  tableArea->setWidgetResizable(true);
  tableArea->setFrameShape(QFrame::NoFrame);
  tableArea->setMinimumHeight(60);
  auto* stack = new QSplitter(Qt::Vertical, this);
  stack->setObjectName("compare.stack");
  stack->setChildrenCollapsible(false);
  stack->addWidget(split);
  stack->addWidget(tableArea);
  stack->setStretchFactor(0, 3);
  stack->setStretchFactor(1, 1);
  stack->setSizes({3000, 1000});

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  layout->addWidget(bannerBox);
  layout->addWidget(stack, 1);
  showPlans(nullptr, nullptr);
}

CompareWidget::~CompareWidget() {
  for (std::size_t side = 0; side < 2; ++side) {
    scrubs_[side].reset();
    vtkRenderWindow* window = widgets_[side]->renderWindow();
    window->RemoveObserver(renderObservers_[side]);
    renderObservers_[side]->Delete();
    view_->detach(static_cast<int>(side), window);
  }
}

void CompareWidget::setScene(std::shared_ptr<const TriangleMesh> mesh, const Aabb& domain,
                             const std::string& name) {
  if (mesh == mesh_) return;
  mesh_ = std::move(mesh);
  map_.reset();
  if (mesh_) view_->setScene(*mesh_, domain, name);
  showPlans(nullptr, nullptr);
}

void CompareWidget::setRoadmap(std::shared_ptr<const Roadmap> map) {
  if (map == map_) return;
  map_ = std::move(map);
  view_->setRoadmap(map_);
  showPlans(nullptr, nullptr);
}

void CompareWidget::showPlans(std::shared_ptr<const PlanRecords> a,
                              std::shared_ptr<const PlanRecords> b) {
  view_->setPlans(std::move(a), std::move(b));
  updateTexts();
}

void CompareWidget::setBusy(bool busy) {
  busy_ = busy;
  updateTexts();
}

void CompareWidget::updateTexts() {
  const PlanRecords* a = view_->plan(0);
  const PlanRecords* b = view_->plan(1);
  QString text = "<b>Compare mode</b> &mdash; the same query planned twice: " + sideLabel(0, a) +
                 " &nbsp;vs&nbsp; " + sideLabel(1, b) +
                 ". One camera: orbit either view. The stage bar steps both.";
  if (busy_) text += " <i>(planning...)</i>";
  banner_->setText(text);
  table_->setText(a && b ? comparisonHtml(*a, *b) : QString("<i>No comparison yet.</i>"));
}

void CompareWidget::matchCamera(vtkCamera* from, double aspect) {
  view_->copyCamera(from);
  referenceAngle_ = from->GetViewAngle();
  referenceAspect_ = aspect;
  fitViewAngle();
}

void CompareWidget::fitViewAngle() {
  const QWidget* pane = widgets_[0];
  if (referenceAspect_ <= 0.0 || pane->width() <= 0 || pane->height() <= 0) return;
  // VTK's view angle is vertical: a narrower pane widens it to keep the horizontal extent.
  const double aspect = static_cast<double>(pane->width()) / pane->height();
  const double half = std::tan(referenceAngle_ * std::numbers::pi / 360.0) *
                      std::max(1.0, referenceAspect_ / aspect);
  view_->camera()->SetViewAngle(std::min(120.0, std::atan(half) * 360.0 / std::numbers::pi));
}

bool CompareWidget::eventFilter(QObject* watched, QEvent* event) {
  if (watched == widgets_[0] && event->type() == QEvent::Resize) fitViewAngle();
  return QWidget::eventFilter(watched, event);
}

void CompareWidget::render() {
  for (QVTKOpenGLNativeWidget* w : widgets_)
    w->renderWindow()->Render();
  syncedCamera_ = view_->camera()->GetMTime();
}

void CompareWidget::onRendered(vtkObject* caller, unsigned long, void* self, void*) {
  auto* w = static_cast<CompareWidget*>(self);
  if (w->syncing_ || w->view_->camera()->GetMTime() <= w->syncedCamera_) return;
  const int side = caller == w->widgets_[0]->renderWindow() ? 0 : 1;
  if (w->syncQueued_) return;
  w->syncQueued_ = true;
  // Queued: never render one GL widget from inside another's render.
  QTimer::singleShot(0, w, [w, side] { w->syncFrom(side); });
}

void CompareWidget::syncFrom(int side) {
  syncQueued_ = false;
  syncing_ = true;
  widgets_[static_cast<std::size_t>(1 - side)]->renderWindow()->Render();
  syncing_ = false;
  syncedCamera_ = view_->camera()->GetMTime();
  ++syncRenders_;
}

}  // namespace vtp::studio
