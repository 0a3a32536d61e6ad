// The range vocabulary both scene readers share: an allowed interval for a number, and the one
// shape of message a value outside it gets ("must be in [0, 64], got 100", "must be >= 0, got
// -1"). Each reader puts its own place in front (a JSON path, a Tachyon keyword).
#pragma once

#include <limits>
#include <string>
#include <string_view>

namespace fastrt {

// Shortest "%g" form that reads back as the same double (1, -0.5, 0.1, 1.5e+30, inf), except
// that integers below 1e15 are written in full (5000, not 5e+03).
std::string format_number(double value);
// The same for a float: the shortest text that reads back as the same float (0.1, not
// 0.10000000149011612).
std::string format_float(float value);

// An allowed interval for a number, and its description for error messages.
struct Bounds {
    static constexpr double kInf = std::numeric_limits<double>::infinity();

    double lo = -kInf;
    double hi = kInf;
    bool lo_open = false;
    bool hi_open = false;

    static Bounds any() { return {}; }
    static Bounds greater_than(double min) { return {min, kInf, true, false}; }
    static Bounds at_least(double min) { return {min, kInf, false, false}; }
    static Bounds closed(double min, double max) { return {min, max, false, false}; }
    static Bounds open(double min, double max) { return {min, max, true, true}; }

    bool contains(double v) const;
    // The nearest value inside (for an open end, the nearest float inside it).
    double clamp(double v) const;
    std::string describe() const;  // "> 0", ">= 0", "in [0, 1]", "in (0, 180)"
};

// "must be <bounds>, got <got>": `got` is the offending value as the reader writes it.
std::string bounds_violation(const Bounds& bounds, std::string_view got);

}  // namespace fastrt
