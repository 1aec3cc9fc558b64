#include "common/rpc/params_survey.h"

#include "gtest/gtest.h"
#include "scanforge/v1/ground.pb.h"

namespace scanforge {
namespace {

TEST(ParamsSurveyTest, ReadsAndSetsTheSurveyIdOfAnyKnownParams) {
  v1::GroundParams ground;
  ground.set_survey_id("s1");
  ground.set_voxel_size(0.01);
  google::protobuf::Any params;
  params.PackFrom(ground);
  EXPECT_EQ(*ParamsSurveyId(params), "s1");
  ASSERT_TRUE(SetParamsSurveyId(params, "s2").ok());
  v1::GroundParams back;
  ASSERT_TRUE(params.UnpackTo(&back));
  EXPECT_EQ(back.survey_id(), "s2");
  EXPECT_EQ(back.voxel_size(), 0.01);  // the other fields kept
}

TEST(ParamsSurveyTest, UnknownTypesAndTypesWithoutTheFieldAreRefused) {
  google::protobuf::Any unknown;
  unknown.set_type_url("type.googleapis.com/no.such.Params");
  EXPECT_EQ(ParamsSurveyId(unknown).status().code(), absl::StatusCode::kNotFound);
  google::protobuf::Any lengths;
  lengths.PackFrom(v1::GroundLengths());
  EXPECT_EQ(ParamsSurveyId(lengths).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(SetParamsSurveyId(lengths, "s").code(), absl::StatusCode::kInvalidArgument);
  google::protobuf::Any broken;
  broken.set_type_url("type.googleapis.com/scanforge.v1.GroundParams");
  broken.set_value("\xff\xff\xff");
  EXPECT_EQ(ParamsSurveyId(broken).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(ParamsSurveyId(google::protobuf::Any()).status().code(),
            absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace scanforge
