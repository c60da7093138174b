#include "plan_controller.h"

#include <QMetaObject>

#include <vtkCommand.h>
#include <vtkHandleWidget.h>
#include <vtkPointHandleRepresentation3D.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkSmartPointer.h>

#include "plan_runner.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/widgets/color.h"
#include "vtp/widgets/roadmap_view.h"

namespace vtp::studio {

// What a plan needs, shared with the worker (outlives a scene change mid-plan).
struct PlanController::Setup {
  std::shared_ptr<const Roadmap> map;
  std::shared_ptr<const TriangleMesh> mesh;
  std::unique_ptr<RayScene> scene;
  std::unique_ptr<Planner> planner;
};

namespace {

class PlanHandleObserver : public vtkCommand {
 public:
  static PlanHandleObserver* New() { return new PlanHandleObserver; }
  void Execute(vtkObject* caller, unsigned long event, void*) override {
    auto* w = vtkHandleWidget::SafeDownCast(caller);
    if (!w || !controller) return;
    double p[3];
    w->GetHandleRepresentation()->GetWorldPosition(p);
    controller->handleMoved(role, index, event, p);
  }
  PlanController* controller = nullptr;
  PlanHandle role = PlanHandle::Focus;
  int index = 0;
};

}  // namespace

struct PlanHandles {
  struct Handle {
    PlanHandle role;
    int index;
    vtkSmartPointer<vtkHandleWidget> widget;
    vtkSmartPointer<vtkPointHandleRepresentation3D> rep;
    vtkSmartPointer<PlanHandleObserver> observer;
  };
  std::vector<Handle> handles;
};

PlanController::PlanController(RoadmapView& base, vtkRenderWindowInteractor* interactor,
                               QObject* parent)
    : QObject(parent),
      base_(base),
      interactor_(interactor),
      view_(std::make_unique<PlanView>(base)),
      handles_(std::make_unique<PlanHandles>()) {}

PlanController::~PlanController() {
  if (worker_.joinable()) worker_.join();
  if (compareWorker_.joinable()) compareWorker_.join();
  for (auto& h : handles_->handles) {
    h.widget->EnabledOff();
    h.widget->RemoveAllObservers();
  }
}

void PlanController::setScene(std::shared_ptr<const TriangleMesh> mesh) {
  mesh_ = std::move(mesh);
  setup_.reset();
  latest_.reset();
  ++compareGeneration_;
  comparePending_ = false;
  shown_ = requested_;  // a plan still running is of the old scene: dropped when it ends
  view_->setPlan(nullptr);
}

void PlanController::setRoadmap(std::shared_ptr<const Roadmap> map) {
  setup_.reset();
  latest_.reset();
  ++compareGeneration_;
  comparePending_ = false;
  shown_ = requested_;  // a plan still running is of the old roadmap: dropped when it ends
  view_->setPlan(nullptr);
  if (!map || !mesh_) return;
  auto s = std::make_shared<Setup>();
  s->map = std::move(map);
  s->mesh = mesh_;
  s->scene = std::make_unique<RayScene>(*s->mesh);
  s->planner = std::make_unique<Planner>(*s->map, *s->scene);
  setup_ = std::move(s);
}

void PlanController::setQuery(const Query& q, const std::vector<Obstacle>& obstacles) {
  const bool countChanged = q.obstacles.size() != query_.obstacles.size();
  query_ = q;
  obstacles_ = obstacles;
  obstacles_.resize(query_.obstacles.size());
  for (std::size_t k = 0; k < obstacles_.size(); ++k)
    obstacles_[k] = movedTo(obstacles_[k], query_.obstacles[k]);
  if (countChanged || handles_->handles.empty()) rebuildHandles();
  placeHandles();
  emit queryChanged();
  if (!requestPlan()) view_->setQueryPreview(query_);
}

bool PlanController::requestPlan() {
  if (!setup_) return false;
  ++requested_;
  if (running_) {
    pending_ = true;  // the latest query runs when the current plan ends
    return true;
  }
  startWorker(requested_);
  return true;
}

void PlanController::startWorker(std::uint64_t generation) {
  if (worker_.joinable()) worker_.join();
  running_ = true;
  pending_ = false;
  std::shared_ptr<const Setup> setup = setup_;
  const Query q = query_;
  const std::vector<Obstacle> obstacles = obstacles_;
  worker_ = std::thread([this, setup, q, obstacles, generation] {
    std::shared_ptr<PlanRecords> r;
    try {
      r = runPlan(*setup->planner, q, obstacles, generation);
    } catch (const std::exception& e) {
      r = std::make_shared<PlanRecords>();
      r->generation = generation;
      r->query = q;
      r->result.reason = std::string("planning failed: ") + e.what();
    }
    // Queued to the GUI thread; dropped if the controller is gone (it joins first).
    QMetaObject::invokeMethod(
        this, [this, r] { onFinished(r); }, Qt::QueuedConnection);
  });
}

void PlanController::onFinished(std::shared_ptr<PlanRecords> records) {
  if (worker_.joinable()) worker_.join();
  running_ = false;
  if (pending_ && setup_) startWorker(requested_);
  pending_ = false;
  if (records->generation <= shown_) return;  // an older request than the one shown
  shown_ = records->generation;
  latest_ = records;
  view_->setPlan(latest_);
  emit planned(latest_);
}

bool PlanController::requestCompare(Strategy strategy, double alpha) {
  if (!setup_) return false;
  compareStrategy_ = strategy;
  compareAlpha_ = alpha;
  if (comparing_) {
    comparePending_ = true;  // runs with the latest query when the current one ends
    return true;
  }
  startCompare();
  return true;
}

void PlanController::startCompare() {
  if (compareWorker_.joinable()) compareWorker_.join();
  comparing_ = true;
  comparePending_ = false;
  std::shared_ptr<const Setup> setup = setup_;
  Query a = query_;
  Query b = query_;
  b.strategy = compareStrategy_;
  b.alpha = compareAlpha_;
  const std::vector<Obstacle> obstacles = obstacles_;
  const std::uint64_t generation = compareGeneration_;
  compareWorker_ = std::thread([this, setup, a, b, obstacles, generation] {
    std::shared_ptr<const PlanRecords> ra, rb;
    try {
      ra = runPlan(*setup->planner, a, obstacles);
      rb = runPlan(*setup->planner, b, obstacles);
    } catch (const std::exception&) {
      ra = rb = nullptr;
    }
    QMetaObject::invokeMethod(
        this,
        [this, ra, rb, generation] {
          if (compareWorker_.joinable()) compareWorker_.join();
          comparing_ = false;
          if (comparePending_ && setup_) startCompare();
          // Plans of an older scene or roadmap are dropped.
          if (ra && rb && generation == compareGeneration_) emit compared(ra, rb);
        },
        Qt::QueuedConnection);
  });
}

void PlanController::addObstacle() {
  Query q = query_;
  Vec3 c = (q.start + q.goal) * 0.5;
  if (latest_ && latest_->result.status == PlanResult::Status::Ok) {
    const auto& nodes = latest_->result.coarse.nodes;
    c = nodes[nodes.size() / 2].point;
  }
  q.obstacles.push_back(Ball{c, std::max(0.2, q.cameraRadius)});
  std::vector<Obstacle> obs = obstacles_;
  obs.push_back(Obstacle{q.obstacles.back(), {}, {}});
  const PlanQueryState before = state();
  setQuery(q, obs);
  emit edited(QString("Add obstacle O%1").arg(q.obstacles.size() - 1), before);
}

bool PlanController::deleteObstacle(int k) {
  if (k < 0 || k >= static_cast<int>(query_.obstacles.size())) return false;
  Query q = query_;
  std::vector<Obstacle> obs = obstacles_;
  q.obstacles.erase(q.obstacles.begin() + k);
  obs.erase(obs.begin() + k);
  const PlanQueryState before = state();
  setQuery(q, obs);
  emit edited(QString("Delete obstacle O%1").arg(k), before);
  return true;
}

bool PlanController::setObstacle(int k, double radius, const Vec3& velocity) {
  if (k < 0 || k >= static_cast<int>(query_.obstacles.size()) || !(radius > 0.0)) return false;
  Query q = query_;
  std::vector<Obstacle> obs = obstacles_;
  q.obstacles[static_cast<std::size_t>(k)].radius = radius;
  Obstacle& o = obs[static_cast<std::size_t>(k)];
  o.velocity = velocity;
  // A velocity replaces the keyframes (the panel shows a keyframed obstacle's as 0: editing
  // its radius keeps them).
  if (!(velocity == Vec3{})) o.keyframes.clear();
  const PlanQueryState before = state();
  setQuery(q, obs);
  emit edited(QString("Edit obstacle O%1").arg(k), before);
  return true;
}

void PlanController::rebuildHandles() {
  for (auto& h : handles_->handles) {
    h.widget->EnabledOff();
    h.widget->RemoveAllObservers();
  }
  handles_->handles.clear();
  std::vector<std::pair<PlanHandle, int>> roles = {
      {PlanHandle::Focus, 0}, {PlanHandle::Start, 0}, {PlanHandle::Goal, 0}};
  for (int k = 0; k < static_cast<int>(query_.obstacles.size()); ++k)
    roles.push_back({PlanHandle::Obstacle, k});
  for (const auto& [role, index] : roles) {
    PlanHandles::Handle h{role, index, vtkSmartPointer<vtkHandleWidget>::New(),
                          vtkSmartPointer<vtkPointHandleRepresentation3D>::New(),
                          vtkSmartPointer<PlanHandleObserver>::New()};
    const Color c = role == PlanHandle::Obstacle ? palette::kBall
                    : role == PlanHandle::Focus  ? rgb(0xCC79A7)
                                                 : palette::kDisk;
    h.rep->AllOff();
    h.rep->SetHandleSize(30);
    h.rep->GetProperty()->SetColor(c.r, c.g, c.b);
    h.rep->GetProperty()->SetLineWidth(2.0);
    h.rep->GetSelectedProperty()->SetColor(palette::kHighlight.r, palette::kHighlight.g,
                                           palette::kHighlight.b);
    if (interactor_ != nullptr) h.widget->SetInteractor(interactor_);
    h.widget->SetCurrentRenderer(base_.renderer());
    h.widget->SetRepresentation(h.rep);
    h.observer->controller = this;
    h.observer->role = role;
    h.observer->index = index;
    for (unsigned long e : {vtkCommand::StartInteractionEvent, vtkCommand::InteractionEvent,
                            vtkCommand::EndInteractionEvent})
      h.widget->AddObserver(e, h.observer);
    handles_->handles.push_back(h);
  }
  setHandlesEnabled(handlesOn_);
}

void PlanController::placeHandles() {
  for (auto& h : handles_->handles) {
    Vec3 p;
    switch (h.role) {
      case PlanHandle::Focus:
        p = query_.focus;
        break;
      case PlanHandle::Start:
        p = query_.start;
        break;
      case PlanHandle::Goal:
        p = query_.goal;
        break;
      case PlanHandle::Obstacle:
        if (h.index < static_cast<int>(query_.obstacles.size()))
          p = query_.obstacles[static_cast<std::size_t>(h.index)].center;
        break;
    }
    double pos[3] = {p.x, p.y, p.z};
    h.rep->SetWorldPosition(pos);
  }
}

void PlanController::setHandlesEnabled(bool on) {
  handlesOn_ = on;
  for (auto& h : handles_->handles)
    if (h.widget->GetInteractor() != nullptr) h.widget->SetEnabled(on ? 1 : 0);
}

void PlanController::handleMoved(PlanHandle role, int index, unsigned long event,
                                 const double position[3]) {
  if (!dragging_) {
    dragBefore_ = state();
    dragging_ = true;
  }
  if (event == vtkCommand::StartInteractionEvent) return;
  const Vec3 p{position[0], position[1], position[2]};
  Query q = query_;
  switch (role) {
    case PlanHandle::Focus:
      q.focus = p;
      break;
    case PlanHandle::Start:
      q.start = p;
      break;
    case PlanHandle::Goal:
      q.goal = p;
      break;
    case PlanHandle::Obstacle: {
      if (index < 0 || index >= static_cast<int>(q.obstacles.size())) {
        if (event == vtkCommand::EndInteractionEvent) dragging_ = false;
        return;
      }
      // An obstacle slides in the horizontal plane (+Y is up): a drag on the screen, whose
      // plane faces the camera, would otherwise lift or sink it.
      Vec3& c = q.obstacles[static_cast<std::size_t>(index)].center;
      c = {p.x, c.y, p.z};
      break;
    }
  }
  // Live: every move replans (coalesced while a plan runs).
  setQuery(q, obstacles_);
  if (event != vtkCommand::EndInteractionEvent) return;
  dragging_ = false;
  static const char* const kNames[] = {"focus", "start", "goal", "obstacle"};
  QString text = QString("Move ") + kNames[static_cast<int>(role)];
  if (role == PlanHandle::Obstacle) text += QString(" O%1").arg(index);
  emit edited(text, dragBefore_);
}

}  // namespace vtp::studio
