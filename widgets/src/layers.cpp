#include "vtp/widgets/layers.h"

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkGlyph3D.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRegularPolygonSource.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vtp {
namespace {

vtkSmartPointer<vtkActor> actorFor(vtkAlgorithmOutput* port) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(port);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetInterpolationToPhong();
  return actor;
}

vtkSmartPointer<vtkActor> actorFor(vtkPolyData* data) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetInterpolationToPhong();
  return actor;
}

// A closed polyline around the circle as a tube.
vtkSmartPointer<vtkActor> rimTube(const Disk& d, double radius) {
  vtkNew<vtkRegularPolygonSource> rim;
  rim->SetCenter(d.center.x, d.center.y, d.center.z);
  rim->SetNormal(d.normal.x, d.normal.y, d.normal.z);
  rim->SetRadius(d.radius);
  rim->SetNumberOfSides(128);
  rim->GeneratePolygonOff();
  rim->GeneratePolylineOn();
  vtkNew<vtkTubeFilter> tube;
  tube->SetInputConnection(rim->GetOutputPort());
  tube->SetRadius(radius);
  tube->SetNumberOfSides(12);
  return actorFor(tube->GetOutputPort());
}

void setColor(vtkProp* p, const Color& c) {
  if (auto* a = vtkActor::SafeDownCast(p)) a->GetProperty()->SetColor(c.r, c.g, c.b);
  if (auto* t = vtkBillboardTextActor3D::SafeDownCast(p))
    t->GetTextProperty()->SetColor(c.r, c.g, c.b);
}

}  // namespace

Layer::Layer(std::string name, std::vector<vtkSmartPointer<vtkProp>> props)
    : name_(std::move(name)), props_(std::move(props)) {}

Layer::~Layer() = default;

Layer& Layer::color(const Color& c) {
  for (auto& p : props_)
    setColor(p, c);
  return *this;
}

Layer& Layer::opacity(double o) {
  if (!props_.empty())
    if (auto* a = vtkActor::SafeDownCast(props_.front())) a->GetProperty()->SetOpacity(o);
  return *this;
}

Layer& Layer::visible(bool v) {
  visible_ = v;
  for (auto& p : props_)
    p->SetVisibility(v);
  return *this;
}

Layer& Layer::specular(double s) {
  for (auto& p : props_)
    if (auto* a = vtkActor::SafeDownCast(p)) {
      a->GetProperty()->SetSpecular(s);
      a->GetProperty()->SetSpecularPower(40.0);
    }
  return *this;
}

Layer& Layer::wireframe(bool w) {
  if (!props_.empty())
    if (auto* a = vtkActor::SafeDownCast(props_.front())) {
      if (w)
        a->GetProperty()->SetRepresentationToWireframe();
      else
        a->GetProperty()->SetRepresentationToSurface();
    }
  return *this;
}

Layers::Layers(vtkRenderer* renderer) : renderer_(renderer) {}

Layers::~Layers() {
  clear();
}

vtkRenderer* Layers::rendererOf(vtkProp* p) const {
  return labelRenderer_ != nullptr && vtkBillboardTextActor3D::SafeDownCast(p) != nullptr
             ? labelRenderer_
             : renderer_;
}

Layer& Layers::add(const std::string& name, std::vector<vtkSmartPointer<vtkProp>> props) {
  remove(name);
  for (auto& p : props)
    rendererOf(p)->AddViewProp(p);
  layers_.push_back(std::make_unique<Layer>(name, std::move(props)));
  return *layers_.back();
}

Layer* Layers::find(const std::string& name) {
  for (auto& l : layers_)
    if (l->name() == name) return l.get();
  return nullptr;
}

void Layers::remove(const std::string& name) {
  auto it = std::find_if(layers_.begin(), layers_.end(),
                         [&](const auto& l) { return l->name() == name; });
  if (it == layers_.end()) return;
  for (auto& p : (*it)->props())
    detach(p);
  layers_.erase(it);
}

void Layers::clear() {
  for (auto& l : layers_)
    for (auto& p : l->props())
      detach(p);
  layers_.clear();
}

// From whichever renderer holds it (raise() moves props to the label renderer).
void Layers::detach(vtkProp* p) {
  renderer_->RemoveViewProp(p);
  if (labelRenderer_ != nullptr) labelRenderer_->RemoveViewProp(p);
}

void Layers::raise(const std::string& name) {
  Layer* l = find(name);
  if (l == nullptr || labelRenderer_ == nullptr) return;
  for (auto& p : l->props()) {
    renderer_->RemoveViewProp(p);
    labelRenderer_->AddViewProp(p);
  }
}

// Hull mesh: smooth shading on the ruled sides, sharp edges at the disks.
Layer& Layers::addHull(const std::string& name, const HullMesh& mesh) {
  vtkNew<vtkPoints> pts;
  for (const Vec3& v : mesh.vertices)
    pts->InsertNextPoint(v.x, v.y, v.z);
  vtkNew<vtkCellArray> tris;
  for (const auto& t : mesh.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    tris->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  poly->SetPolys(tris);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(poly);
  normals->SetFeatureAngle(35.0);
  normals->SplittingOn();
  normals->ConsistencyOff();
  normals->AutoOrientNormalsOff();
  normals->Update();
  vtkSmartPointer<vtkPolyData> result = normals->GetOutput();
  auto actor = actorFor(result);
  actor->GetProperty()->SetBackfaceCulling(false);
  return add(name, {actor});
}

Layer& Layers::addBall(const std::string& name, const Ball& b, int resolution) {
  vtkNew<vtkSphereSource> s;
  s->SetCenter(b.center.x, b.center.y, b.center.z);
  s->SetRadius(std::max(b.radius, 1e-12));
  s->SetThetaResolution(resolution);
  s->SetPhiResolution(resolution / 2 + 1);
  auto actor = actorFor(s->GetOutputPort());
  if (b.radius <= 0.0) {
    // A zero-radius ball is a point: show it as a glyph.
    s->SetRadius(glyph_ * 0.6);
  }
  return add(name, {actor});
}

Layer& Layers::addBalls(const std::string& name, std::span<const Ball> balls, int resolution) {
  vtkNew<vtkPoints> centers;
  vtkNew<vtkDoubleArray> radii;
  radii->SetName("radius");
  for (const Ball& b : balls) {
    centers->InsertNextPoint(b.center.x, b.center.y, b.center.z);
    radii->InsertNextValue(b.radius > 0.0 ? b.radius : glyph_ * 0.6);
  }
  vtkNew<vtkPolyData> at;
  at->SetPoints(centers);
  at->GetPointData()->SetScalars(radii);
  vtkNew<vtkSphereSource> unit;
  unit->SetRadius(1.0);
  unit->SetThetaResolution(resolution);
  unit->SetPhiResolution(resolution / 2 + 1);
  vtkNew<vtkGlyph3D> glyphs;
  glyphs->SetInputData(at);
  glyphs->SetSourceConnection(unit->GetOutputPort());
  glyphs->SetScaleModeToScaleByScalar();
  glyphs->SetScaleFactor(1.0);
  glyphs->OrientOff();
  glyphs->SetColorModeToColorByScale();
  glyphs->Update();
  vtkSmartPointer<vtkPolyData> mesh = glyphs->GetOutput();
  mesh->GetPointData()->SetScalars(nullptr);  // one colour (Layer::color)
  return add(name, {actorFor(mesh)});
}

Layer& Layers::addDisk(const std::string& name, const Disk& d) {
  if (d.radius <= 0.0) return addPoints(name, std::span<const Vec3>(&d.center, 1));
  vtkNew<vtkRegularPolygonSource> face;
  face->SetCenter(d.center.x, d.center.y, d.center.z);
  face->SetNormal(d.normal.x, d.normal.y, d.normal.z);
  face->SetRadius(d.radius);
  face->SetNumberOfSides(128);
  face->GeneratePolylineOff();
  auto faceActor = actorFor(face->GetOutputPort());
  faceActor->GetProperty()->SetOpacity(0.12);
  return add(name, {faceActor, rimTube(d, glyph_ * 0.3)});
}

Layer& Layers::addCircle(const std::string& name, const Disk& d) {
  if (d.radius <= 0.0) return addPoints(name, std::span<const Vec3>(&d.center, 1));
  return add(name, {rimTube(d, glyph_ * 0.25)});
}

Layer& Layers::addPoints(const std::string& name, std::span<const Vec3> points, double sizeFactor) {
  vtkNew<vtkPoints> pts;
  for (const Vec3& p : points)
    pts->InsertNextPoint(p.x, p.y, p.z);
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(pts);
  vtkNew<vtkSphereSource> glyph;
  glyph->SetRadius(glyph_ * 0.5 * sizeFactor);
  glyph->SetThetaResolution(20);
  glyph->SetPhiResolution(12);
  vtkNew<vtkGlyph3D> glyphs;
  glyphs->SetInputData(cloud);
  glyphs->SetSourceConnection(glyph->GetOutputPort());
  glyphs->ScalingOff();
  glyphs->OrientOff();
  return add(name, {actorFor(glyphs->GetOutputPort())});
}

Layer& Layers::addSegments(const std::string& name, std::span<const Vec3> ends,
                           double widthFactor) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  for (std::size_t i = 0; i + 1 < ends.size(); i += 2) {
    const vtkIdType a = pts->InsertNextPoint(ends[i].x, ends[i].y, ends[i].z);
    const vtkIdType b = pts->InsertNextPoint(ends[i + 1].x, ends[i + 1].y, ends[i + 1].z);
    const vtkIdType ids[2] = {a, b};
    lines->InsertNextCell(2, ids);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  poly->SetLines(lines);
  vtkNew<vtkTubeFilter> tube;
  tube->SetInputData(poly);
  tube->SetRadius(glyph_ * 0.15 * widthFactor);
  tube->SetNumberOfSides(12);
  tube->CappingOn();
  return add(name, {actorFor(tube->GetOutputPort())});
}

// Side surface of the frustum between its touching circle and the far cut.
Layer& Layers::addFrustum(const std::string& name, const ShadowFrustum& s, double length) {
  const Vec3 f = s.cone.vertex;
  const Vec3 a = s.cone.axis;
  const double c = std::clamp(s.cone.cosHalfAngle, 1e-6, 1.0);
  const double tanHalf = std::sqrt(std::max(0.0, 1.0 - c * c)) / c;
  const double nearT = s.nearOffset;
  const double farT = std::max(length, nearT * 1.01);
  const Vec3 u = anyPerpendicular(a);
  const Vec3 v = cross(a, u);
  constexpr int kSides = 96;
  vtkNew<vtkPoints> pts;
  for (int k = 0; k < kSides; ++k) {
    const double t = 2.0 * std::numbers::pi * k / kSides;
    const Vec3 dir = u * std::cos(t) + v * std::sin(t);
    const Vec3 pn = f + a * nearT + dir * (nearT * tanHalf);
    const Vec3 pf = f + a * farT + dir * (farT * tanHalf);
    pts->InsertNextPoint(pn.x, pn.y, pn.z);
    pts->InsertNextPoint(pf.x, pf.y, pf.z);
  }
  vtkNew<vtkCellArray> quads;
  for (int k = 0; k < kSides; ++k) {
    const int k1 = (k + 1) % kSides;
    const vtkIdType ids[4] = {2 * k, 2 * k1, 2 * k1 + 1, 2 * k + 1};
    quads->InsertNextCell(4, ids);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  poly->SetPolys(quads);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(poly);
  normals->SplittingOff();
  normals->Update();
  vtkSmartPointer<vtkPolyData> side = normals->GetOutput();
  auto sideActor = actorFor(side);
  const Disk near{f + a * nearT, a, nearT * tanHalf};
  return add(name, {sideActor, rimTube(near, glyph_ * 0.2)});
}

Layer& Layers::addLabel(const std::string& name, const Vec3& p, const std::string& text,
                        const Color& c) {
  auto label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
  label->SetInput(text.c_str());
  label->SetPosition(p.x, p.y, p.z);
  label->SetDisplayOffset(8, 6);
  vtkTextProperty* tp = label->GetTextProperty();
  tp->SetFontSize(15);
  tp->SetBold(true);
  tp->SetShadow(true);
  tp->SetColor(c.r, c.g, c.b);
  tp->SetFontFamilyToArial();
  // On a dark plate: a pink "focus" on the light grey floor, crossed by a path or an edge,
  // was hard to read (a review).
  tp->SetBackgroundColor(0.08, 0.09, 0.11);
  tp->SetBackgroundOpacity(0.6);
  return add(name, {label});
}

}  // namespace vtp
