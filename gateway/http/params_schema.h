#ifndef SCANFORGE_GATEWAY_HTTP_PARAMS_SCHEMA_H_
#define SCANFORGE_GATEWAY_HTTP_PARAMS_SCHEMA_H_

#include <string>

#include "common/jobs/service_registry.h"

namespace scanforge::http {

// Every job kind of `registry` with its params, read from the params messages and their
// ParamSpec options (scanforge/v1/options.proto) — the same source the CLI builds its flags
// from — so the dashboard's submit form shows each field with its default, unit and doc:
// {"kinds": [{"kind", "service", "summary", "params": [{"name", "type", "repeated", "default",
// "unit", "doc", "hidden", "file", "enum": [...]}]}]}.
std::string KindsSchemaJson(const ServiceRegistry& registry);

}  // namespace scanforge::http

#endif  // SCANFORGE_GATEWAY_HTTP_PARAMS_SCHEMA_H_
