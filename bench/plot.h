// plot.h: error against time, log-log, one curve per method, one panel per scene (Cairo).
#pragma once

#include <string>
#include <vector>

namespace bench {

struct Curve {
    std::string method;
    std::vector<std::pair<double, double>> points;  // (ms, relative RMSE)
};

struct Marker {
    std::string method;
    double ms;  // a peer without a comparable error (or a whole process): a vertical line
};

struct Panel {
    std::string title;
    std::vector<Curve> curves;
    std::vector<Marker> markers;
};

// Writes a PNG; throws std::runtime_error when Cairo cannot.
void writeErrorTimePlot(const std::vector<Panel> &panels, const std::string &path);

}  // namespace bench
