#ifndef SCANFORGE_COMMON_FORMATS_DXF_DXF_DRAWING_H_
#define SCANFORGE_COMMON_FORMATS_DXF_DXF_DRAWING_H_

#include <string>
#include <vector>

#include "Eigen/Core"
#include "absl/status/status.h"

namespace scanforge {

// A 2D drawing for CAD (floor plans, scan stations): layers of LWPOLYLINEs, POINTs and TEXTs in
// metres ($INSUNITS 6), written as AutoCAD 2000 DXF with dxflib. Entities are held until Write.
class DxfDrawing {
 public:
  // `color`: an AutoCAD colour index (1 red, 5 blue, 7 black/white, ...).
  void AddLayer(const std::string& name, int color);
  void AddPolyline(const std::string& layer, const std::vector<Eigen::Vector2d>& points,
                   bool closed);
  void AddPoint(const std::string& layer, const Eigen::Vector2d& point);
  void AddText(const std::string& layer, const Eigen::Vector2d& at, double height,
               const std::string& text);

  // The whole file at `path` (through `<path>.partial` and a rename: all or nothing).
  absl::Status Write(const std::string& path) const;

 private:
  struct Layer {
    std::string name;
    int color;
  };
  struct Polyline {
    std::string layer;
    std::vector<Eigen::Vector2d> points;
    bool closed;
  };
  struct Point {
    std::string layer;
    Eigen::Vector2d at;
  };
  struct Text {
    std::string layer;
    Eigen::Vector2d at;
    double height;
    std::string text;
  };
  std::vector<Layer> layers_;
  std::vector<Polyline> polylines_;
  std::vector<Point> points_;
  std::vector<Text> texts_;
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_FORMATS_DXF_DXF_DRAWING_H_
