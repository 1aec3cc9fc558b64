// The DXF side of plan_reader.h, on dxflib: its callbacks collect every usable entity with its
// layer; the layer filter, the outline and the solids are decided once the whole file is read.
#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "services/scanplan/plan_reader.h"

namespace scanforge {
namespace {

// Arcs and circles become chords no longer than this (m) and spanning at most 10°: far below any
// cell size the planner takes, so a column stays round to within a millimetre.
constexpr double kMaxChord = 0.25;
constexpr double kMaxChordAngle = M_PI / 18;

struct Shape {
  std::string layer;
  Polygon2d points;
  bool closed = false;
};

int ArcSteps(double radius, double sweep) {
  const double by_angle = std::abs(sweep) / kMaxChordAngle;
  const double by_length = std::abs(sweep) * radius / kMaxChord;
  return std::clamp(static_cast<int>(std::ceil(std::max(by_angle, by_length))), 1, 4096);
}

// Points of the arc around `center` from angle `start` sweeping `sweep` (radians, CCW > 0),
// the start excluded, the end included.
void AppendArc(const Eigen::Vector2d& center, double radius, double start, double sweep,
               Polygon2d& out) {
  const int steps = ArcSteps(radius, sweep);
  for (int k = 1; k <= steps; ++k) {
    const double a = start + sweep * k / steps;
    out.push_back(center + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
}

// The arc a polyline vertex's bulge (tan of a quarter of the included angle, > 0 CCW) draws from
// p to q, its end included.
void AppendBulge(const Eigen::Vector2d& p, const Eigen::Vector2d& q, double bulge, Polygon2d& out) {
  const Eigen::Vector2d chord = q - p;
  const double d = chord.norm();
  if (std::abs(bulge) < 1e-9 || d < 1e-12) {
    out.push_back(q);
    return;
  }
  const Eigen::Vector2d left(-chord.y() / d, chord.x() / d);
  const Eigen::Vector2d center = 0.5 * (p + q) + left * (d * (1 - bulge * bulge) / (4 * bulge));
  const double radius = (p - center).norm();
  const double start = std::atan2(p.y() - center.y(), p.x() - center.x());
  AppendArc(center, radius, start, 4 * std::atan(bulge), out);
}

class PlanCollector : public DL_CreationAdapter {
 public:
  std::vector<Shape>& shapes() { return shapes_; }
  std::vector<std::string>& layers() { return layers_; }

  void Finish() { FlushPolyline(); }

  void addLayer(const DL_LayerData& data) override { layers_.push_back(data.name); }
  void addBlock(const DL_BlockData&) override {
    FlushPolyline();
    in_block_ = true;
  }
  void endBlock() override {
    FlushPolyline();
    in_block_ = false;
  }
  void endSequence() override { FlushPolyline(); }

  void addLine(const DL_LineData& data) override {
    FlushPolyline();
    if (in_block_) return;
    shapes_.push_back({Layer(), {{data.x1, data.y1}, {data.x2, data.y2}}, false});
  }
  void addArc(const DL_ArcData& data) override {
    FlushPolyline();
    if (in_block_ || !(data.radius > 0)) return;
    const Eigen::Vector2d center(data.cx, data.cy);
    double a1 = data.angle1 * M_PI / 180;
    double a2 = data.angle2 * M_PI / 180;
    while (a2 <= a1) a2 += 2 * M_PI;
    Shape arc{Layer(), {center + data.radius * Eigen::Vector2d(std::cos(a1), std::sin(a1))}, false};
    AppendArc(center, data.radius, a1, std::min(a2 - a1, 2 * M_PI), arc.points);
    shapes_.push_back(std::move(arc));
  }
  void addCircle(const DL_CircleData& data) override {
    FlushPolyline();
    if (in_block_ || !(data.radius > 0)) return;
    const Eigen::Vector2d center(data.cx, data.cy);
    Shape circle{Layer(), {}, true};
    AppendArc(center, data.radius, 0, 2 * M_PI, circle.points);
    circle.points.pop_back();  // the end repeats the start
    shapes_.push_back(std::move(circle));
  }
  void addPolyline(const DL_PolylineData& data) override {
    FlushPolyline();
    if (in_block_) return;
    polyline_open_ = true;
    polyline_ = Shape{Layer(), {}, (data.flags & 1) != 0};
    bulges_.clear();
  }
  void addVertex(const DL_VertexData& data) override {
    if (!polyline_open_) return;
    polyline_.points.emplace_back(data.x, data.y);
    bulges_.push_back(data.bulge);
  }

 private:
  std::string Layer() { return getAttributes().getLayer(); }

  // A polyline ends where the next entity, its SEQEND or a block begins (not at endSection(),
  // which dxflib calls after every entity).
  void FlushPolyline() {
    if (!polyline_open_) return;
    polyline_open_ = false;
    Polygon2d& v = polyline_.points;
    if (v.size() > 2 && (v.front() - v.back()).norm() < 1e-9) {
      v.pop_back();
      bulges_.pop_back();
      polyline_.closed = true;
    }
    if (v.size() < 2) return;
    Polygon2d points = {v[0]};
    const size_t edges = polyline_.closed ? v.size() : v.size() - 1;
    for (size_t i = 0; i < edges; ++i) AppendBulge(v[i], v[(i + 1) % v.size()], bulges_[i], points);
    if (polyline_.closed) points.pop_back();  // back at the start
    polyline_.points = std::move(points);
    if (polyline_.closed && polyline_.points.size() < 3) polyline_.closed = false;
    shapes_.push_back(std::move(polyline_));
  }

  std::vector<Shape> shapes_;
  std::vector<std::string> layers_;
  bool in_block_ = false;
  bool polyline_open_ = false;
  Shape polyline_;
  std::vector<double> bulges_;
};

double DistanceToBoundary(const Polygon2d& polygon, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d e = polygon[i] - polygon[j];
    const double t =
        std::clamp((p - polygon[j]).dot(e) / std::max(e.squaredNorm(), 1e-300), 0.0, 1.0);
    best = std::min(best, (polygon[j] + t * e - p).norm());
  }
  return best;
}

// The closed shape that holds every vertex of every other shape (inside or on its edge), the
// largest if several: the building's outline, walls rather than a solid. -1 if none.
int FindOutline(const std::vector<Shape>& shapes) {
  int outline = -1;
  double outline_area = 0;
  for (size_t i = 0; i < shapes.size(); ++i) {
    if (!shapes[i].closed) continue;
    double twice = 0;
    const Polygon2d& poly = shapes[i].points;
    for (size_t a = 0, b = poly.size() - 1; a < poly.size(); b = a++) {
      twice += poly[b].x() * poly[a].y() - poly[a].x() * poly[b].y();
    }
    if (std::abs(twice) / 2 <= outline_area) continue;
    bool holds_all = true;
    for (size_t j = 0; j < shapes.size() && holds_all; ++j) {
      if (j == i) continue;
      for (const Eigen::Vector2d& p : shapes[j].points) {
        if (!InsidePolygon(poly, p) && DistanceToBoundary(poly, p) > 1e-6) {
          holds_all = false;
          break;
        }
      }
    }
    if (holds_all) {
      outline = static_cast<int>(i);
      outline_area = std::abs(twice) / 2;
    }
  }
  return outline;
}

}  // namespace

absl::StatusOr<FloorPlan> ReadPlanDxf(absl::string_view bytes, absl::string_view layer) {
  PlanCollector collector;
  std::istringstream stream{std::string(bytes)};
  DL_Dxf dxf;
  if (!dxf.in(stream, &collector)) {
    return absl::InvalidArgumentError("plan.dxf: not a readable DXF file");
  }
  collector.Finish();
  std::vector<Shape>& all = collector.shapes();
  FloorPlan plan;
  plan.format = std::string("dxf");
  std::string used(1, '*');
  if (layer != "*") {
    const auto on_layer = [&](const Shape& s) { return absl::EqualsIgnoreCase(s.layer, layer); };
    if (std::any_of(all.begin(), all.end(), on_layer)) {
      all.erase(
          std::remove_if(all.begin(), all.end(), [&](const Shape& s) { return !on_layer(s); }),
          all.end());
      used = std::string(layer);
    } else if (!all.empty()) {
      plan.warnings.push_back(absl::StrCat("no entity on layer ", layer, ": every layer read"));
    }
  }
  if (all.empty()) {
    return absl::InvalidArgumentError(
        "plan.dxf: no usable entity (LINE, LWPOLYLINE, POLYLINE, CIRCLE or ARC outside blocks)");
  }
  plan.layer_used = std::move(used);
  const int outline = FindOutline(all);
  for (size_t i = 0; i < all.size(); ++i) {
    const Polygon2d& v = all[i].points;
    const size_t edges = all[i].closed ? v.size() : v.size() - 1;
    for (size_t e = 0; e < edges; ++e) plan.segments.push_back({v[e], v[(e + 1) % v.size()]});
    if (all[i].closed && static_cast<int>(i) != outline) plan.solids.push_back(v);
  }
  if (absl::Status s = FinishPlan(plan, "plan.dxf"); !s.ok()) return s;
  return plan;
}

}  // namespace scanforge
