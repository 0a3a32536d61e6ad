// The visitors that turn the field lists of wire_fields.h into bytes and back: FieldWriter
// appends a value, FieldReader reads one with every check its list names, and wire_shape gives
// the fewest bytes a value can take, which bounds the element counts the reader accepts.
#pragma once

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/codec/byte_stream.h"
#include "common/codec/wire_fields.h"

namespace fastrt {

// How a value looks on the wire: its smallest encoding and whether every value takes that much.
struct WireShape {
    std::size_t min_bytes = 0;
    bool fixed = true;  // no strings, lists or pixels inside
};

class FieldSizer {
  public:
    void field(const char*, bool) { add(1); }
    void field(const char*, int) { add(4); }
    void field(const char*, std::uint32_t) { add(4); }
    void field(const char*, std::uint64_t) { add(8); }
    void field(const char*, float) { add(4); }
    void field(const char*, const Vec3&) { add(12); }
    void field(const char*, const UVec3&) { add(12); }
    void field(const char*, const std::string&) { add_variable(4); }
    template <class T>
    void field(const char*, const T& x) {
        visit_fields(x, *this);
    }
    template <class Enum>
    void enumeration(const char*, Enum, Enum) {
        add(1);
    }
    void material(std::uint32_t) { add(4); }
    template <class T>
    void setting(const T& x, const SettingField<T>&) {
        field(nullptr, x);
    }
    template <class T, class Check = AnyItems>
    void list(const char*, const std::vector<T>&, const char*, const Check& = Check()) {
        add_variable(4);
    }
    template <class Message>
    void require(bool, Message&&) {}
    void pixels(const std::vector<Vec3>&, const std::vector<std::uint8_t>&) { add_variable(8); }

    WireShape shape() const { return shape_; }

  private:
    void add(std::size_t n) { shape_.min_bytes += n; }
    void add_variable(std::size_t n) {
        shape_.min_bytes += n;
        shape_.fixed = false;
    }

    WireShape shape_;
};

template <class T>
const WireShape& wire_shape() {
    static const WireShape shape = [] {
        FieldSizer sizer;
        sizer.field(nullptr, T{});
        return sizer.shape();
    }();
    return shape;
}

// Whether T is a struct with a list in wire_fields.h (rather than a Vec3 or a number).
template <class T, class = void>
struct HasFieldList : std::false_type {};
template <class T>
struct HasFieldList<
    T, std::void_t<decltype(visit_fields(std::declval<T&>(), std::declval<FieldSizer&>()))>>
    : std::true_type {};

class FieldWriter {
  public:
    explicit FieldWriter(ByteWriter& out) : out_(out) {}

    void field(const char*, bool x) { out_.boolean(x); }
    void field(const char*, int x) { out_.i32(x); }
    void field(const char*, std::uint32_t x) { out_.u32(x); }
    void field(const char*, std::uint64_t x) { out_.u64(x); }
    void field(const char*, float x) { out_.f32(x); }
    void field(const char*, const Vec3& x) { out_.vec3(x); }
    void field(const char*, const UVec3& x) { out_.uvec3(x); }
    void field(const char*, const std::string& x) { out_.string(x); }
    template <class T>
    void field(const char*, const T& x) {
        visit_fields(x, *this);
    }
    template <class Enum>
    void enumeration(const char*, Enum x, Enum) {
        out_.u8(static_cast<std::uint8_t>(x));
    }
    void material(std::uint32_t x) { out_.u32(x); }
    template <class T>
    void setting(const T& x, const SettingField<T>&) {
        field(nullptr, x);
    }
    template <class T, class Check = AnyItems>
    void list(const char*, const std::vector<T>& items, const char* count_name,
              const Check& = Check()) {
        out_.count(items.size(), count_name);
        for (const T& x : items) field(nullptr, x);
    }
    template <class Message>
    void require(bool, Message&&) {}
    // The caller has checked that the mask has a byte per pixel.
    void pixels(const std::vector<Vec3>& pixels, const std::vector<std::uint8_t>& refined) {
        out_.u64(pixels.size());
        for (const Vec3& p : pixels) out_.vec3(p);
        out_.raw(refined.data(), refined.size());
    }

  private:
    ByteWriter& out_;
};

// Has no pixels(): a checkpoint record is read in two steps, its size checked between them
// (checkpoint.cpp).
class FieldReader {
  public:
    explicit FieldReader(ByteReader& in) : in_(in) {}

    // Material indices are checked against these: the materials of the scene being decoded,
    // which its list reads before anything that indexes them.
    const std::vector<Material>* materials = nullptr;

    void field(const char*, bool& x) { x = in_.boolean(); }
    void field(const char*, int& x) { x = in_.i32(); }
    void field(const char*, std::uint32_t& x) { x = in_.u32(); }
    void field(const char*, std::uint64_t& x) { x = in_.u64(); }
    void field(const char*, float& x) { x = in_.f32(); }
    void field(const char*, Vec3& x) { x = in_.vec3(); }
    void field(const char*, UVec3& x) { x = in_.uvec3(); }
    void field(const char*, std::string& x) { x = in_.string(); }
    template <class T>
    void field(const char*, T& x) {
        visit_fields(x, *this);
    }

    template <class Enum>
    void enumeration(const char* name, Enum& x, Enum last) {
        const std::uint8_t v = in_.u8();
        if (v > static_cast<std::uint8_t>(last)) {
            in_.fail(std::string("invalid ") + name + " " + std::to_string(v));
        }
        x = static_cast<Enum>(v);
    }

    void material(std::uint32_t& m) {
        m = in_.u32();
        const std::size_t count = materials ? materials->size() : 0;
        if (m >= count) {
            in_.fail("material index " + std::to_string(m) + " out of range (" +
                     std::to_string(count) + " materials)");
        }
    }

    template <class T>
    void setting(T& x, const SettingField<T>& f) {
        field(f.key, x);
        if (!f.accepts(static_cast<double>(x))) {
            std::ostringstream text;
            text << "setting " << f.key << " " << +x << " is not " << f.range_text();
            in_.fail(text.str());
        }
    }

    template <class T, class Check = AnyItems>
    void list(const char* name, std::vector<T>& items, const char*, const Check& check = Check()) {
        constexpr bool kStructs = HasFieldList<T>::value;
        if constexpr (kStructs) {
            part_ = name;
            in_.set_context(part_);
        }
        const WireShape& shape = wire_shape<T>();
        const std::size_t n = in_.count(shape.min_bytes);
        const std::string count_error = check.count_error(n);
        if (!count_error.empty()) in_.fail(count_error);
        items.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            // Items that vary in size are named one by one ("meshes[2]"); for the others the
            // count check has already found their bytes.
            if (kStructs && !shape.fixed) {
                in_.set_context(part_ + "[" + std::to_string(i) + "]");
            }
            field(name, items[i]);
            if (!check.accepts(items[i])) in_.fail(check.item_error());
        }
    }

    template <class Message>
    void require(bool ok, Message&& message) {
        if (!ok) in_.fail(message());
    }

  protected:
    ByteReader& in() { return in_; }

  private:
    ByteReader& in_;
    std::string part_;  // the list of structs being read, for error contexts
};

}  // namespace fastrt
