// require.h: checks of one number against a domain, throwing Error(InvalidArgument) with a
// message that names the value ("alpha_s must be > 0, got -1").
#pragma once

namespace dlls {

void requireFinite(const char *name, double value);
void requirePositive(const char *name, double value);             // finite and > 0
void requireNonNegative(const char *name, double value);          // finite and >= 0
void requireAtMost(const char *name, double value, double most);  // |value| <= most

}  // namespace dlls
