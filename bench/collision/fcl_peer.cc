#include "bench/collision/fcl_peer.h"

namespace scanforge {

std::shared_ptr<const octomap::OcTree> BuildOctree(const std::vector<Eigen::Vector3d>& points,
                                                   double resolution) {
  auto tree = std::make_shared<octomap::OcTree>(resolution);
  for (const Eigen::Vector3d& p : points) {
    tree->updateNode(octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                      static_cast<float>(p.z())),
                     true, /*lazy_eval=*/true);
  }
  tree->updateInnerOccupancy();
  return tree;
}

FclVehicle::FclVehicle(const Vehicle& vehicle, std::shared_ptr<const octomap::OcTree> tree) {
  for (const VehiclePart& part : vehicle.parts) {
    const Eigen::Vector3d side = 2 * part.box.half;
    auto box = std::make_shared<fcl::Boxd>(side.x(), side.y(), side.z());
    Eigen::Matrix3d axes = part.box.axes;
    // A box is symmetric: a reflected frame is the same box with one axis turned round.
    if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
    fcl::Transform3d in_vehicle = fcl::Transform3d::Identity();
    in_vehicle.linear() = axes;
    in_vehicle.translation() = part.box.center;
    parts_.push_back({std::make_unique<fcl::CollisionObjectd>(box), in_vehicle});
  }
  environment_ = std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::OcTreed>(tree));
  environment_->computeAABB();
}

bool FclVehicle::Collides(const VehiclePose& pose) {
  fcl::Transform3d vehicle = fcl::Transform3d::Identity();
  vehicle.linear() = pose.rotation;
  vehicle.translation() = pose.position;
  const fcl::CollisionRequestd request;  // one contact is enough: did it collide
  for (Part& part : parts_) {
    part.object->setTransform(vehicle * part.in_vehicle);
    part.object->computeAABB();
    fcl::CollisionResultd result;
    fcl::collide(part.object.get(), environment_.get(), request, result);
    if (result.isCollision()) return true;
  }
  return false;
}

}  // namespace scanforge
