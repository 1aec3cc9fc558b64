#include "tools/simulate/warehouse.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace scanforge::simulate {
namespace {

class WarehouseTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    absl::StatusOr<Warehouse> generated = GenerateWarehouse(WarehouseOptions(), 1);
    ASSERT_TRUE(generated.ok()) << generated.status();
    warehouse_ = new Warehouse(std::move(*generated));
  }
  static void TearDownTestSuite() { delete warehouse_; }
  static const Warehouse* warehouse_;
};
const Warehouse* WarehouseTest::warehouse_ = nullptr;

TEST_F(WarehouseTest, HasEveryKindOfSurface) {
  std::set<Label> labels(warehouse_->mesh.labels.begin(), warehouse_->mesh.labels.end());
  for (const Label label :
       {Label::kFloor, Label::kRamp, Label::kWall, Label::kColumn, Label::kCeiling, Label::kRack,
        Label::kPallet, Label::kMezzanine, Label::kDock, Label::kTruckBed, Label::kClutter}) {
    EXPECT_TRUE(labels.count(label)) << LabelName(label);
  }
  EXPECT_EQ(warehouse_->moving_objects.size(), 8u);
  for (const MovingObject& object : warehouse_->moving_objects) {
    EXPECT_GT(object.mesh.triangle_count(), 0u);
    EXPECT_EQ(object.mesh.labels.front(), Label::kMovingObject);
  }
}

TEST_F(WarehouseTest, WallsAreNotAllOrthogonal) {
  const Polygon& hall = warehouse_->hall;
  ASSERT_EQ(hall.size(), 5u);  // the chamfered corner adds an edge
  int oblique = 0;
  for (size_t i = 0; i < hall.size(); ++i) {
    const Eigen::Vector2d edge = hall[(i + 1) % hall.size()] - hall[i];
    if (std::abs(edge.x()) > 1e-9 && std::abs(edge.y()) > 1e-9) ++oblique;
  }
  EXPECT_EQ(oblique, 3);
}

TEST_F(WarehouseTest, RaisedPlatformsAreNotFloor) {
  bool mezzanine = false, dock = false, truck = false;
  for (const Footprint& f : warehouse_->footprints) {
    const Eigen::AlignedBox2d box = Bounds(f.polygon);
    const double floor = warehouse_->FloorHeight(box.center().x(), box.center().y());
    if (f.label == Label::kMezzanine && !f.solid && box.volume() > 100) {
      // Deck top (z_max less the railing) 2-3 m above the floor.
      const double deck = f.z_max - warehouse_->options.mezzanine.railing_height - floor;
      EXPECT_GT(deck, 2.0);
      EXPECT_LT(deck, 3.0);
      EXPECT_TRUE(warehouse_->IsFloorAt(box.center().x() + 1, box.center().y() + 1));
      mezzanine = true;
    }
    if (f.label == Label::kDock) {
      EXPECT_NEAR(f.z_max - warehouse_->FloorHeight(box.center().x(), box.max().y()), 1.2, 1e-9);
      EXPECT_FALSE(warehouse_->IsFloorAt(box.center().x(), box.center().y()));
      dock = true;
    }
    if (f.label == Label::kTruckBed) truck = true;
  }
  EXPECT_TRUE(mezzanine);
  EXPECT_TRUE(dock);
  EXPECT_TRUE(truck);
}

TEST_F(WarehouseTest, NoFloorUnderColumnsOrOutsideTheWalls) {
  int columns = 0;
  for (const Footprint& f : warehouse_->footprints) {
    if (f.label != Label::kColumn) continue;
    ++columns;
    const Eigen::Vector2d c = Bounds(f.polygon).center();
    EXPECT_FALSE(warehouse_->IsFloorAt(c.x(), c.y()));
    EXPECT_TRUE(warehouse_->IsFloorAt(c.x() + 0.5, c.y() + 0.5));
  }
  EXPECT_GE(columns, 4);
  EXPECT_FALSE(warehouse_->IsFloorAt(-0.1, 5));
  EXPECT_FALSE(warehouse_->IsFloorAt(30, -0.1));
  EXPECT_TRUE(warehouse_->IsFloorAt(0.1, 0.1));
}

TEST_F(WarehouseTest, SameSeedGivesTheSameScene) {
  absl::StatusOr<Warehouse> again = GenerateWarehouse(WarehouseOptions(), 1);
  ASSERT_TRUE(again.ok());
  ASSERT_EQ(again->mesh.vertices.size(), warehouse_->mesh.vertices.size());
  EXPECT_TRUE(again->mesh.vertices == warehouse_->mesh.vertices);
  EXPECT_TRUE(again->mesh.labels == warehouse_->mesh.labels);
  absl::StatusOr<Warehouse> other = GenerateWarehouse(WarehouseOptions(), 2);
  ASSERT_TRUE(other.ok());
  EXPECT_FALSE(other->mesh.vertices == warehouse_->mesh.vertices);
}

TEST(WarehouseOptionsTest, EmptyRoomIsABox) {
  absl::StatusOr<Warehouse> room = GenerateWarehouse(WarehouseOptions::EmptyRoom(8, 6, 3), 1);
  ASSERT_TRUE(room.ok()) << room.status();
  EXPECT_EQ(room->hall.size(), 4u);
  EXPECT_TRUE(room->moving_objects.empty());
  std::set<Label> labels(room->mesh.labels.begin(), room->mesh.labels.end());
  EXPECT_EQ(labels, (std::set<Label>{Label::kFloor, Label::kWall, Label::kCeiling}));
  EXPECT_EQ(room->FloorHeight(3, 2), 0.0);
}

TEST(WarehouseOptionsTest, RejectsNonsense) {
  WarehouseOptions options;
  options.hall.length = 0;
  EXPECT_EQ(GenerateWarehouse(options, 1).status().code(), absl::StatusCode::kInvalidArgument);
  options = WarehouseOptions();
  options.floor.min_slope = 0.03;  // above max_slope
  EXPECT_EQ(GenerateWarehouse(options, 1).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(WarehouseOptionsTest, SmallHallsLeaveOutWhatDoesNotFit) {
  WarehouseOptions options;
  options.hall.length = 12;
  options.hall.width = 8;
  absl::StatusOr<Warehouse> small = GenerateWarehouse(options, 1);
  ASSERT_TRUE(small.ok()) << small.status();
  for (const Footprint& f : small->footprints) {
    if (f.label == Label::kWall) continue;
    for (const Eigen::Vector2d& p : f.polygon) {
      EXPECT_GE(InsetDepth(small->hall, p), -1e-9) << LabelName(f.label);
    }
  }
}

}  // namespace
}  // namespace scanforge::simulate
