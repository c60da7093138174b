// The camera stage's timeline strip: time along the flight, focus visible or hidden per
// frame, the current frame marked; laid out in pixels at render time, clicked to seek.

#include <algorithm>
#include <cmath>

#include "colored_quads.h"

#include "../view_text.h"
#include "plan_view_impl.h"

namespace vtp {

using namespace plan_palette;
using view_text::counted;
using view_text::fixed;
using view_text::styleText;

double PlanView::Impl::frameTime(std::size_t i) const {
  const auto& frames = plan->cameraFrames();
  return i < frames.size() ? frames[i].t : timelineEnd();
}

double PlanView::Impl::timelineEnd() const {
  const auto& frames = plan->cameraFrames();
  if (frames.empty()) return 0.0;
  const double dt =
      frames.size() > 1 ? (frames.back().t - frames.front().t) / (frames.size() - 1.0) : 1.0;
  return frames.back().t + (dt > 0.0 ? dt : 1.0);
}

// The strip along the bottom, right of the camera view and left of the axes marker: one cell
// per run of frames with the same focus visibility, the current frame as a yellow bar.
void PlanView::Impl::layoutTimeline(double w, double k, double margin) {
  const auto& frames = plan->cameraFrames();
  const double x0 = (cameraView->GetDraw() ? 0.34 * w : 0.0) + 2.0 * margin;
  const double x1 = std::max(x0 + 40.0, 0.86 * w - margin);
  const double y0 = margin + 2.0 * k, y1 = y0 + 16.0 * k;
  timelineRect[0] = x0;
  timelineRect[1] = y0;
  timelineRect[2] = x1;
  timelineRect[3] = y1;
  const double t0 = frames.front().t, t1 = timelineEnd();
  auto X = [&](double t) { return x0 + (x1 - x0) * (t - t0) / std::max(t1 - t0, 1e-12); };
  ColoredQuads quads;
  auto box = [&](double ax, double ay, double bx, double by, const Color& c) {
    quads.addCorners(ax, ay, bx, by, c);
  };
  box(x0 - 2.0, y0 - 2.0, x1 + 2.0, y1 + 2.0, rgb(0x101010));
  auto seen = [&](std::size_t i) {
    return i < plan->frameFocusVisible.size() && plan->frameFocusVisible[i] != 0;
  };
  for (std::size_t i = 0; i < frames.size();) {
    std::size_t j = i + 1;
    while (j < frames.size() && seen(j) == seen(i))
      ++j;
    box(X(frameTime(i)), y0, X(frameTime(j)), y1, seen(i) ? kTimelineSeen : kTimelineHidden);
    i = j;
  }
  // Whole seconds as ticks below the strip.
  for (double t = std::ceil(t0); t <= t1; t += 1.0)
    box(X(t) - 0.5, y0 - 2.0 - 4.0 * k, X(t) + 0.5, y0 - 2.0, palette::kText);
  const auto f = static_cast<std::size_t>(std::clamp(step, 0, lastStep()));
  const double xc = 0.5 * (X(frameTime(f)) + X(frameTime(f + 1)));
  const double half = std::max(1.5, 1.5 * k);
  box(xc - half - 1.5, y0 - 5.0 * k, xc + half + 1.5, y1 + 5.0 * k, rgb(0x101010));
  box(xc - half, y0 - 4.0 * k, xc + half, y1 + 4.0 * k, palette::kHighlight);
  quads.fill(timelineCells);
  timelineCells->Modified();
  view_text::fitFont(timelineTitle->GetTextProperty(), 13, k);
  view_text::fitFont(timelineTime->GetTextProperty(), 13, k);
  timelineTitle->GetPositionCoordinate()->SetValue(x0, y1 + 5.0 * k);
  timelineTime->GetPositionCoordinate()->SetValue(x1, y1 + 5.0 * k);
  timelineTime->SetInput(
      ("t = " + fixed(frames[f].t) + " of " + fixed(frames.back().t) + " s").c_str());
  // A narrow view (or presentation mode's larger font): the title shortens, then goes,
  // before it runs into the time at the right.
  vtkRenderer* ren = base.renderer();
  double tb[4];
  timelineTime->GetBoundingBox(ren, tb);
  const double room = (tb[1] - tb[0] > 0.0 ? x1 - (tb[1] - tb[0]) : x1) - 8.0 * k - x0;
  for (const char* title : {"timeline (click to seek)", "timeline", ""}) {
    timelineTitle->SetInput(title);
    double bb[4];
    timelineTitle->GetBoundingBox(ren, bb);
    if (*title == '\0' || bb[1] - bb[0] <= room) break;
  }
}

int PlanView::timelineFrameAt(double x, double y) const {
  const Impl& i = *impl_;
  const double* r = i.timelineRect;
  if (!i.shown || !i.plan || i.stage != PlanStage::Camera || !i.timelineOn || r[2] <= r[0])
    return -1;
  constexpr double kSlack = 6.0;  // pixels above and below the strip still seek
  if (x < r[0] - 2.0 || x > r[2] + 2.0 || y < r[1] - kSlack || y > r[3] + kSlack) return -1;
  const auto& frames = i.plan->cameraFrames();
  const double t0 = frames.front().t, t1 = i.timelineEnd();
  const double t = t0 + (t1 - t0) * std::clamp((x - r[0]) / (r[2] - r[0]), 0.0, 1.0);
  // The frame whose cell [t_k, t_k+1) holds t.
  const auto it = std::upper_bound(frames.begin(), frames.end(), t,
                                   [](double v, const CameraFrame& f) { return v < f.t; });
  const int k = static_cast<int>(it - frames.begin()) - 1;
  return std::clamp(k, 0, static_cast<int>(frames.size()) - 1);
}

}  // namespace vtp
