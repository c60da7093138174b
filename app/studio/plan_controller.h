#pragma once
// PlanController: the plan stages of the window — the PlanView over the roadmap view, the
// query (focus, start, goal, obstacles with velocities, strategy, alpha, camera radius),
// handles to drag its points, and planning on a worker thread. Latest request wins: a
// request while a plan runs replaces any pending one (a generation counter orders them),
// and a result older than the one shown is dropped, so the view never freezes during a
// drag and always ends on the last query. Use from the GUI thread.

#include <QObject>

#include <cstdint>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "vtp/planning/planner.h"
#include "vtp/scene/triangle_mesh.h"
#include "vtp/widgets/plan_view.h"

class vtkRenderWindowInteractor;

namespace vtp {
class RoadmapView;
}

namespace vtp::studio {

// Which point of the query a handle moves (index: the obstacle).
enum class PlanHandle { Focus, Start, Goal, Obstacle };

// Everything a plan edit can change: the query and the obstacles' velocities.
struct PlanQueryState {
  Query query;
  std::vector<Obstacle> obstacles;
};

struct PlanHandles;

class PlanController : public QObject {
  Q_OBJECT

 public:
  PlanController(RoadmapView& base, vtkRenderWindowInteractor* interactor,
                 QObject* parent = nullptr);
  ~PlanController() override;

  PlanView& view() { return *view_; }

  // The scene and its roadmap (nullptr clears); a new roadmap makes a new planner.
  void setScene(std::shared_ptr<const TriangleMesh> mesh);
  void setRoadmap(std::shared_ptr<const Roadmap> map);
  bool canPlan() const { return static_cast<bool>(setup_); }

  // The query; setQuery replans when a roadmap is there.
  void setQuery(const Query& q, const std::vector<Obstacle>& obstacles);
  const Query& query() const { return query_; }
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  PlanQueryState state() const { return {query_, obstacles_}; }
  void restore(const PlanQueryState& s) { setQuery(s.query, s.obstacles); }

  // Starts (or queues) a plan of the current query; false without a roadmap.
  bool requestPlan();
  bool busy() const { return running_; }
  std::uint64_t requestedGeneration() const { return requested_; }
  const std::shared_ptr<const PlanRecords>& latest() const { return latest_; }

  // Compare mode: the current query planned again with another strategy and alpha, on a
  // worker; `compared` delivers both plans (the current one first). A request while a
  // comparison runs is queued (latest wins); results of an older scene or roadmap are
  // dropped. False without a roadmap.
  bool requestCompare(Strategy strategy, double alpha);
  bool comparing() const { return comparing_ || comparePending_; }
  Strategy compareStrategy() const { return compareStrategy_; }
  double compareAlpha() const { return compareAlpha_; }

  // Query edits (each replans and emits `edited`).
  void addObstacle();  // a ball at the middle of the current path (or of start and goal)
  bool deleteObstacle(int k);
  bool setObstacle(int k, double radius, const Vec3& velocity);

  // Handles: on in the plan stages.
  void setHandlesEnabled(bool on);
  // A handle drag (the handle observers call this): Start/Interaction/End. The query
  // follows the drag live; the end of the drag is one `edited`.
  void handleMoved(PlanHandle role, int index, unsigned long event, const double position[3]);

 signals:
  void planned(std::shared_ptr<const PlanRecords> records);
  void queryChanged();
  // A user's edit is complete (obstacle added, deleted or edited, a handle dropped): `text`
  // names it, `before` is the state before it (the window makes it an undo step).
  void edited(const QString& text, const vtp::studio::PlanQueryState& before);
  void compared(std::shared_ptr<const PlanRecords> a, std::shared_ptr<const PlanRecords> b);

 private:
  struct Setup;
  void startWorker(std::uint64_t generation);
  void startCompare();
  void onFinished(std::shared_ptr<PlanRecords> records);
  void rebuildHandles();
  void placeHandles();

  RoadmapView& base_;
  vtkRenderWindowInteractor* interactor_;
  std::unique_ptr<PlanView> view_;
  std::unique_ptr<PlanHandles> handles_;
  std::shared_ptr<const TriangleMesh> mesh_;
  std::shared_ptr<const Setup> setup_;
  Query query_;
  std::vector<Obstacle> obstacles_;
  std::shared_ptr<const PlanRecords> latest_;
  std::thread worker_;
  std::thread compareWorker_;
  bool comparing_ = false;
  bool comparePending_ = false;
  Strategy compareStrategy_ = Strategy::Hull;
  double compareAlpha_ = 1.0;
  std::uint64_t compareGeneration_ = 0;
  bool running_ = false;
  bool pending_ = false;
  bool handlesOn_ = false;
  bool dragging_ = false;
  PlanQueryState dragBefore_;  // the state when the current drag began
  std::uint64_t requested_ = 0;
  std::uint64_t shown_ = 0;
};

}  // namespace vtp::studio
