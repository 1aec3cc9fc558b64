#include "tools/simulate/layouts.h"

#include <gtest/gtest.h>

#include <set>

#include "tests/simulate/collecting_sink.h"
#include "tools/simulate/survey.h"

namespace scanforge::simulate {
namespace {

WarehouseOptions WithLayout(Layout layout) {
  WarehouseOptions options;
  ApplyLayout(layout, &options);
  return options;
}

int CountFootprints(const Warehouse& warehouse, Label label, bool solid) {
  int n = 0;
  for (const Footprint& f : warehouse.footprints) n += f.label == label && f.solid == solid;
  return n;
}

class LayoutsTest : public ::testing::TestWithParam<Layout> {};

TEST_P(LayoutsTest, BuildsAndScans) {
  SurveyOptions options;
  options.scene = WithLayout(GetParam());
  options.scanner.step_mrad = 40;
  options.stations.count = 2;
  CollectingSink sink;
  absl::StatusOr<SurveyResult> survey = SimulateSurvey(options, sink);
  ASSERT_TRUE(survey.ok()) << survey.status();
  ASSERT_EQ(sink.scans.size(), 2u);
  std::set<Label> seen;
  for (const CollectingSink::Scan& scan : sink.scans) {
    for (const uint8_t label : scan.labels) seen.insert(static_cast<Label>(label));
  }
  EXPECT_TRUE(seen.count(Label::kFloor));
  EXPECT_TRUE(seen.count(Label::kWall));
  EXPECT_EQ(ParseLayout(LayoutName(GetParam())).value(), GetParam());
}

INSTANTIATE_TEST_SUITE_P(EveryLayout, LayoutsTest,
                         ::testing::Values(Layout::kWarehouse, Layout::kHighBay,
                                           Layout::kProduction, Layout::kEmpty),
                         [](const ::testing::TestParamInfo<Layout>& info) {
                           return std::string(LayoutName(info.param));
                         });

TEST(LayoutsTest, PlansDiffer) {
  absl::StatusOr<Warehouse> warehouse = GenerateWarehouse(WithLayout(Layout::kWarehouse), 1);
  absl::StatusOr<Warehouse> high_bay = GenerateWarehouse(WithLayout(Layout::kHighBay), 1);
  absl::StatusOr<Warehouse> production = GenerateWarehouse(WithLayout(Layout::kProduction), 1);
  absl::StatusOr<Warehouse> empty = GenerateWarehouse(WithLayout(Layout::kEmpty), 1);
  ASSERT_TRUE(warehouse.ok() && high_bay.ok() && production.ok() && empty.ok());
  // Rack rows are the non-solid rack footprints.
  const int rows = CountFootprints(*warehouse, Label::kRack, false);
  EXPECT_GE(CountFootprints(*high_bay, Label::kRack, false), 2 * rows);
  EXPECT_FALSE(high_bay->mezzanine.has_value());
  EXPECT_EQ(CountFootprints(*production, Label::kRack, false), 2);
  EXPECT_TRUE(production->mezzanine.has_value());
  // Machines: a body and a cabinet each, and conveyors, on top of the clutter.
  WarehouseOptions no_machines = WithLayout(Layout::kProduction);
  no_machines.machines.count = 0;
  absl::StatusOr<Warehouse> bare = GenerateWarehouse(no_machines, 1);
  ASSERT_TRUE(bare.ok());
  EXPECT_GE(CountFootprints(*production, Label::kClutter, false) -
                CountFootprints(*bare, Label::kClutter, false),
            2 * 8);
  std::set<Label> labels(empty->mesh.labels.begin(), empty->mesh.labels.end());
  EXPECT_EQ(labels, (std::set<Label>{Label::kFloor, Label::kRamp, Label::kWall, Label::kColumn,
                                     Label::kCeiling}));
}

TEST(LayoutsTest, UnknownNamesAreErrors) { EXPECT_FALSE(ParseLayout("castle").ok()); }

}  // namespace
}  // namespace scanforge::simulate
