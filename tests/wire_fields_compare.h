// The tests' bit-exact comparator for the structs that cross the wire or the disk: it walks the
// same field lists as the codec (src/common/codec/wire_fields.h), so a field added there is
// compared here too. Each value becomes one "path = exact value" line, floats as their bits so
// that -0.0, denormals and NaN payloads must survive.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "common/codec/wire_fields.h"

namespace fastrt::wire {

class FieldDump {
  public:
    template <class... Parts>
    void operator()(const Parts&... parts) {
        (take(parts), ...);
    }

    void value(const std::string& name, bool x) { line(name, x ? "true" : "false"); }
    void value(const std::string& name, int x) { line(name, std::to_string(x)); }
    void value(const std::string& name, std::uint32_t x) { line(name, std::to_string(x)); }
    void value(const std::string& name, std::uint64_t x) { line(name, std::to_string(x)); }
    void value(const std::string& name, std::uint8_t x) { line(name, std::to_string(x)); }
    void value(const std::string& name, float x) { line(name, bits(x)); }
    void value(const std::string& name, const Vec3& x) {
        line(name, bits(x.x) + " " + bits(x.y) + " " + bits(x.z));
    }
    void value(const std::string& name, double x) { line(name, bits(x)); }
    void value(const std::string& name, const DVec3& x) {
        line(name, bits(x.x) + " " + bits(x.y) + " " + bits(x.z));
    }
    void value(const std::string& name, const UVec3& x) {
        line(name, std::to_string(x.x) + " " + std::to_string(x.y) + " " + std::to_string(x.z));
    }
    void value(const std::string& name, const std::string& x) { line(name, "\"" + x + "\""); }
    template <class T>
    void value(const std::string& name, const T& x) {
        const std::size_t outer = path_.size();
        path_ += name.empty() ? name : name + ".";
        visit_fields(x, *this);
        path_.resize(outer);
    }

    const std::vector<std::string>& lines() const { return lines_; }

  private:
    template <class T>
    void take(const Field<T>& f) {
        value(f.name, f.value);
    }
    template <class T>
    void take(const SettingPart<T>& s) {
        value(s.field.key, s.value);
    }
    template <class Enum>
    void take(const EnumField<Enum>& f) {
        line(f.name, std::to_string(static_cast<int>(f.value)));
    }
    template <class Index>
    void take(const MaterialField<Index>& m) {
        value("material", m.value);
    }
    template <class Items, class Check>
    void take(const ListField<Items, Check>& l) {
        items(l.name, l.items);
    }
    template <class Error>
    void take(const Requirement<Error>&) {}
    template <class Pixels, class Mask>
    void take(const PixelsField<Pixels, Mask>& p) {
        items("pixels", p.pixels);
        items("refined", p.refined);
    }

    template <class Items>
    void items(const std::string& name, const Items& values) {
        line(name + ".size", std::to_string(values.size()));
        for (std::size_t i = 0; i < values.size(); ++i) {
            value(name + "[" + std::to_string(i) + "]", values[i]);
        }
    }
    static std::string bits(float f) {
        std::uint32_t b;
        std::memcpy(&b, &f, sizeof b);
        char text[11];
        std::snprintf(text, sizeof text, "0x%08x", b);
        return text;
    }
    static std::string bits(double d) {
        std::uint64_t b;
        std::memcpy(&b, &d, sizeof b);
        char text[19];
        std::snprintf(text, sizeof text, "0x%016llx", static_cast<unsigned long long>(b));
        return text;
    }
    void line(const std::string& name, const std::string& value) {
        lines_.push_back(path_ + name + " = " + value);
    }

    std::string path_;
    std::vector<std::string> lines_;
};

template <class T>
std::vector<std::string> dump_fields(const T& x) {
    FieldDump dump;
    dump.value("", x);
    return dump.lines();
}

// Every field of `a` and `b` the same, bit for bit; reports the first few that differ.
template <class T>
void expect_same_fields(const T& a, const T& b) {
    const std::vector<std::string> x = dump_fields(a);
    const std::vector<std::string> y = dump_fields(b);
    int reported = 0;
    for (std::size_t i = 0; i < x.size() && i < y.size() && reported < 10; ++i) {
        if (x[i] != y[i]) {
            ADD_FAILURE() << x[i] << "\n  vs " << y[i];
            ++reported;
        }
    }
    EXPECT_EQ(x.size(), y.size()) << "field count";
}

}  // namespace fastrt::wire
