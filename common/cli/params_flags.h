#ifndef SCANFORGE_COMMON_CLI_PARAMS_FLAGS_H_
#define SCANFORGE_COMMON_CLI_PARAMS_FLAGS_H_

#include <google/protobuf/message.h>

#include "absl/status/status.h"
#include "common/cli/flag_set.h"

namespace scanforge::cli {

// Sets every field of `params` whose (scanforge.v1.param) option declares a default to it.
// INTERNAL if a declared default does not parse as its field's type (a bug in the .proto).
absl::Status ApplyDeclaredDefaults(google::protobuf::Message& params);

// Binds a flag for every field of `params` that has a (scanforge.v1.param) option and is not
// hidden: named after the field (or the option's `flag`), documented by its `doc` and `unit`,
// its default the declared one (applied to `params` first). A `file` field's flag takes a path
// and puts the file's contents in the field. `params` must outlive the flag set.
absl::Status BindParamsFlags(FlagSet& flags, google::protobuf::Message& params);

// Parses `value` into `field` of `message` as a flag would (numbers, true/false, enum names,
// comma-separated lists for repeated fields); INVALID_ARGUMENT naming the field otherwise.
absl::Status SetFieldFromText(google::protobuf::Message& message,
                              const google::protobuf::FieldDescriptor& field,
                              absl::string_view value);

}  // namespace scanforge::cli

#endif  // SCANFORGE_COMMON_CLI_PARAMS_FLAGS_H_
