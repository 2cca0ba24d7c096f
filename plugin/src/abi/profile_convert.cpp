#include "abi/profile_convert.h"

#include <string>

#include "abi/guard.h"
#include "core/error.h"

namespace dlls::abi {

std::vector<ProfileOverride> profilesFromC(const dlls_profile_override *profiles, uint32_t count,
                                           const char *name) {
    const std::string entry = std::string(name) + "[i]";
    if (count > 0) requirePointer(profiles, name);
    std::vector<ProfileOverride> out;
    for (uint32_t k = 0; k < count; ++k) {
        requirePointer(profiles[k].id, (entry + ".id").c_str());
        requirePointer(profiles[k].profile, (entry + ".profile").c_str());
        ProfileOverride p{profiles[k].id, {}};
        std::string why;
        if (!parseProfile(profiles[k].profile, p.profile, why))
            throwInvalid("profile override for \"" + p.id + "\": " + why);
        out.push_back(std::move(p));
    }
    return out;
}

}  // namespace dlls::abi
