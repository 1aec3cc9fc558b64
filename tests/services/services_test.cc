// The one list of services: every definition complete, every parameter declared once in its
// .proto (name, default, doc) and agreeing with the options struct the service builds from it.
#include <google/protobuf/descriptor.h>
#include <google/protobuf/dynamic_message.h>

#include <fstream>
#include <regex>
#include <set>
#include <string>

#include "absl/strings/str_split.h"
#include "common/cli/params_flags.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "scanforge/v1/options.pb.h"
#include "services/all_services.h"
#include "services/collision/collision_options.h"
#include "services/floorplan/adapter/floorplan_job.h"
#include "services/ground/adapter/ground_job.h"
#include "services/ingest/ingest.h"
#include "services/scanplan/adapter/scanplan_job.h"

namespace scanforge {
namespace {

using ::testing::IsEmpty;
using ::testing::UnorderedElementsAreArray;

TEST(AllServicesTest, EveryKindHasAHandlerAndFullyDeclaredParams) {
  const ServiceRegistry& registry = AllServices();
  ASSERT_FALSE(registry.services().empty());
  for (const ServiceDefinition& service : registry.services()) {
    EXPECT_FALSE(service.summary.empty()) << service.name;
    ASSERT_FALSE(service.kinds.empty()) << service.name;
    for (const JobKind& kind : service.kinds) {
      ASSERT_NE(kind.params, nullptr) << kind.kind;
      EXPECT_TRUE(kind.run) << kind.kind;
      for (int i = 0; i < kind.params->field_count(); ++i) {
        const google::protobuf::FieldDescriptor& field = *kind.params->field(i);
        ASSERT_TRUE(field.options().HasExtension(v1::param))
            << kind.params->full_name() << "." << field.name() << " has no (param) option";
        EXPECT_FALSE(field.options().GetExtension(v1::param).doc().empty())
            << kind.params->full_name() << "." << field.name() << " has no doc";
      }
      // Every declared default parses as its field's type.
      google::protobuf::DynamicMessageFactory factory;
      std::unique_ptr<google::protobuf::Message> params(factory.GetPrototype(kind.params)->New());
      EXPECT_TRUE(cli::ApplyDeclaredDefaults(*params).ok()) << kind.kind;
    }
  }
}

TEST(AllServicesTest, RegistryRefusesDuplicates) {
  const auto noop = [](JobContext&) { return absl::OkStatus(); };
  const google::protobuf::Descriptor* params = v1::ParamSpec::descriptor();
  EXPECT_FALSE(ServiceRegistry::Create({{.name = "a", .summary = "", .kinds = {}},
                                        {.name = "a", .summary = "", .kinds = {}}})
                   .ok());
  EXPECT_FALSE(
      ServiceRegistry::Create(
          {{.name = "a", .summary = "", .kinds = {{.kind = "k", .params = params, .run = noop}}},
           {.name = "b", .summary = "", .kinds = {{.kind = "k", .params = params, .run = noop}}}})
          .ok());
  absl::StatusOr<ServiceRegistry> ok = ServiceRegistry::Create(
      {{.name = "a", .summary = "", .kinds = {{.kind = "k", .params = params, .run = noop}}}});
  ASSERT_TRUE(ok.ok());
  EXPECT_FALSE(ok->KindsOf({"nope"}).ok());
  EXPECT_EQ(*ok->KindsOf({}), std::vector<std::string>{"k"});
}

// The declared defaults of GroundParams give the options an empty message gives (0 = default).
TEST(ParamDefaultsTest, GroundParamsAgreeWithGroundJobOptions) {
  v1::GroundParams declared;
  ASSERT_TRUE(cli::ApplyDeclaredDefaults(declared).ok());
  absl::StatusOr<GroundJobOptions> a = GroundJobOptionsFromParams(declared);
  absl::StatusOr<GroundJobOptions> b = GroundJobOptionsFromParams(v1::GroundParams());
  ASSERT_TRUE(a.ok()) << a.status();
  ASSERT_TRUE(b.ok()) << b.status();
  const GroundOptions& x = a->segmentation;
  const GroundOptions& y = b->segmentation;
  EXPECT_EQ(x.virtual_points.auto_band, y.virtual_points.auto_band);
  EXPECT_DOUBLE_EQ(x.virtual_points.band_width_deg, y.virtual_points.band_width_deg);
  EXPECT_DOUBLE_EQ(x.virtual_points.beta, y.virtual_points.beta);
  EXPECT_DOUBLE_EQ(x.virtual_point_filter.max_slope, y.virtual_point_filter.max_slope);
  EXPECT_DOUBLE_EQ(x.voxel_size, y.voxel_size);
  EXPECT_DOUBLE_EQ(x.normal_radius, y.normal_radius);
  EXPECT_DOUBLE_EQ(x.normal_nu, y.normal_nu);
  EXPECT_DOUBLE_EQ(x.grow_radius, y.grow_radius);
  EXPECT_DOUBLE_EQ(x.range_noise, y.range_noise);
  EXPECT_DOUBLE_EQ(x.range_noise_per_m, y.range_noise_per_m);
  EXPECT_DOUBLE_EQ(x.grid_resolution, y.grid_resolution);
  EXPECT_EQ(x.threads, y.threads);
  EXPECT_EQ(x.tile_cache_bytes, y.tile_cache_bytes);
  EXPECT_DOUBLE_EQ(a->fill.gaps.max_hole_area_m2, b->fill.gaps.max_hole_area_m2);
  EXPECT_DOUBLE_EQ(a->fill.gaps.max_gap_width_m, b->fill.gaps.max_gap_width_m);
  EXPECT_DOUBLE_EQ(a->fill.gaps.max_gap_width_m, GapFillOptions().max_gap_width_m);
  EXPECT_DOUBLE_EQ(a->deviation_window_m, b->deviation_window_m);
  EXPECT_DOUBLE_EQ(a->regions.tolerance_m, b->regions.tolerance_m);
  EXPECT_EQ(a->classified_las, b->classified_las);
  EXPECT_EQ(a->ground_e57, b->ground_e57);
  // And both are the algorithm's own defaults.
  const GroundOptions thesis;
  EXPECT_DOUBLE_EQ(x.voxel_size, thesis.voxel_size);
  EXPECT_DOUBLE_EQ(x.grow_radius, thesis.grow_radius);
  EXPECT_DOUBLE_EQ(x.virtual_point_filter.max_slope, thesis.virtual_point_filter.max_slope);
}

TEST(ParamDefaultsTest, FloorplanParamsAgreeWithFloorplanOptions) {
  v1::FloorplanParams declared;
  ASSERT_TRUE(cli::ApplyDeclaredDefaults(declared).ok());
  absl::StatusOr<FloorplanJobOptions> a = FloorplanOptionsFromParams(declared);
  absl::StatusOr<FloorplanJobOptions> b = FloorplanOptionsFromParams(v1::FloorplanParams());
  ASSERT_TRUE(a.ok()) << a.status();
  ASSERT_TRUE(b.ok()) << b.status();
  EXPECT_TRUE(a->derive_voxel);
  EXPECT_TRUE(b->derive_voxel);
  const FloorplanOptions thesis;
  for (const FloorplanOptions* o : {&a->plan, &b->plan}) {
    EXPECT_EQ(o->height_limits, thesis.height_limits);
    EXPECT_DOUBLE_EQ(o->voxel_size, thesis.voxel_size);
    EXPECT_DOUBLE_EQ(o->voxel_size, 0.05);          // r_v (thesis §4.3)
    EXPECT_DOUBLE_EQ(o->structural_fraction, 0.9);  // b_th = 0.9 H
    EXPECT_DOUBLE_EQ(o->closing_m, 0.20);           // κ
    EXPECT_DOUBLE_EQ(o->region_fill_m2, 100);       // r_th
    EXPECT_DOUBLE_EQ(o->empty_fraction, 0.5);       // e_th
    EXPECT_EQ(o->unknown, UnknownSpace::kStructural);
    EXPECT_DOUBLE_EQ(o->refine_step_m, thesis.refine_step_m);
    EXPECT_DOUBLE_EQ(o->snap_factor, thesis.snap_factor);
    EXPECT_DOUBLE_EQ(o->simplify_tolerance_m, thesis.simplify_tolerance_m);
    EXPECT_EQ(o->remove_moving, thesis.remove_moving);
    EXPECT_DOUBLE_EQ(o->moving_witness_range_m, thesis.moving_witness_range_m);
    EXPECT_EQ(o->moving_witnesses, thesis.moving_witnesses);
    EXPECT_EQ(o->range_image_mib, thesis.range_image_mib);
    EXPECT_EQ(o->subgrid_voxels, thesis.subgrid_voxels);
    EXPECT_EQ(o->trace_batch_rays, thesis.trace_batch_rays);
    EXPECT_EQ(o->saturated_run_voxels, thesis.saturated_run_voxels);
    EXPECT_EQ(o->threads, thesis.threads);
  }
  v1::FloorplanParams low;
  low.add_height_limits(0.03);
  absl::StatusOr<FloorplanJobOptions> refused = FloorplanOptionsFromParams(low);
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(refused.status().message(), ::testing::HasSubstr("height_limits"));
  v1::FloorplanParams mode;
  mode.set_unknown("maybe");
  EXPECT_THAT(FloorplanOptionsFromParams(mode).status().message(), ::testing::HasSubstr("unknown"));
}

TEST(ParamDefaultsTest, IngestParamsAgreeWithIngestOptions) {
  v1::IngestParams declared;
  ASSERT_TRUE(cli::ApplyDeclaredDefaults(declared).ok());
  absl::StatusOr<IngestOptions> a = IngestOptionsFromParams(declared, {});
  absl::StatusOr<IngestOptions> b = IngestOptionsFromParams(v1::IngestParams(), {});
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_DOUBLE_EQ(a->tiling.tile_size, b->tiling.tile_size);
  EXPECT_DOUBLE_EQ(a->tiling.tile_size, IngestOptions().tiling.tile_size);
  EXPECT_EQ(a->name, b->name);
}

TEST(ParamDefaultsTest, CollisionParamsAgreeWithCollisionOptions) {
  v1::CollisionParams declared;
  ASSERT_TRUE(cli::ApplyDeclaredDefaults(declared).ok());
  absl::StatusOr<CollisionOptions> a = CollisionOptionsFromParams(declared);
  absl::StatusOr<CollisionOptions> b = CollisionOptionsFromParams(v1::CollisionParams());
  ASSERT_TRUE(a.ok()) << a.status();
  ASSERT_TRUE(b.ok()) << b.status();
  const CollisionOptions own;
  for (const CollisionOptions* o : {&*a, &*b}) {
    EXPECT_DOUBLE_EQ(o->corridor.floor_margin, own.corridor.floor_margin);
    EXPECT_DOUBLE_EQ(o->corridor.floor_margin, 0.01);  // the issue's floor_margin
    EXPECT_DOUBLE_EQ(o->corridor.index_cell, own.corridor.index_cell);
    EXPECT_DOUBLE_EQ(o->path.check.clearance_cap, own.path.check.clearance_cap);
    EXPECT_DOUBLE_EQ(o->path.check.clearance_cap, 1.0);  // clearances capped at 1 m
    EXPECT_EQ(o->path.check.clearance, own.path.check.clearance);
    EXPECT_DOUBLE_EQ(o->path.poses.step, own.path.poses.step);
    EXPECT_DOUBLE_EQ(o->path.poses.normal_baseline, own.path.poses.normal_baseline);
    EXPECT_DOUBLE_EQ(o->floor_resolution, own.floor_resolution);
    EXPECT_EQ(o->path.threads, own.path.threads);
    EXPECT_EQ(o->decomposition.max_parts, own.decomposition.max_parts);
    EXPECT_EQ(o->decomposition.voxels, own.decomposition.voxels);
    EXPECT_DOUBLE_EQ(o->decomposition.concavity, own.decomposition.concavity);
  }
  v1::CollisionParams bad;
  bad.set_threads(1000);
  EXPECT_THAT(CollisionOptionsFromParams(bad).status().message(), ::testing::HasSubstr("threads"));
}

// The declared defaults of ScanplanParams are the thesis's (§6.4), as ScanplanOptions has them.
TEST(ParamDefaultsTest, ScanplanParamsAgreeWithScanplanOptions) {
  v1::ScanplanParams declared;
  ASSERT_TRUE(cli::ApplyDeclaredDefaults(declared).ok());
  absl::StatusOr<ScanplanOptions> a = ScanplanOptionsFromParams(declared);
  absl::StatusOr<ScanplanOptions> b = ScanplanOptionsFromParams(v1::ScanplanParams());
  ASSERT_TRUE(a.ok()) << a.status();
  ASSERT_TRUE(b.ok()) << b.status();
  const ScanplanOptions thesis;
  for (const ScanplanOptions* o : {&*a, &*b}) {
    EXPECT_DOUBLE_EQ(o->cell, thesis.cell);
    EXPECT_DOUBLE_EQ(o->lines_per_m2, thesis.lines_per_m2);
    EXPECT_DOUBLE_EQ(o->overlap, thesis.overlap);
    EXPECT_DOUBLE_EQ(o->scanner_height, thesis.scanner_height);
    EXPECT_DOUBLE_EQ(o->resolution_mrad, thesis.resolution_mrad);
    EXPECT_DOUBLE_EQ(o->min_range, thesis.min_range);
    EXPECT_DOUBLE_EQ(o->max_range, thesis.max_range);
    EXPECT_DOUBLE_EQ(o->max_incidence_deg, thesis.max_incidence_deg);
    EXPECT_DOUBLE_EQ(o->min_incidence_deg, thesis.min_incidence_deg);
    EXPECT_EQ(o->layer, thesis.layer);
    EXPECT_EQ(o->reduce, thesis.reduce);
    EXPECT_EQ(o->route, thesis.route);
    EXPECT_EQ(o->threads, thesis.threads);
  }
  EXPECT_DOUBLE_EQ(thesis.scanner_height, 2);
  EXPECT_DOUBLE_EQ(thesis.resolution_mrad, 1.25);
  EXPECT_DOUBLE_EQ(thesis.max_incidence_deg, 87.5);
  EXPECT_DOUBLE_EQ(thesis.overlap, 0.33);
}

TEST(ParamDefaultsTest, OutOfRangeValuesNameTheField) {
  v1::GroundParams params;
  params.set_threads(1000);
  absl::StatusOr<GroundJobOptions> options = GroundJobOptionsFromParams(params);
  ASSERT_FALSE(options.ok());
  EXPECT_THAT(options.status().message(), ::testing::HasSubstr("threads"));
  v1::IngestParams ingest;
  ingest.set_tile_size(0.1);
  EXPECT_THAT(IngestOptionsFromParams(ingest, {}).status().message(),
              ::testing::HasSubstr("tile_size"));
}

// The deployments run every service: a worker whose --services pins a list must list them all.
std::set<std::string> PinnedServices(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  // Comments may mention --services; only the lines that run count.
  std::string content, line;
  while (std::getline(in, line)) {
    const size_t start = line.find_first_not_of(" \t");
    if (start != std::string::npos && line[start] == '#') continue;
    content += line + "\n";
  }
  std::set<std::string> pinned;
  const std::regex flag(R"(--services[= ]\"?([A-Za-z0-9_,.-]+))");
  for (auto it = std::sregex_iterator(content.begin(), content.end(), flag);
       it != std::sregex_iterator(); ++it) {
    for (absl::string_view name : absl::StrSplit((*it)[1].str(), ',', absl::SkipEmpty())) {
      pinned.emplace(name);
    }
    pinned.insert("<pinned>");
  }
  return pinned;
}

TEST(DeploymentsTest, ComposeAndKubernetesWorkersRunEveryService) {
  std::set<std::string> expected = {"<pinned>"};
  for (const std::string& name : AllServices().service_names()) expected.insert(name);
  for (const char* file : {"deploy/docker-compose.yml", "deploy/k8s/worker-deployment.yaml"}) {
    const std::set<std::string> pinned =
        PinnedServices(std::string(SCANFORGE_SOURCE_DIR) + "/" + file);
    // No --services at all: the worker's default, every service.
    if (pinned.empty()) continue;
    EXPECT_THAT(pinned, UnorderedElementsAreArray(expected)) << file;
  }
}

}  // namespace
}  // namespace scanforge
