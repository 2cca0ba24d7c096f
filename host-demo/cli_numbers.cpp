#include "cli_numbers.h"

#include <charconv>
#include <stdexcept>

namespace demo {

double parseNumber(const std::string &text, const std::string &option) {
    double value = 0;
    const char *begin = text.data(), *end = text.data() + text.size();
    if (begin != end && *begin == '+') ++begin;
    const auto result = std::from_chars(begin, end, value);
    if (text.empty() || result.ec != std::errc() || result.ptr != end)
        throw std::invalid_argument(option + ": '" + text + "' is not a number");
    return value;
}

std::vector<double> parseList(const std::string &text, const std::string &option, size_t minCount,
                              size_t maxCount, char separator) {
    std::vector<double> values;
    size_t start = 0;
    while (true) {
        const size_t comma = text.find(separator, start);
        values.push_back(parseNumber(text.substr(start, comma - start), option));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (values.size() < minCount || values.size() > maxCount) {
        const std::string expected =
            minCount == maxCount ? std::to_string(minCount)
                                 : std::to_string(minCount) + " or " + std::to_string(maxCount);
        throw std::invalid_argument(option + ": expected " + expected +
                                    std::string(separator == ',' ? " comma" : " '") +
                                    (separator == ',' ? "" : std::string(1, separator) + "'") +
                                    "-separated numbers, got '" + text + "'");
    }
    return values;
}

}  // namespace demo
