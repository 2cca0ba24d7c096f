// rgb.h: linear RGB values, the colour types every room shares.
#pragma once

#include <array>

namespace dlls {

// A linear RGB value in single precision (a gel's transmission, an irradiance).
using Rgb = std::array<float, 3>;
// A linear RGB colour or factor in double precision (ambient light, a light's colour).
using RgbFactor = std::array<double, 3>;

}  // namespace dlls
