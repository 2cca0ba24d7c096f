// light_json.h: the derived light as the JSON of `dlls-demo light --json` (docs/cli.md).
#pragma once

#include <dlls/dlls.h>

#include <nlohmann/json.hpp>

namespace demo {

nlohmann::ordered_json lightToJson(const dlls_light_params &params,
                                   const dlls_light_derived &derived);

}  // namespace demo
