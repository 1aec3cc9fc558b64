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

absl::StatusOr<uint64_t> BuildOctreeFromRays(const SurveyReader& survey, const Eigen::Vector3d& lo,
                                             const Eigen::Vector3d& hi, double resolution) {
  octomap::OcTree tree(resolution);
  uint64_t inserted = 0;
  for (uint32_t i = 0; i < survey.record().scan_count(); ++i) {
    absl::StatusOr<v1::ScanRecord> scan = survey.Scan(i);
    if (!scan.ok()) return scan.status();
    const octomap::point3d origin(static_cast<float>(scan->origin().x()),
                                  static_cast<float>(scan->origin().y()),
                                  static_cast<float>(scan->origin().z()));
    octomap::Pointcloud cloud;
    absl::Status read = survey.ReadScan(i, [&](const PointBlock& block) {
      for (size_t k = 0; k < block.size(); ++k) {
        const Eigen::Vector3d p(block.x[k], block.y[k], block.z[k]);
        if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any()) continue;
        cloud.push_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                        static_cast<float>(p.z()));
      }
      return absl::OkStatus();
    });
    if (!read.ok()) return read;
    inserted += cloud.size();
    tree.insertPointCloud(cloud, origin);
  }
  return inserted;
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
