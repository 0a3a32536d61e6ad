// The visitors that turn the field lists of wire_fields.h into bytes and back: Writer appends a
// value, Reader reads one with every check its list names, and shape<T>() gives the fewest bytes
// a T can take, which bounds the element counts the reader accepts before it allocates.
#pragma once

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/base/hash.h"
#include "common/base/stop_request.h"
#include "common/codec/byte_stream.h"
#include "common/codec/wire_fields.h"

namespace fastrt::wire {

// List items (vertices, triangles, objects) encoded or decoded between polls for a stop
// request; a power of two, minus one.
inline constexpr std::size_t kItemsPerStopPoll = 4095;

// How a value looks on the wire: its smallest encoding and whether every value takes that much.
struct WireShape {
    std::size_t min_bytes = 0;
    bool fixed = true;  // no strings, lists or pixels inside
};

class Sizer {
  public:
    template <class... Parts>
    void operator()(const Parts&... parts) {
        (take(parts), ...);
    }

    void value(bool) { add(1); }
    void value(std::uint8_t) { add(1); }
    void value(int) { add(4); }
    void value(std::uint32_t) { add(4); }
    void value(std::uint64_t) { add(8); }
    void value(float) { add(4); }
    void value(double) { add(8); }
    void value(const Vec3&) { add(12); }
    void value(const DVec3&) { add(24); }
    void value(const UVec3&) { add(12); }
    void value(const std::string&) { add_variable(4); }
    template <class T>
    void value(const T& x) {
        visit_fields(x, *this);
    }

    WireShape shape() const { return shape_; }

  private:
    template <class Enum>
    void take(const EnumField<Enum>&) {
        add(1);
    }
    template <class Index>
    void take(const MaterialField<Index>&) {
        add(4);
    }
    template <class Items, class Check>
    void take(const ListField<Items, Check>&) {
        add_variable(4);
    }
    template <class Error>
    void take(const Requirement<Error>&) {}
    template <class Pixels, class Mask>
    void take(const PixelsField<Pixels, Mask>&) {
        add_variable(8);
    }
    template <class Part>  // a Field or a SettingPart
    void take(const Part& part) {
        value(part.value);
    }

    void add(std::size_t n) { shape_.min_bytes += n; }
    void add_variable(std::size_t n) {
        shape_.min_bytes += n;
        shape_.fixed = false;
    }

    WireShape shape_;
};

template <class T>
const WireShape& shape() {
    static const WireShape the_shape = [] {
        Sizer sizer;
        sizer.value(T{});
        return sizer.shape();
    }();
    return the_shape;
}

// The shape of a field list as text: every part's name and wire type in order, nested structs
// and list items included. Its hash is the encoding's schema id (schema_id<T>()): bytes written
// by a build whose lists differ are refused although no version number was bumped, so a new
// field or setting needs nothing here.
class SchemaText {
  public:
    template <class... Parts>
    void operator()(const Parts&... parts) {
        (take(parts), ...);
    }

    void value(bool) { add("b"); }
    void value(std::uint8_t) { add("u8"); }
    void value(int) { add("i32"); }
    void value(std::uint32_t) { add("u32"); }
    void value(std::uint64_t) { add("u64"); }
    void value(float) { add("f32"); }
    void value(double) { add("f64"); }
    void value(const Vec3&) { add("vec3"); }
    void value(const DVec3&) { add("dvec3"); }
    void value(const UVec3&) { add("uvec3"); }
    void value(const std::string&) { add("str"); }
    template <class T>
    void value(const T& x) {
        add("{");
        visit_fields(x, *this);
        add("}");
    }

    const std::string& text() const { return text_; }

  private:
    template <class T>
    void take(const Field<T>& f) {
        add(f.name);
        value(f.value);
    }
    template <class T>
    void take(const SettingPart<T>& s) {
        add(s.field.key);
        value(s.value);
    }
    template <class Enum>
    void take(const EnumField<Enum>& e) {
        add(e.name);
        add("enum<=" + std::to_string(static_cast<int>(e.last)));
    }
    template <class Index>
    void take(const MaterialField<Index>&) {
        add("material");
    }
    template <class Items, class Check>
    void take(const ListField<Items, Check>& l) {
        add(l.name);
        add("list");
        value(typename std::remove_const_t<Items>::value_type{});
    }
    template <class Error>
    void take(const Requirement<Error>&) {}
    template <class Pixels, class Mask>
    void take(const PixelsField<Pixels, Mask>&) {
        add("pixels");
    }

    void add(const std::string& word) {
        text_ += word;
        text_ += ' ';
    }

    std::string text_;
};

template <class T>
std::string schema_text() {
    SchemaText schema;
    schema.value(T{});
    return schema.text();
}

template <class T>
std::uint64_t schema_id() {
    static const std::uint64_t id = [] {
        const std::string text = schema_text<T>();
        return hash_bytes(text.data(), text.size(), 0x5343484d41303031ull);  // "SCHMA001"
    }();
    return id;
}

// Whether T is a struct with a list in wire_fields.h (rather than a Vec3 or a number).
template <class T, class = void>
struct HasFieldList : std::false_type {};
template <class T>
struct HasFieldList<T,
                    std::void_t<decltype(visit_fields(std::declval<T&>(), std::declval<Sizer&>()))>>
    : std::true_type {};

class Writer {
  public:
    explicit Writer(ByteWriter& out) : out_(out) {}

    template <class... Parts>
    void operator()(const Parts&... parts) {
        (take(parts), ...);
    }

    void value(bool x) { out_.boolean(x); }
    void value(std::uint8_t x) { out_.u8(x); }
    void value(int x) { out_.i32(x); }
    void value(std::uint32_t x) { out_.u32(x); }
    void value(std::uint64_t x) { out_.u64(x); }
    void value(float x) { out_.f32(x); }
    void value(double x) { out_.f64(x); }
    void value(const Vec3& x) { out_.vec3(x); }
    void value(const DVec3& x) { out_.dvec3(x); }
    void value(const UVec3& x) { out_.uvec3(x); }
    void value(const std::string& x) { out_.string(x); }
    template <class T>
    void value(const T& x) {
        visit_fields(x, *this);
    }

  private:
    template <class Enum>
    void take(const EnumField<Enum>& f) {
        out_.u8(static_cast<std::uint8_t>(f.value));
    }
    template <class Index>
    void take(const MaterialField<Index>& m) {
        out_.u32(m.value);
    }
    template <class Items, class Check>
    void take(const ListField<Items, Check>& l) {
        out_.count(l.items.size(), l.count_name);
        // A scene of millions of vertices takes a while to encode: poll for a stop request.
        std::size_t i = 0;
        for (const auto& x : l.items) {
            if ((++i & kItemsPerStopPoll) == 0) throw_if_stop_requested();
            value(x);
        }
    }
    template <class Error>
    void take(const Requirement<Error>&) {}
    // The caller has checked that the mask has a byte per pixel.
    template <class Pixels, class Mask>
    void take(const PixelsField<Pixels, Mask>& p) {
        out_.u64(p.pixels.size());
        for (const Vec3& x : p.pixels) out_.vec3(x);
        out_.raw(p.refined.data(), p.refined.size());
    }
    template <class Part>  // a Field or a SettingPart: the value, unchecked
    void take(const Part& part) {
        value(part.value);
    }

    ByteWriter& out_;
};

class Reader {
  public:
    // Material indices are checked against `materials`: those of the scene being decoded, which
    // its list reads before anything that indexes them.
    explicit Reader(ByteReader& in, const std::vector<Material>* materials = nullptr)
        : in_(in), materials_(materials) {}

    template <class... Parts>
    void operator()(const Parts&... parts) {
        (take(parts), ...);
    }

    void value(bool& x) { x = in_.boolean(); }
    void value(std::uint8_t& x) { x = in_.u8(); }
    void value(int& x) { x = in_.i32(); }
    void value(std::uint32_t& x) { x = in_.u32(); }
    void value(std::uint64_t& x) { x = in_.u64(); }
    void value(float& x) { x = in_.f32(); }
    void value(double& x) { x = in_.f64(); }
    void value(Vec3& x) { x = in_.vec3(); }
    void value(DVec3& x) { x = in_.dvec3(); }
    void value(UVec3& x) { x = in_.uvec3(); }
    void value(std::string& x) { x = in_.string(); }
    template <class T>
    void value(T& x) {
        visit_fields(x, *this);
    }

    // A tile's pixels are only counted: the checkpoint checks the count against the tile and
    // the file before it reads them (checkpoint.cpp).
    std::uint64_t pixel_count() const { return pixel_count_; }

  private:
    template <class T>
    void take(const Field<T>& f) {
        value(f.value);
    }

    template <class T>
    void take(const SettingPart<T>& s) {
        value(s.value);
        if (!s.field.accepts(static_cast<double>(s.value))) {
            std::ostringstream text;
            text << "setting " << s.field.key << " " << +s.value << " is not "
                 << s.field.range_text();
            in_.fail(text.str());
        }
    }

    template <class Enum>
    void take(const EnumField<Enum>& f) {
        const std::uint8_t v = in_.u8();
        if (v > static_cast<std::uint8_t>(f.last)) {
            in_.fail(std::string("invalid ") + f.name + " " + std::to_string(v));
        }
        f.value = static_cast<Enum>(v);
    }

    template <class Index>
    void take(const MaterialField<Index>& m) {
        m.value = in_.u32();
        const std::size_t count = materials_ ? materials_->size() : 0;
        if (m.value >= count) {
            in_.fail("material index " + std::to_string(m.value) + " out of range (" +
                     std::to_string(count) + " materials)");
        }
    }

    template <class Items, class Check>
    void take(const ListField<Items, Check>& l) {
        using Item = typename Items::value_type;
        constexpr bool kStructs = HasFieldList<Item>::value;
        if constexpr (kStructs) {
            part_ = l.name;
            in_.set_context(part_);
        }
        const WireShape& item_shape = shape<Item>();
        const std::size_t n = in_.count(item_shape.min_bytes);
        const std::string count_error = l.check.count_error(n);
        if (!count_error.empty()) in_.fail(count_error);
        l.items.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            if ((i & kItemsPerStopPoll) == kItemsPerStopPoll) throw_if_stop_requested();
            // Items that vary in size are named one by one ("meshes[2]"); for the others the
            // count check has already found their bytes.
            if (kStructs && !item_shape.fixed) {
                in_.set_context(part_ + "[" + std::to_string(i) + "]");
            }
            value(l.items[i]);
            if (!l.check.accepts(l.items[i])) in_.fail(l.check.item_error());
        }
    }

    template <class Error>
    void take(const Requirement<Error>& r) {
        const std::string error = r.error();
        if (!error.empty()) in_.fail(error);
    }

    template <class Pixels, class Mask>
    void take(const PixelsField<Pixels, Mask>&) {
        pixel_count_ = in_.u64();
    }

    ByteReader& in_;
    const std::vector<Material>* materials_;
    std::string part_;  // the list of structs being read, for error contexts
    std::uint64_t pixel_count_ = 0;
};

}  // namespace fastrt::wire
