// cli_numbers.h: strict parsing of the command line's numbers and comma lists.
#pragma once

#include <string>
#include <vector>

namespace demo {

// Parses a whole string as a double ("1e-3", "-2", "nan"); throws std::invalid_argument
// naming `option` when anything is left over or nothing is a number.
double parseNumber(const std::string &text, const std::string &option);

// Parses "a,b,c" (or another separator: "WxH") into between minCount and maxCount numbers
// (no spaces).
std::vector<double> parseList(const std::string &text, const std::string &option, size_t minCount,
                              size_t maxCount, char separator = ',');

}  // namespace demo
