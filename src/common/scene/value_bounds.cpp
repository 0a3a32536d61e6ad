#include "common/scene/value_bounds.h"

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace fastrt {

namespace {

// Shortest "%g" text that reads back as `value` (as a double, or as a float when `as_float`);
// integers below 1e15 are written out in full.
std::string shortest_text(double value, bool as_float) {
    char buffer[32];
    if (value == std::floor(value) && std::fabs(value) < 1e15) {  // integers in full: 5000
        std::snprintf(buffer, sizeof buffer, "%.0f", value);
        return buffer;
    }
    for (int precision = 1; precision <= 17; ++precision) {
        std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
        const double back = as_float ? static_cast<double>(std::strtof(buffer, nullptr))
                                     : std::strtod(buffer, nullptr);
        if (back == value) break;
    }
    return buffer;
}

}  // namespace

std::string format_number(double value) {
    return shortest_text(value, false);
}

std::string format_float(float value) {
    return shortest_text(value, true);
}

bool Bounds::contains(double v) const {
    const bool above = lo_open ? v > lo : v >= lo;
    const bool below = hi_open ? v < hi : v <= hi;
    return above && below;
}

double Bounds::clamp(double v) const {
    if (contains(v)) return v;
    const bool low = lo_open ? !(v > lo) : !(v >= lo);
    const double end = low ? lo : hi;
    if (!(low ? lo_open : hi_open)) return end;
    const float inside = std::nextafter(static_cast<float>(end), low ? FLT_MAX : -FLT_MAX);
    return static_cast<double>(inside);
}

std::string Bounds::describe() const {
    if (std::isinf(hi)) return (lo_open ? "> " : ">= ") + format_number(lo);
    if (std::isinf(lo)) return (hi_open ? "< " : "<= ") + format_number(hi);
    return std::string("in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " +
           format_number(hi) + (hi_open ? ")" : "]");
}

std::string bounds_violation(const Bounds& bounds, std::string_view got) {
    return "must be " + bounds.describe() + ", got " + std::string(got);
}

}  // namespace fastrt
