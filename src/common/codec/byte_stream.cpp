#include "common/codec/byte_stream.h"

#include <cstring>
#include <limits>

namespace fastrt {

// ---- ByteWriter ----

// Little-endian bytes made first and appended at once: a 1M-sphere scene is 12M of these
// (its fingerprint and its broadcast), and a push_back per byte was most of their cost.
void ByteWriter::u32(std::uint32_t v) {
    std::uint8_t b[4];
    for (int i = 0; i < 4; ++i) b[i] = static_cast<std::uint8_t>(v >> (8 * i));
    bytes_.insert(bytes_.end(), b, b + 4);
}

void ByteWriter::u64(std::uint64_t v) {
    std::uint8_t b[8];
    for (int i = 0; i < 8; ++i) b[i] = static_cast<std::uint8_t>(v >> (8 * i));
    bytes_.insert(bytes_.end(), b, b + 8);
}

void ByteWriter::f32(float v) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, sizeof bits);  // the IEEE bits, never a printed decimal
    u32(bits);
}

void ByteWriter::f64(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    u64(bits);
}

void ByteWriter::vec3(Vec3 v) {
    f32(v.x);
    f32(v.y);
    f32(v.z);
}

void ByteWriter::dvec3(DVec3 v) {
    f64(v.x);
    f64(v.y);
    f64(v.z);
}

void ByteWriter::uvec3(UVec3 v) {
    u32(v.x);
    u32(v.y);
    u32(v.z);
}

void ByteWriter::string(std::string_view s) {
    count(s.size(), "string length");
    raw(s.data(), s.size());
}

void ByteWriter::count(std::size_t n, const char* what) {
    if (n > std::numeric_limits<std::uint32_t>::max()) {
        throw SceneCodecError(std::string("scene codec: ") + what + " " + std::to_string(n) +
                              " does not fit the format's 32-bit count");
    }
    u32(static_cast<std::uint32_t>(n));
}

void ByteWriter::raw(const void* data, std::size_t size) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    bytes_.insert(bytes_.end(), p, p + size);
}

// ---- ByteReader ----

void ByteReader::fail(const std::string& what) const {
    std::string msg = "scene data: " + what + " at byte " + std::to_string(offset_) + " of " +
                      std::to_string(size_);
    if (!context_.empty()) msg += " (in " + context_ + ")";
    throw SceneCodecError(msg);
}

const std::uint8_t* ByteReader::take(std::size_t n) {
    if (n > remaining()) {
        fail("truncated: need " + std::to_string(n) + " bytes, " + std::to_string(remaining()) +
             " left");
    }
    const std::uint8_t* p = data_ + offset_;
    offset_ += n;
    return p;
}

std::uint8_t ByteReader::u8() {
    return *take(1);
}

std::uint32_t ByteReader::u32() {
    const std::uint8_t* p = take(4);
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | p[i];
    return v;
}

std::uint64_t ByteReader::u64() {
    const std::uint8_t* p = take(8);
    std::uint64_t v = 0;
    for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
    return v;
}

float ByteReader::f32() {
    const std::uint32_t bits = u32();
    float v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
}

double ByteReader::f64() {
    const std::uint64_t bits = u64();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
}

Vec3 ByteReader::vec3() {
    const float x = f32();
    const float y = f32();
    const float z = f32();
    return Vec3(x, y, z);
}

DVec3 ByteReader::dvec3() {
    const double x = f64();
    const double y = f64();
    const double z = f64();
    return DVec3(x, y, z);
}

UVec3 ByteReader::uvec3() {
    const std::uint32_t x = u32();
    const std::uint32_t y = u32();
    const std::uint32_t z = u32();
    return UVec3(x, y, z);
}

bool ByteReader::boolean() {
    const std::uint8_t b = u8();
    if (b > 1) {
        --offset_;
        fail("invalid boolean byte " + std::to_string(b));
    }
    return b == 1;
}

std::string ByteReader::string() {
    const std::size_t n = count(1);
    const std::uint8_t* p = take(n);
    return std::string(reinterpret_cast<const char*>(p), n);
}

std::size_t ByteReader::count(std::size_t min_element_bytes) {
    const std::size_t n = u32();
    const std::size_t left = remaining();
    if (n > left / min_element_bytes) {
        offset_ -= 4;  // report the place of the count itself
        fail("count " + std::to_string(n) + " is larger than the " + std::to_string(left) +
             " remaining bytes can hold");
    }
    return n;
}

const std::uint8_t* ByteReader::raw(std::size_t n) {
    return take(n);
}

}  // namespace fastrt
