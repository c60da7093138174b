#include "verdict_panel.h"

#include <QFontDatabase>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

#include "vtp/widgets/color.h"
#include "vtp/widgets/verdict_text.h"

namespace vtp::studio {

VerdictPanel::VerdictPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  description_ = new QLabel(this);
  description_->setObjectName("description");
  description_->setWordWrap(true);
  description_->setTextFormat(Qt::RichText);
  description_->setVisible(false);
  layout->addWidget(description_);
  verdicts_ = new QLabel(this);
  verdicts_->setObjectName("verdicts");
  verdicts_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  verdicts_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  verdicts_->setTextFormat(Qt::RichText);
  layout->addWidget(verdicts_);

  layout->addWidget(
      new QLabel("<b>Thesis steps</b> (select one to highlight what it computed)", this));
  steps_ = new QListWidget(this);
  steps_->setObjectName("steps");
  // Long steps wrap ("=> HIT" at the end of a line must stay in view).
  steps_->setWordWrap(true);
  steps_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  steps_->setResizeMode(QListView::Adjust);
  layout->addWidget(steps_, 1);
  stepInfo_ = new QLabel(this);
  stepInfo_->setWordWrap(true);
  layout->addWidget(stepInfo_);

  auto* buttons = new QHBoxLayout;
  back_ = new QPushButton("< Back", this);
  back_->setObjectName("stepBack");
  none_ = new QPushButton("None", this);
  none_->setObjectName("stepNone");
  forward_ = new QPushButton("Forward >", this);
  forward_->setObjectName("stepForward");
  // Ctrl+Left / Ctrl+Right are the window's Tools > Step back / forward (one binding: a
  // second one here made both ambiguous, so neither key did anything).
  back_->setToolTip("Step back (Ctrl+Left)");
  forward_->setToolTip("Step forward (Ctrl+Right)");
  buttons->addWidget(back_);
  buttons->addWidget(none_);
  buttons->addWidget(forward_);
  layout->addLayout(buttons);

  connect(back_, &QPushButton::clicked, this,
          [this] { emit stepRequested(std::max(0, step_ - 1)); });
  connect(forward_, &QPushButton::clicked, this,
          [this] { emit stepRequested(std::min(count_, step_ + 1)); });
  connect(none_, &QPushButton::clicked, this, [this] { emit stepRequested(0); });
  connect(steps_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (!updating_ && row >= 0) emit stepRequested(row + 1);
  });
}

void VerdictPanel::showClaims(const PredicateCase& c, const PredicateResult& r) {
  QString html;
  if (!c.description.empty()) html = QString::fromStdString(c.description).toHtmlEscaped();
  if (!c.expect.empty()) {
    const std::vector<std::string> unmet = unmetClaims(c.expect, r);
    if (!html.isEmpty()) html += "<br>";
    if (unmet.empty()) {
      html += "<span style='color:#166b31'><b>The example's claims hold.</b></span>";
    } else {
      html += "<span style='color:#b3261e'><b>Claims that do not hold now:</b>";
      for (const std::string& u : unmet)
        html += "<br>&nbsp;&nbsp;" + QString::fromStdString(u).toHtmlEscaped();
      html += "</span>";
    }
  }
  description_->setText(html);
  description_->setVisible(!html.isEmpty());
}

void VerdictPanel::showResult(const PredicateResult& r, const ThesisTrace& trace, int step) {
  updating_ = true;
  step_ = step;
  count_ = static_cast<int>(trace.size());

  // Verdict lines, HIT and miss in the palette's colours; on a light panel their darker
  // variants (the 3D view's pale green and salmon are made for its dark background and
  // read at a contrast of 1.6 and 2.0 on the panel; these keep WCAG AA, 4.5).
  const bool light = palette().color(QPalette::Window).lightness() > 128;
  const QString hit = light ? "#b3261e" : QString::fromStdString(hexName(palette::kHit));
  const QString miss = light ? "#166b31" : QString::fromStdString(hexName(palette::kMiss));
  QString lines = QString::fromStdString(verdictLines(r)).toHtmlEscaped();
  lines.replace(" ", "&nbsp;").replace("\n", "<br>");
  lines.replace("HIT&nbsp;", QString("<span style='color:%1'><b>HIT</b></span>&nbsp;").arg(hit));
  lines.replace("miss", QString("<span style='color:%1'>miss</span>").arg(miss));
  QString head;
  if (r.kind == CaseKind::CircleCircle)
    head += QString("disks %1<br>").arg(r.overlapping ? "overlap" : "are disjoint");
  if (r.kind != CaseKind::SegmentFrustum)
    head += r.pointRegion > 0 ? QString("ball center in region %1<br>").arg(r.pointRegion)
                              : QString("ball center outside the volume<br>");
  verdicts_->setText("<div style='font-family:monospace'>" + head + lines + "</div>");

  steps_->clear();
  for (const ThesisStep& s : trace) {
    QString t = QString("%1. %2").arg(s.number).arg(QString::fromUtf8(s.title));
    if (s.decided) t += s.result ? "  => HIT" : "  => miss";
    steps_->addItem(t);
  }
  steps_->setCurrentRow(step - 1);
  stepInfo_->setText(step > 0
                         ? QString::fromStdString(stepText(trace, step, thesisStepCount(r.kind)))
                         : QString("No step highlighted (%1 %2).")
                               .arg(count_)
                               .arg(count_ == 1 ? "step" : "steps"));
  back_->setEnabled(step > 0);
  forward_->setEnabled(step < count_);
  none_->setEnabled(step > 0);
  updating_ = false;
}

QString VerdictPanel::verdictText() const {
  return verdicts_->text();
}

}  // namespace vtp::studio
