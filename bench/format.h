// format.h: numbers as the bench's CSV files and command lines write them.
#pragma once

#include <sstream>
#include <string>

namespace bench {

// Six significant digits.
inline std::string number(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

}  // namespace bench
