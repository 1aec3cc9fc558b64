#ifndef SCANFORGE_TESTS_COLLISION_COLLISION_TESTING_H_
#define SCANFORGE_TESTS_COLLISION_COLLISION_TESTING_H_

#include <random>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "services/collision/vehicle.h"
#include "services/ground/floor_surface.h"

namespace scanforge::testing {

// The plane z = a x + b y + c as a FloorSurface over [-half, half]² (bilinear is exact on it).
FloorSurface PlaneFloor(double a, double b, double c, double half = 30, double resolution = 0.1);

// A box part [lo, hi] as its 8 corners.
PartSpec BoxPart(const std::string& name, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

// A random vehicle: 2 to 6 parts, each the hull of random points in a random box within 3 m of
// the origin, and one random star-shaped zone ("zone") around them.
Vehicle RandomVehicle(std::mt19937& random);

}  // namespace scanforge::testing

#endif  // SCANFORGE_TESTS_COLLISION_COLLISION_TESTING_H_
