// Little-endian byte streams, shared by the scene codec and the checkpoint file. The reader is
// checked: every read past the end throws SceneCodecError, so a corrupt message never crashes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/base/math.h"

namespace fastrt {

class SceneCodecError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Appends little-endian values to a byte vector.
class ByteWriter {
  public:
    void u8(std::uint8_t v) { bytes_.push_back(v); }
    void u32(std::uint32_t v);
    void u64(std::uint64_t v);
    void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
    void f32(float v);
    void f64(double v);
    void vec3(Vec3 v);
    void dvec3(DVec3 v);
    void uvec3(UVec3 v);
    void boolean(bool v) { u8(v ? 1 : 0); }
    // u32 length, then the bytes; throws SceneCodecError past 4 GiB.
    void string(std::string_view s);
    // A u32 element count; throws SceneCodecError when `n` does not fit.
    void count(std::size_t n, const char* what);
    void raw(const void* data, std::size_t size);
    void reserve(std::size_t n) { bytes_.reserve(n); }

    std::size_t size() const { return bytes_.size(); }
    const std::vector<std::uint8_t>& bytes() const { return bytes_; }
    std::vector<std::uint8_t> take() { return std::move(bytes_); }

  private:
    std::vector<std::uint8_t> bytes_;
};

// Reads little-endian values from a byte range it does not own. Every read past the end throws
// SceneCodecError naming the offset and the current context (set by the caller, e.g. "lights").
class ByteReader {
  public:
    ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

    std::uint8_t u8();
    std::uint32_t u32();
    std::uint64_t u64();
    std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
    float f32();
    double f64();
    Vec3 vec3();
    DVec3 dvec3();
    UVec3 uvec3();
    bool boolean();  // throws unless the byte is 0 or 1
    std::string string();
    // A u32 element count, checked against the bytes left: each element takes at least
    // `min_element_bytes` (> 0), so a larger count cannot be genuine.
    std::size_t count(std::size_t min_element_bytes);
    // A pointer to the next `n` bytes, which it skips.
    const std::uint8_t* raw(std::size_t n);

    std::size_t offset() const { return offset_; }
    std::size_t remaining() const { return size_ - offset_; }
    void set_context(std::string context) { context_ = std::move(context); }
    [[noreturn]] void fail(const std::string& what) const;

  private:
    const std::uint8_t* take(std::size_t n);

    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t offset_ = 0;
    std::string context_;
};

}  // namespace fastrt
