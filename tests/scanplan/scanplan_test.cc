// The scan planner against the equations of thesis §6.2, evaluated by brute force on small plans.
#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "services/scanplan/adapter/scanplan_job.h"
#include "services/scanplan/coverage_model.h"
#include "services/scanplan/coverage_state.h"
#include "services/scanplan/greedy_planner.h"
#include "services/scanplan/plan_reader.h"
#include "services/scanplan/scan_planner.h"
#include "services/scanplan/sequence_replay.h"
#include "services/scanplan/visibility.h"
#include "tests/scanplan/brute_force.h"
#include "tests/testing/temp_dir.h"

namespace scanforge {
namespace {

using ::testing::HasSubstr;

// A 30 × 20 m hall (coordinates off the cell grid, so that no cell centre lies on a shadow's
// edge): outer walls, a rack row and a column as solids, a partition wall from the south wall
// with a door gap to the north, and a short free-standing wall.
constexpr char kHallJson[] = R"({
  "segments": [[[0.1317, 0.2113], [30.0711, 0.2113]], [[30.0711, 0.2113], [30.0711, 20.3291]],
               [[30.0711, 20.3291], [0.1317, 20.3291]], [[0.1317, 20.3291], [0.1317, 0.2113]],
               [[22.0697, 0.2113], [22.0697, 12.1303]], [[3.3119, 14.1737], [9.7283, 16.2911]]],
  "solids": [[[5.1137, 6.1687], [19.2731, 6.1687], [19.2731, 7.4129], [5.1137, 7.4129]],
             [[25.3123, 15.2719], [25.8331, 15.2719], [25.8331, 15.7907], [25.3123, 15.7907]]]
})";

FloorPlan Hall() { return *ParsePlanJson(kHallJson); }

ScanplanOptions SmallOptions() {
  ScanplanOptions o;
  o.cell = 0.5;
  o.lines_per_m2 = 50;
  return o;
}

TEST(CoverageModelTest, MatchesEquation66AndTheAnnulus) {
  const ScanplanOptions o = SmallOptions();
  const CoverageModel model(o);
  for (double rho : {0.3, 1.0, 4.2, 17.0, 40.0}) {
    EXPECT_NEAR(model.F(rho), brute::F(rho, o), 1e-9) << rho;
  }
  // F falls with the distance; at 10 m a 0.5 m cell holds about δh/(ρ² + h²)/r lines.
  EXPECT_GT(model.F(2), model.F(10));
  EXPECT_NEAR(model.F(10), 0.5 * 2 / (100 + 4) / 1.25e-3, 0.2);
  // The foot of the scanner (β = 0 = θmin) and beyond h tan θmax (45.8 m) see nothing.
  EXPECT_EQ(model.c(0, 0), 0);
  EXPECT_GT(model.c(0, 1), 0);
  EXPECT_FLOAT_EQ(model.c(0, 1), static_cast<float>(o.TargetLines()));  // capped at R δ²
  EXPECT_EQ(model.c(0, 92), 0);                                         // 46 m
  EXPECT_GT(model.c(0, 91), 0);                                         // 45.5 m
}

TEST(VisibilityTest, EveryCandidateSeesWhatTheEquationsSay) {
  const FloorPlan plan = Hall();
  const ScanplanOptions o = SmallOptions();
  absl::StatusOr<PlanGrid> grid = BuildPlanGrid(plan, o.cell);
  ASSERT_TRUE(grid.ok()) << grid.status();
  const CoverageModel model(o);
  std::vector<int64_t> stations;
  // Every 7th candidate: all parts of the hall, in reasonable time.
  for (size_t i = 0; i < grid->candidates.size(); i += 7) stations.push_back(grid->candidates[i]);
  absl::StatusOr<VisibilitySet> set = VisibilitySet::Compute(*grid, model, stations, 2);
  ASSERT_TRUE(set.ok());
  int64_t seen = 0;
  for (size_t i = 0; i < stations.size(); ++i) {
    double total = 0;
    for (int64_t c = 0; c < grid->frame.cells(); ++c) {
      const double expected = brute::C(*grid, plan, o, stations[i], c);
      const float got = CoverageAt(*grid, model, stations[i], set->Runs(i), c);
      ASSERT_NEAR(got, expected, 1e-4 * o.TargetLines())
          << "station " << grid->Center(stations[i]).transpose() << " cell "
          << grid->Center(c).transpose();
      total += expected;
      seen += expected > 0;
    }
    EXPECT_NEAR(set->Total(i), total, 1e-6 * total + 1e-3);
  }
  EXPECT_GT(seen, 0);
}

TEST(PlanGridTest, CandidatesKeepOffSolidsAndSegments) {
  const FloorPlan plan = Hall();
  absl::StatusOr<PlanGrid> grid = BuildPlanGrid(plan, 0.5);
  ASSERT_TRUE(grid.ok());
  for (int32_t c : grid->candidates) {
    const Eigen::Vector2d p = grid->Center(c);
    for (const PlanSegment& s : plan.segments) ASSERT_GE(DistanceToSegment(s, p), 0.5);
    for (const Polygon2d& solid : plan.solids) ASSERT_FALSE(InsidePolygon(solid, p));
    ASSERT_GT(p.x(), 0.1317);
    ASSERT_LT(p.x(), 30.0711);
  }
  // Inside the rack row: neither floor nor candidate.
  const int64_t in_rack = grid->Index(grid->frame.ColumnOf(12.0), grid->frame.RowOf(6.8));
  EXPECT_FALSE(grid->Is(in_rack, kFloorCell));
  EXPECT_TRUE(grid->Is(in_rack, kSolidCell));
}

// The greedy's stations, checked by brute force: (6.2) on every coverable cell, (6.3) on every
// station after the first, positions clear of segments and solids.
void ExpectConstraintsHold(const FloorPlan& plan, const ScanplanOptions& o,
                           const ScanPlan& result) {
  std::vector<int64_t> stations;
  for (const PlannedStation& s : result.stations) stations.push_back(s.cell);
  ASSERT_FALSE(stations.empty());
  const PlanGrid& g = result.grid;
  const std::vector<double> sums = brute::Sums(g, plan, o, stations);
  std::vector<uint8_t> coverable(static_cast<size_t>(g.frame.cells()), 0);
  for (int32_t cand : g.candidates) {
    for (int64_t c = 0; c < g.frame.cells(); ++c) {
      if (!coverable[c] && brute::C(g, plan, o, cand, c) > 0) coverable[c] = 1;
    }
  }
  int64_t coverable_cells = 0;
  for (int64_t c = 0; c < g.frame.cells(); ++c) {
    if (!coverable[c]) continue;
    ++coverable_cells;
    ASSERT_GE(sums[c], o.TargetLines() * (1 - 1e-4)) << "cell " << g.Center(c).transpose();
  }
  EXPECT_EQ(coverable_cells, result.coverable_cells);
  EXPECT_EQ(result.covered_cells, coverable_cells);
  for (size_t t = 1; t < stations.size(); ++t) {
    const double overlap = brute::Overlap(g, plan, o, stations, t);
    EXPECT_GE(overlap, o.overlap - 1e-6) << "station " << t + 1;
    EXPECT_NEAR(result.stations[t].overlap, overlap, 1e-4);
  }
  for (const PlannedStation& s : result.stations) {
    for (const PlanSegment& seg : plan.segments) {
      EXPECT_GE(DistanceToSegment(seg, {s.x, s.y}), o.cell);
    }
    for (const Polygon2d& solid : plan.solids) EXPECT_FALSE(InsidePolygon(solid, {s.x, s.y}));
  }
}

TEST(ScanPlannerTest, GreedyMeetsCoverageAndOverlap) {
  const FloorPlan plan = Hall();
  ScanplanOptions o = SmallOptions();
  o.reduce = false;
  o.route = false;
  absl::StatusOr<ScanPlan> result = PlanScanStations(plan, o);
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_GE(result->stations.size(), 2u);
  ExpectConstraintsHold(plan, o, *result);
}

TEST(ScanPlannerTest, ReductionAndRouteKeepBothConstraints) {
  const FloorPlan plan = Hall();
  ScanplanOptions o = SmallOptions();
  o.lines_per_m2 = 150;  // more stations, more to reduce
  absl::StatusOr<ScanPlan> result = PlanScanStations(plan, o);
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_LE(result->stations_reduced, result->stations_greedy);
  EXPECT_EQ(result->stations_reduced, result->stations_greedy - result->removed - result->swaps);
  EXPECT_EQ(static_cast<int>(result->stations.size()), result->stations_reduced);
  EXPECT_GT(result->route_length_m, 0);
  ExpectConstraintsHold(plan, o, *result);
}

TEST(GreedyTest, LazyPicksWhatTheExhaustiveSearchPicks) {
  const FloorPlan plan = Hall();
  ScanplanOptions o = SmallOptions();
  o.lines_per_m2 = 150;
  absl::StatusOr<PlanGrid> grid = BuildPlanGrid(plan, o.cell);
  ASSERT_TRUE(grid.ok());
  const CoverageModel model(o);
  absl::StatusOr<VisibilitySet> set = VisibilitySet::Compute(
      *grid, model, std::vector<int64_t>(grid->candidates.begin(), grid->candidates.end()), 2);
  ASSERT_TRUE(set.ok());
  CoverageState lazy_state(*grid, model), exhaustive_state(*grid, model), one_thread(*grid, model);
  absl::StatusOr<GreedyResult> lazy =
      RunGreedy(*grid, model, *set, o.overlap, GreedySearch::kLazy, 2, lazy_state);
  absl::StatusOr<GreedyResult> exhaustive =
      RunGreedy(*grid, model, *set, o.overlap, GreedySearch::kExhaustive, 2, exhaustive_state);
  absl::StatusOr<GreedyResult> single =
      RunGreedy(*grid, model, *set, o.overlap, GreedySearch::kLazy, 1, one_thread);
  ASSERT_TRUE(lazy.ok() && exhaustive.ok() && single.ok());
  EXPECT_EQ(lazy->stations, exhaustive->stations);
  EXPECT_EQ(lazy->stations, single->stations);
  EXPECT_LT(lazy->evaluations, exhaustive->evaluations);
  // The replay of the sequence gives the same gains.
  CoverageState replay_state(*grid, model);
  const SequenceReplay replay =
      ReplaySequence(*set, lazy->stations, o.overlap, false, replay_state);
  EXPECT_TRUE(replay.feasible());
  ASSERT_EQ(replay.gains.size(), lazy->gains.size());
  for (size_t k = 0; k < replay.gains.size(); ++k)
    EXPECT_DOUBLE_EQ(replay.gains[k], lazy->gains[k]);
}

TEST(ScanPlannerTest, TwoRunsGiveTheSamePlan) {
  const FloorPlan plan = Hall();
  ScanplanOptions o = SmallOptions();
  o.lines_per_m2 = 100;
  absl::StatusOr<ScanPlan> a = PlanScanStations(plan, o);
  o.threads = 1;
  absl::StatusOr<ScanPlan> b = PlanScanStations(plan, o);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->stations.size(), b->stations.size());
  for (size_t k = 0; k < a->stations.size(); ++k) {
    EXPECT_EQ(a->stations[k].cell, b->stations[k].cell) << k;
  }
  EXPECT_EQ(a->lines, b->lines);
}

TEST(PlacementEvaluationTest, FlagsWhatFailsWhere) {
  const FloorPlan plan = Hall();
  const ScanplanOptions o = SmallOptions();
  // One station west of the partition, one inside the rack, one far east (little overlap).
  const std::vector<ManualStation> manual = {{1, 10.2, 3.1}, {2, 12.0, 6.8}, {3, 26.4, 3.3}};
  absl::StatusOr<ScanPlan> result = EvaluatePlacement(plan, manual, o);
  ASSERT_TRUE(result.ok()) << result.status();
  ASSERT_EQ(result->stations.size(), 3u);
  EXPECT_TRUE(result->stations[0].violations.empty());
  EXPECT_THAT(result->stations[1].violations, ::testing::Contains(HasSubstr("inside a solid")));
  EXPECT_THAT(result->stations[2].violations, ::testing::Contains("overlap"));
  EXPECT_LT(result->covered_cells, result->grid.floor_cells);
  EXPECT_FALSE(result->uncovered.empty());
  // The snapped position is the cell's centre.
  EXPECT_DOUBLE_EQ(result->stations[0].x,
                   result->grid.frame.CenterX(result->grid.frame.ColumnOf(10.2)));
  EXPECT_NEAR(
      result->stations[2].overlap,
      brute::Overlap(result->grid, plan, o,
                     {result->stations[0].cell, result->stations[1].cell, result->stations[2].cell},
                     2),
      1e-4);
}

TEST(StationsParserTest, ReadsJsonAndCsv) {
  absl::StatusOr<std::vector<ManualStation>> json = ParseStations(
      "s.json", R"({"stations": [{"order": 2, "x": 1.5, "y": 2}, {"order": 1, "x": 3, "y": 4}]})");
  ASSERT_TRUE(json.ok()) << json.status();
  ASSERT_EQ(json->size(), 2u);
  EXPECT_EQ((*json)[0].x, 3);
  absl::StatusOr<std::vector<ManualStation>> csv = ParseStations("s.csv", "x,y\n1,2\n3.5,4\n");
  ASSERT_TRUE(csv.ok()) << csv.status();
  EXPECT_EQ(csv->size(), 2u);
  EXPECT_EQ((*csv)[1].order, 2);
  absl::StatusOr<std::vector<ManualStation>> bad = ParseStations("s.csv", "1,2\n1,a\n");
  EXPECT_EQ(bad.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(bad.status().message(), HasSubstr("line 2"));
}

// A DXF in the R12 form CAD programs still write, one entity per type.
std::string Dxf(const std::string& entities) {
  return "0\nSECTION\n2\nENTITIES\n" + entities + "0\nENDSEC\n0\nEOF\n";
}
std::string Line(const std::string& layer, double x1, double y1, double x2, double y2) {
  return absl::StrCat("0\nLINE\n8\n", layer, "\n10\n", x1, "\n20\n", y1, "\n30\n0\n11\n", x2,
                      "\n21\n", y2, "\n31\n0\n");
}

TEST(PlanReaderDxfTest, ReadsEveryEntityType) {
  // The outline as a closed LWPOLYLINE holds everything else: walls, not a solid.
  const std::string outline =
      "0\nLWPOLYLINE\n8\nH2000\n90\n4\n70\n1\n10\n0\n20\n0\n10\n40\n20\n0\n10\n40\n20\n30\n10\n0\n"
      "20\n30\n";
  // A closed POLYLINE (a rack): a solid.
  const std::string rack =
      "0\nPOLYLINE\n8\nH2000\n66\n1\n70\n1\n10\n0\n20\n0\n"
      "0\nVERTEX\n8\nH2000\n10\n5\n20\n5\n0\nVERTEX\n8\nH2000\n10\n15\n20\n5\n"
      "0\nVERTEX\n8\nH2000\n10\n15\n20\n6.2\n0\nVERTEX\n8\nH2000\n10\n5\n20\n6.2\n0\nSEQEND\n";
  const std::string column = "0\nCIRCLE\n8\nH2000\n10\n30\n20\n20\n40\n0.4\n";
  const std::string arc = "0\nARC\n8\nH2000\n10\n20\n20\n15\n40\n3\n50\n0\n51\n90\n";
  const std::string low = Line("H1000", 1, 1, 2, 2);  // another layer: left out
  absl::StatusOr<FloorPlan> plan =
      ReadPlanDxf(Dxf(outline + rack + column + arc + Line("H2000", 25, 0, 25, 10) + low), "H2000");
  ASSERT_TRUE(plan.ok()) << plan.status();
  EXPECT_EQ(plan->layer_used, "H2000");
  ASSERT_EQ(plan->solids.size(), 2u);  // the rack and the column
  EXPECT_EQ(plan->solids[0].size(), 4u);
  EXPECT_GE(plan->solids[1].size(), 16u);
  for (const Eigen::Vector2d& p : plan->solids[1])
    EXPECT_NEAR((p - Eigen::Vector2d(30, 20)).norm(), 0.4, 1e-9);
  // 4 outline + 4 rack + the circle's chords + the arc's chords + 1 line.
  const size_t arc_chords = plan->segments.size() - 4 - 4 - plan->solids[1].size() - 1;
  EXPECT_GE(arc_chords, 9u);  // 90° in steps of at most 10°
  bool has_line = false, has_h1000 = false;
  int on_arc = 0;
  for (const PlanSegment& s : plan->segments) {
    has_line = has_line || (s.a == Eigen::Vector2d(25, 0) && s.b == Eigen::Vector2d(25, 10));
    has_h1000 = has_h1000 || s.a == Eigen::Vector2d(1, 1);
    // The arc's chords end on the circle of radius 3 around (20, 15), between 0° and 90°.
    const Eigen::Vector2d r = s.b - Eigen::Vector2d(20, 15);
    if (std::abs(r.norm() - 3) < 1e-9 && r.x() > -1e-9 && r.y() > -1e-9) ++on_arc;
  }
  EXPECT_TRUE(has_line);
  EXPECT_FALSE(has_h1000);
  EXPECT_EQ(static_cast<size_t>(on_arc), arc_chords);
  // Every layer when the named one is absent.
  absl::StatusOr<FloorPlan> all = ReadPlanDxf(Dxf(low + Line("X", 0, 0, 5, 0)), "H2000");
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(all->layer_used, "*");
  EXPECT_EQ(all->segments.size(), 2u);
  EXPECT_FALSE(all->warnings.empty());
  // Bulges: a closed LWPOLYLINE of two half circles (a round column) is a solid of many points.
  const std::string round =
      "0\nLWPOLYLINE\n8\n0\n90\n2\n70\n1\n10\n0\n20\n0\n42\n1\n10\n2\n20\n0\n42\n1\n";
  absl::StatusOr<FloorPlan> bulged = ReadPlanDxf(Dxf(round + Line("0", 10, 10, 12, 10)), "*");
  ASSERT_TRUE(bulged.ok()) << bulged.status();
  ASSERT_EQ(bulged->solids.size(), 1u);
  for (const Eigen::Vector2d& p : bulged->solids[0])
    EXPECT_NEAR((p - Eigen::Vector2d(1, 0)).norm(), 1, 1e-9);
}

TEST(PlanReaderTest, ReadsPlanJsonAndNamesBadInput) {
  absl::StatusOr<FloorPlan> plan = ReadPlan(
      "plan.json",
      R"({"segments": [[[0, 0], [10, 0]], [[10, 0], [10, 5]]], "floor": [[0, 0], [10, 0], [10, 5], [0, 5]]})",
      "H2000");
  ASSERT_TRUE(plan.ok()) << plan.status();
  EXPECT_EQ(plan->segments.size(), 2u);
  EXPECT_EQ(plan->floor.size(), 4u);
  EXPECT_EQ(plan->format, "json");

  const auto error = [](absl::string_view name, absl::string_view text) {
    return ReadPlan(name, text, "H2000").status();
  };
  absl::Status s = error("p.json", R"({"segments": [[[0, 0], [1]]]})");
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), HasSubstr("segments[0][1]"));
  s = error("p.json", R"({"floor": [[0, 0], [1, 0], [1, 1]]})");
  EXPECT_THAT(s.message(), HasSubstr("segments"));
  s = error("p.json", R"({"segments": [[[0, 0], [1, 0]]], "floor": [[0, 0], [1, 0]]})");
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), HasSubstr("floor"));
  s = error("p.dxf", Dxf("0\nTEXT\n8\n0\n10\n0\n20\n0\n40\n1\n1\nhello\n"));
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), HasSubstr("no usable entity"));
  s = error("p.json", "not json");
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
}

TEST(PlanGridTest, NamesOpenOutlinesAndPlansWithoutFreeCells) {
  // Three walls of a room: nothing enclosed.
  absl::StatusOr<FloorPlan> open = ParsePlanJson(
      R"({"segments": [[[0, 0], [10, 0]], [[10, 0], [10, 10]], [[10, 10], [0, 10]]]})");
  ASSERT_TRUE(open.ok());
  absl::Status s = BuildPlanGrid(*open, 0.5).status();
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), HasSubstr("open outline"));
  // A corridor 1.1 m wide: its free cells all lie within one cell of a wall.
  absl::StatusOr<FloorPlan> narrow = ParsePlanJson(
      R"({"segments": [[[0, 0.3], [10, 0.3]], [[10, 0.3], [10, 1.4]], [[10, 1.4], [0, 1.4]], [[0, 1.4], [0, 0.3]]]})");
  ASSERT_TRUE(narrow.ok());
  s = BuildPlanGrid(*narrow, 0.5).status();
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), HasSubstr("no free cell"));
}

TEST(ScanplanOptionsTest, OutOfRangeParametersAreNamed) {
  ScanplanOptions o;
  o.min_incidence_deg = 88;
  EXPECT_THAT(o.Validate().message(), HasSubstr("theta_min"));
  o = ScanplanOptions();
  o.min_range = 150;
  EXPECT_EQ(o.Validate().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(o.Validate().message(), HasSubstr("d-"));
  o = ScanplanOptions();
  o.overlap = 1.5;
  EXPECT_THAT(o.Validate().message(), HasSubstr("overlap"));
  v1::ScanplanParams params;
  params.set_cell(-1);
  EXPECT_THAT(ScanplanOptionsFromParams(params).status().message(), HasSubstr("cell"));
}

TEST(ScanplanJobTest, WritesEveryDeliverableAndStationsJsonHasTheIssuesKeys) {
  TempDir dir;
  ScanplanInput input{.plan_name = "hall.json", .plan = kHallJson};
  absl::StatusOr<v1::ScanplanReport> report =
      RunScanplanJob(input, SmallOptions(), dir.path() + "/out");
  ASSERT_TRUE(report.ok()) << report.status();
  for (const char* name : {kStationsJsonFile, kStationsCsvFile, kStationsDxfFile, kCoverageMapFile,
                           kScanplanReportFile}) {
    EXPECT_TRUE(std::ifstream(dir.path() + "/out/" + name).good()) << name;
  }
  std::ifstream in(dir.path() + "/out/" + kStationsJsonFile);
  std::stringstream text;
  text << in.rdbuf();
  google::protobuf::Value root;
  ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(text.str(), &root).ok()) << text.str();
  const auto keys = [](const google::protobuf::Value& v) {
    std::set<std::string> out;
    for (const auto& [k, unused] : v.struct_value().fields()) out.insert(k);
    return out;
  };
  EXPECT_EQ(keys(root), (std::set<std::string>{"params", "stations", "coverage"}));
  const auto& fields = root.struct_value().fields();
  EXPECT_EQ(
      keys(fields.at("params")),
      (std::set<std::string>{"cell", "lines_per_m2", "overlap", "scanner_height", "resolution_mrad",
                             "min_range", "max_range", "max_incidence_deg", "min_incidence_deg"}));
  EXPECT_EQ(keys(fields.at("coverage")), (std::set<std::string>{"cells", "covered", "fraction"}));
  const auto& stations = fields.at("stations").list_value();
  ASSERT_EQ(stations.values_size(), report->stations_size());
  EXPECT_EQ(keys(stations.values(0)), (std::set<std::string>{"order", "x", "y"}));
  EXPECT_EQ(stations.values(0).struct_value().fields().at("order").number_value(), 1);
  EXPECT_EQ(fields.at("params").struct_value().fields().at("overlap").number_value(), 0.33);
  EXPECT_EQ(fields.at("coverage").struct_value().fields().at("cells").number_value(),
            report->cells());
  // A bad plan writes nothing.
  ScanplanInput bad{.plan_name = "bad.json", .plan = R"({"segments": []})"};
  EXPECT_EQ(RunScanplanJob(bad, SmallOptions(), dir.path() + "/bad").status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_FALSE(std::ifstream(dir.path() + "/bad/" + kStationsJsonFile).good());
}

}  // namespace
}  // namespace scanforge
