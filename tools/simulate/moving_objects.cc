#include "tools/simulate/moving_objects.h"

#include <cmath>

namespace scanforge::simulate {
namespace {

constexpr int kAttemptsPerObject = 100;

// A standing person: torso and legs as one box, a head on top; 1.75 m tall.
void AddPerson(const Eigen::Vector2d& c, double yaw, double z, TriangleMesh* mesh) {
  mesh->AddPrism(Rectangle(c, {0.22, 0.14}, yaw), z, z + 1.5, Label::kMovingObject);
  mesh->AddPrism(Rectangle(c, {0.1, 0.11}, yaw), z + 1.5, z + 1.75, Label::kMovingObject);
}

// A counterbalance forklift: body, overhead guard on two posts, mast and forks at the front.
void AddForklift(const Eigen::Vector2d& c, double yaw, double z, TriangleMesh* mesh) {
  const Eigen::Rotation2Dd turn(yaw);
  const auto at = [&](double along, double across) {
    return Eigen::Vector2d(c + turn * Eigen::Vector2d(along, across));
  };
  const Label label = Label::kMovingObject;
  mesh->AddPrism(Rectangle(c, {1.1, 0.55}, yaw), z + 0.1, z + 1.2, label);
  mesh->AddPrism(Rectangle(at(-0.1, 0), {0.6, 0.55}, yaw), z + 2.1, z + 2.18, label);
  for (const double side : {-0.5, 0.5}) {
    mesh->AddPrism(Rectangle(at(0.45, side), {0.04, 0.04}, yaw), z + 1.2, z + 2.1, label);
    mesh->AddPrism(Rectangle(at(1.7, side * 0.6), {0.55, 0.05}, yaw), z + 0.05, z + 0.1, label);
  }
  mesh->AddPrism(Rectangle(at(1.18, 0), {0.08, 0.45}, yaw), z + 0.05, z + 2.5, label);
}

}  // namespace

std::vector<MovingObject> PlaceMovingObjects(const MovingObjectOptions& options, Random& rng,
                                             const SceneBuilder& scene) {
  const Eigen::AlignedBox2d box = Bounds(scene.hall);
  std::vector<MovingObject> objects;
  std::vector<Footprint> taken = scene.footprints;
  for (int attempt = 0; static_cast<int>(objects.size()) < options.count &&
                        attempt < kAttemptsPerObject * options.count;
       ++attempt) {
    const double cx = rng.Uniform(box.min().x(), box.max().x());
    const double cy = rng.Uniform(box.min().y(), box.max().y());
    const Eigen::Vector2d c(cx, cy);
    const double yaw = rng.Uniform(0, 2 * M_PI);
    const bool person = rng.Chance(options.person_fraction);
    // The forklift's outline reaches past its body to the fork tips.
    Polygon outline = person ? Rectangle(c, {0.25, 0.25}, yaw)
                             : Rectangle(c + Eigen::Rotation2Dd(yaw) * Eigen::Vector2d(0.55, 0),
                                         {1.75, 0.6}, yaw);
    const double z = scene.FloorUnder(outline);
    const double top = z + (person ? 1.75 : 2.5);
    if (!scene.InsideHall(outline, options.clearance) ||
        !PlanIsClear(taken, outline, z, top, options.clearance)) {
      continue;
    }
    MovingObject object{person ? "person" : "forklift",
                        {Label::kMovingObject, std::move(outline), z, top, false},
                        {}};
    if (person) {
      AddPerson(c, yaw, z, &object.mesh);
    } else {
      AddForklift(c, yaw, z, &object.mesh);
    }
    taken.push_back(object.footprint);
    objects.push_back(std::move(object));
  }
  return objects;
}

}  // namespace scanforge::simulate
