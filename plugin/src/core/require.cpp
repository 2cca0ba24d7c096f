#include "core/require.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace dlls {

void requireFinite(const char *name, double value) {
    if (!std::isfinite(value))
        throwInvalid(std::string(name) + " must be a finite number, got " + formatNumber(value));
}

void requirePositive(const char *name, double value) {
    requireFinite(name, value);
    if (!(value > 0)) throwInvalid(std::string(name) + " must be > 0, got " + formatNumber(value));
}

void requireNonNegative(const char *name, double value) {
    requireFinite(name, value);
    if (!(value >= 0))
        throwInvalid(std::string(name) + " must be >= 0, got " + formatNumber(value));
}

void requireAtMost(const char *name, double value, double most) {
    if (!(std::abs(value) <= most))
        throwInvalid(std::string(name) + " must be at most " + formatNumber(most) +
                     " in magnitude, got " + formatNumber(value));
}

}  // namespace dlls
