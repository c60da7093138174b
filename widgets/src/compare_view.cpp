#include "vtp/widgets/compare_view.h"

#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <array>

namespace vtp {

struct CompareView::Impl {
  // Views before the plan views that draw over them (members are destroyed in reverse).
  std::array<RoadmapView, 2> bases;
  std::array<std::unique_ptr<PlanView>, 2> views;
  std::array<std::shared_ptr<const PlanRecords>, 2> plans;
  PlanStage stage = PlanStage::Search;
  int step = 0;

  void apply() {
    for (auto& v : views) {
      v->setStage(stage);
      v->setStep(step);
    }
  }
};

CompareView::CompareView() : impl_(std::make_unique<Impl>()) {
  for (int side = 0; side < 2; ++side) {
    RoadmapView& b = impl_->bases[static_cast<std::size_t>(side)];
    b.setStage(RoadmapStage::Scene);
    auto v = std::make_unique<PlanView>(b);
    v->setShown(true);
    v->setCompareLabel(kCompareLabel[side], kCompareColor[side]);
    impl_->views[static_cast<std::size_t>(side)] = std::move(v);
  }
  // One camera for both sides.
  impl_->bases[1].renderer()->SetActiveCamera(impl_->bases[0].renderer()->GetActiveCamera());
  impl_->bases[1].labelRenderer()->SetActiveCamera(impl_->bases[0].renderer()->GetActiveCamera());
}

CompareView::~CompareView() {
  for (auto& v : impl_->views)
    v.reset();
}

void CompareView::setScene(const TriangleMesh& mesh, const Aabb& domain, const std::string& name) {
  for (RoadmapView& b : impl_->bases) {
    b.setScene(mesh, domain, name);
    b.setStage(RoadmapStage::Scene);
  }
  setPlans(nullptr, nullptr);
}

void CompareView::setRoadmap(std::shared_ptr<const Roadmap> map) {
  for (RoadmapView& b : impl_->bases) {
    b.setRoadmap(map);
    b.setStage(RoadmapStage::Scene);
  }
  setPlans(nullptr, nullptr);
}

void CompareView::setPlans(std::shared_ptr<const PlanRecords> a,
                           std::shared_ptr<const PlanRecords> b) {
  impl_->plans = {std::move(a), std::move(b)};
  for (std::size_t side = 0; side < 2; ++side)
    impl_->views[side]->setPlan(impl_->plans[side]);
  impl_->apply();
}

const PlanRecords* CompareView::plan(int side) const {
  return impl_->plans[static_cast<std::size_t>(side)].get();
}

void CompareView::setStage(PlanStage s) {
  impl_->stage = s;
  impl_->apply();
}

PlanStage CompareView::stage() const {
  return impl_->stage;
}

void CompareView::setStep(int step) {
  impl_->step = std::max(0, step);
  for (auto& v : impl_->views)
    v->setStep(impl_->step);
}

int CompareView::step() const {
  return std::min(impl_->step, lastStep());
}

int CompareView::lastStep() const {
  return std::max(impl_->views[0]->lastStep(), impl_->views[1]->lastStep());
}

RoadmapView& CompareView::base(int side) {
  return impl_->bases[static_cast<std::size_t>(side)];
}

PlanView& CompareView::view(int side) {
  return *impl_->views[static_cast<std::size_t>(side)];
}

vtkCamera* CompareView::camera() const {
  return impl_->bases[0].renderer()->GetActiveCamera();
}

void CompareView::setCamera(const Vec3& position, const Vec3& focalPoint, const Vec3& up) {
  impl_->bases[0].setCamera(position, focalPoint, up);
  impl_->bases[1].renderer()->ResetCameraClippingRange();
}

void CompareView::copyCamera(vtkCamera* from) {
  if (from == nullptr || from == camera()) return;
  camera()->DeepCopy(from);
  for (RoadmapView& b : impl_->bases)
    b.renderer()->ResetCameraClippingRange();
}

void CompareView::resetCamera(double aspect, int widthPx) {
  impl_->bases[0].resetCamera(aspect, widthPx);
  impl_->bases[1].renderer()->ResetCameraClippingRange();
}

void CompareView::attach(int side, vtkRenderWindow* window) {
  base(side).attach(window);
  view(side).attachCameraView(window);
}

void CompareView::detach(int side, vtkRenderWindow* window) {
  view(side).detachCameraView(window);
  base(side).detach(window);
}

std::string CompareView::tableText() const {
  const PlanRecords* a = plan(0);
  const PlanRecords* b = plan(1);
  if (a == nullptr || b == nullptr) return "no comparison";
  const std::vector<ComparisonRow> rows = comparisonRows(*a, *b);
  const std::string ha = std::string("A: ") + planLabel(*a),
                    hb = std::string("B: ") + planLabel(*b);
  std::size_t wn = 0, wa = ha.size(), wb = hb.size();
  for (const auto& r : rows) {
    wn = std::max(wn, r.name.size());
    wa = std::max(wa, r.a.size());
    wb = std::max(wb, r.b.size());
  }
  auto pad = [](const std::string& s, std::size_t w, bool right) {
    const std::string fill(w > s.size() ? w - s.size() : 0, ' ');
    return right ? fill + s : s + fill;
  };
  std::string out = pad("", wn, false) + "   " + pad(ha, wa, true) + "   " + pad(hb, wb, true);
  for (const auto& r : rows) {  // appended: GCC 12 warns of a false -Wrestrict for "\n" + ...
    out += '\n';
    out += pad(r.name, wn, false) + "   " + pad(r.a, wa, true) + "   " + pad(r.b, wb, true);
  }
  return out;
}

}  // namespace vtp
