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

namespace fastrt {

class FieldDump {
  public:
    void field(const char* name, bool x) { line(name, x ? "true" : "false"); }
    void field(const char* name, int x) { line(name, std::to_string(x)); }
    void field(const char* name, std::uint32_t x) { line(name, std::to_string(x)); }
    void field(const char* name, std::uint64_t x) { line(name, std::to_string(x)); }
    void field(const char* name, float x) { line(name, bits(x)); }
    void field(const char* name, const Vec3& x) {
        line(name, bits(x.x) + " " + bits(x.y) + " " + bits(x.z));
    }
    void field(const char* name, const UVec3& x) {
        line(name, std::to_string(x.x) + " " + std::to_string(x.y) + " " + std::to_string(x.z));
    }
    void field(const char* name, const std::string& x) { line(name, "\"" + x + "\""); }
    template <class T>
    void field(const char* name, const T& x) {
        const std::size_t outer = path_.size();
        path_ += std::string(name) + ".";
        visit_fields(x, *this);
        path_.resize(outer);
    }
    template <class Enum>
    void enumeration(const char* name, Enum x, Enum) {
        line(name, std::to_string(static_cast<int>(x)));
    }
    void material(std::uint32_t x) { field("material", x); }
    template <class T>
    void setting(const T& x, const SettingField<T>& f) {
        field(f.key, x);
    }
    template <class T, class Check = AnyItems>
    void list(const char* name, const std::vector<T>& items, const char*, const Check& = Check()) {
        line(std::string(name) + ".size", std::to_string(items.size()));
        for (std::size_t i = 0; i < items.size(); ++i) {
            field((std::string(name) + "[" + std::to_string(i) + "]").c_str(), items[i]);
        }
    }
    template <class Message>
    void require(bool, Message&&) {}
    void pixels(const std::vector<Vec3>& pixels, const std::vector<std::uint8_t>& refined) {
        list("pixels", pixels, nullptr);
        line("refined.size", std::to_string(refined.size()));
        for (std::size_t i = 0; i < refined.size(); ++i) {
            line("refined[" + std::to_string(i) + "]", std::to_string(refined[i]));
        }
    }

    const std::vector<std::string>& lines() const { return lines_; }

  private:
    static std::string bits(float f) {
        std::uint32_t b;
        std::memcpy(&b, &f, sizeof b);
        char text[11];
        std::snprintf(text, sizeof text, "0x%08x", b);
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
    visit_fields(x, dump);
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

}  // namespace fastrt
