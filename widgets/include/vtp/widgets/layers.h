#pragma once
// Layers: core records registered on a renderer under a name, each one VTK actor with a
// colour, an opacity and a visibility, in the spirit of Polyscope's
// register-a-structure-then-style-it:
//
//   Layers layers(renderer);
//   layers.addDisk("disk A", ccc.a).color(palette::kDisk);
//   layers.addHull("region 1", hullOfPieces(p[0], p[1])).color(palette::kRegion[1]).opacity(0.4);
//
// Sizes of glyphs (points, tubes) are in world units and given by setGlyphScale().
// Not thread-safe; use from the thread that renders.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "vtp/geometry/ball.h"
#include "vtp/geometry/disk.h"
#include "vtp/geometry/shadow_frustum.h"
#include "vtp/widgets/color.h"
#include "vtp/widgets/convex_hull.h"

#include <vtkSmartPointer.h>

class vtkProp;
class vtkRenderer;

namespace vtp {

class Layer {
 public:
  Layer(std::string name, std::vector<vtkSmartPointer<vtkProp>> props);
  ~Layer();
  Layer(const Layer&) = delete;
  Layer& operator=(const Layer&) = delete;

  const std::string& name() const { return name_; }
  Layer& color(const Color& c);
  // Opacity of the layer's surface (its first prop); rims and labels stay opaque.
  Layer& opacity(double o);
  Layer& visible(bool v);
  Layer& specular(double s);
  Layer& wireframe(bool w);
  bool isVisible() const { return visible_; }
  // The VTK props of this layer (an actor, or an actor and its labels).
  const std::vector<vtkSmartPointer<vtkProp>>& props() const { return props_; }

 private:
  std::string name_;
  std::vector<vtkSmartPointer<vtkProp>> props_;
  bool visible_ = true;
};

class Layers {
 public:
  explicit Layers(vtkRenderer* renderer);
  ~Layers();
  Layers(const Layers&) = delete;
  Layers& operator=(const Layers&) = delete;

  // Where labels go: a renderer drawn after the scene's with the same camera and a cleared
  // depth buffer (labelRenderer()), so that a label is never hidden, or cut, by the geometry
  // it names (a focus label inside its sphere, a marker name behind a disk's rim). nullptr:
  // the scene's renderer.
  void setLabelRenderer(vtkRenderer* r) { labelRenderer_ = r; }

  // World size of point glyphs; tubes are a third of it.
  void setGlyphScale(double s) { glyph_ = s; }
  double glyphScale() const { return glyph_; }

  Layer& addHull(const std::string& name, const HullMesh& mesh);
  Layer& addBall(const std::string& name, const Ball& b, int resolution = 48);
  // Many balls as one actor (glyphs of one sphere scaled by each radius): thousands of
  // obstacles as separate actors took minutes to draw and to release.
  Layer& addBalls(const std::string& name, std::span<const Ball> balls, int resolution = 16);
  // The disk as a translucent face with a tube along its rim.
  Layer& addDisk(const std::string& name, const Disk& d);
  // The rim only (circles computed by a step, plane cuts).
  Layer& addCircle(const std::string& name, const Disk& d);
  Layer& addPoints(const std::string& name, std::span<const Vec3> points, double sizeFactor = 1.0);
  // Segments from consecutive pairs of end points.
  Layer& addSegments(const std::string& name, std::span<const Vec3> ends, double widthFactor = 1.0);
  // The frustum from its touching circle to `length` along the axis from the focus.
  Layer& addFrustum(const std::string& name, const ShadowFrustum& s, double length);
  // A text label that always faces the camera, at p.
  Layer& addLabel(const std::string& name, const Vec3& p, const std::string& text,
                  const Color& c = palette::kText);

  // Any VTK props as one layer (e.g. a coloured polydata built by a view).
  Layer& addProps(const std::string& name, std::vector<vtkSmartPointer<vtkProp>> props) {
    return add(name, std::move(props));
  }

  Layer* find(const std::string& name);
  // Draws the layer over the scene (in the label renderer, whose depth starts cleared): the
  // step's own element, which its parents' wireframes or the geometry in front would hide.
  void raise(const std::string& name);
  void remove(const std::string& name);
  void clear();
  std::size_t size() const { return layers_.size(); }

 private:
  Layer& add(const std::string& name, std::vector<vtkSmartPointer<vtkProp>> props);
  vtkRenderer* rendererOf(vtkProp* p) const;
  void detach(vtkProp* p);
  vtkRenderer* renderer_;
  vtkRenderer* labelRenderer_ = nullptr;
  double glyph_ = 0.02;
  std::vector<std::unique_ptr<Layer>> layers_;
};

}  // namespace vtp
