// profile_convert.h: a host's profile overrides (dlls_profile_override), checked and parsed.
#pragma once

#include <dlls/dlls.h>

#include <vector>

#include "scene/svg_objects.h"

namespace dlls::abi {

// count entries of `profiles` (named `name` in messages): pointers present, each profile in
// data-profile's grammar; a bad one is Error(InvalidArgument) naming its id.
std::vector<ProfileOverride> profilesFromC(const dlls_profile_override *profiles, uint32_t count,
                                           const char *name);

}  // namespace dlls::abi
