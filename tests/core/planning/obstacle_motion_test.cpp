// A moving obstacle's place in time (planning/path.h): a velocity, or keyframes held before
// the first and after the last and linear in between; moves(); and movedTo, which the GUI
// uses when an obstacle is dragged: keyframes go with it (they were dropped, so that the
// GUI flew a keyframed obstacle as a still one while `vtp plan --time` moved it).

#include <gtest/gtest.h>

#include "vtp/planning/path.h"

namespace vtp {
namespace {

Obstacle keyframed() {
  return Obstacle{Ball{{9, 9, 9}, 0.5}, {}, {{1.0, {0, 0, 0}}, {3.0, {2, 0, 0}}, {4.0, {2, 4, 0}}}};
}

TEST(ObstacleMotion, KeyframesAreHeldOutsideTheirTimesAndLinearBetween) {
  const Obstacle o = keyframed();
  EXPECT_EQ(o.at(0.0).center, (Vec3{0, 0, 0}));  // before the first: held (not `ball`)
  EXPECT_EQ(o.at(2.0).center, (Vec3{1, 0, 0}));
  EXPECT_EQ(o.at(3.5).center, (Vec3{2, 2, 0}));
  EXPECT_EQ(o.at(10.0).center, (Vec3{2, 4, 0}));
  EXPECT_EQ(o.at(2.0).radius, 0.5);
  const Obstacle v{Ball{{1, 2, 3}, 0.25}, {0.5, 0, -1}, {}};
  EXPECT_EQ(v.at(2.0).center, (Vec3{2, 2, 1}));
}

TEST(ObstacleMotion, MovesWhenItsVelocityOrItsKeyframesSaySo) {
  EXPECT_TRUE(keyframed().moves());
  EXPECT_FALSE((Obstacle{Ball{{1, 2, 3}, 0.25}, {}, {}}).moves());
  EXPECT_TRUE((Obstacle{Ball{{1, 2, 3}, 0.25}, {0, 0, 1e-9}, {}}).moves());
  // Keyframes at one place: still (a velocity beside keyframes is not used).
  EXPECT_FALSE(
      (Obstacle{Ball{{1, 2, 3}, 0.25}, {1, 0, 0}, {{0.0, {5, 5, 5}}, {2.0, {5, 5, 5}}}}).moves());
}

TEST(ObstacleMotion, ADraggedObstacleTakesItsMotionWithIt) {
  const Obstacle o = keyframed();
  const Obstacle m = movedTo(o, Ball{{1, 1, 0}, 0.75});  // dragged by (1, 1, 0), radius 0.75
  for (const double t : {0.0, 1.0, 2.0, 3.5, 4.0, 10.0}) {
    EXPECT_EQ(m.at(t).center, (o.at(t).center + Vec3{1, 1, 0})) << "t = " << t;
    EXPECT_EQ(m.at(t).radius, 0.75);
  }
  ASSERT_EQ(m.keyframes.size(), 3u);
  EXPECT_EQ(m.keyframes[1].t, 3.0);
  // A velocity goes on from the new place.
  const Obstacle v =
      movedTo(Obstacle{Ball{{1, 2, 3}, 0.25}, {0.5, 0, 0}, {}}, Ball{{0, 0, 0}, 0.25});
  EXPECT_EQ(v.at(2.0).center, (Vec3{1, 0, 0}));
  // Put where it already is: unchanged.
  const Obstacle same = movedTo(o, o.at(0.0));
  for (std::size_t k = 0; k < o.keyframes.size(); ++k)
    EXPECT_EQ(same.keyframes[k].center, o.keyframes[k].center);
}

}  // namespace
}  // namespace vtp
