// interfaces.h: the function tables the plugin hands out, one per interface id.
#pragma once

#include <dlls/dlls.h>

namespace dlls::abi {

const dlls_core_v1 &coreInterfaceV1();
const dlls_light_v1 &lightInterfaceV1();

}  // namespace dlls::abi
