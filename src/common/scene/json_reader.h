// Reading JSON input with errors that name their place. `parse_json_document` turns text into
// a DOM (rejecting duplicate keys and deep nesting, with "source:line:col:" for syntax errors),
// and `JsonCursor` walks it, carrying the JSON path ("objects[3].radius") so that every type,
// range or key error is one line: "source: path: message". Errors are thrown as SceneError.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/base/math.h"
#include "common/scene/text_place.h"
#include "common/scene/value_bounds.h"

namespace fastrt {

// Object keys keep the order of the file, so that anything built from them is deterministic.
using Json = nlohmann::ordered_json;

// Containers may nest at most this deep (the root object is level 1).
inline constexpr int kMaxJsonDepth = 64;

// Parses `text` as one JSON document. Throws SceneError:
//   "<source>:<line>:<col>: <what>"            for syntax errors, nesting deeper than
//                                               kMaxJsonDepth and a NUL byte anywhere ("NUL
//                                               byte in the file"; line and column are
//                                               1-based; the column counts bytes);
//   "<source>: <path>: duplicate key \"k\""    for a key repeated in one object;
//   "<source>: <path>: must be finite"         for a number too large for a double (1e999).
Json parse_json_document(std::string_view text, const std::string& source);

// format_number, format_float and Bounds are in value_bounds.h.
std::string format_vec3(Vec3 v);   // "[1, 0, 0.5]"
std::string format_vec3(DVec3 v);  // the same, each number read back as the same double

// Longer names get no suggestion (a plausible typo of a long name is rare, and the search must
// cost little whatever an input holds).
inline constexpr std::size_t kMaxSuggestedNameChars = 64;
// The most valid names an "expected one of" list shows.
inline constexpr std::size_t kMaxListedNames = 16;

// The candidate nearest to `word` by edit distance (case-insensitive, a transposition counts
// as one edit), or nothing when none is close enough to be a plausible typo. Costs
// O(candidates x |word|): only candidates whose length is within the allowed distance are
// compared, each over the band of cells that can stay within it.
std::optional<std::string> nearest_name(std::string_view word,
                                        const std::vector<std::string>& candidates);

// "unknown <what> \"name\"; did you mean \"x\"?", or with the list of valid names when none is
// near. Used for types, modes and material names.
std::string unknown_name_message(std::string_view what, std::string_view name,
                                 const std::vector<std::string>& candidates);

// A position in a parsed document: the node, the file it came from and its JSON path. Cheap to
// copy; the document and the source name must outlive it. Keys in the path, the source name
// and every name a message quotes are escaped (message_text.h): a message is one printable line.
class JsonCursor {
  public:
    JsonCursor(const Json& node, const std::string& source) : node_(&node), source_(&source) {}

    const Json& json() const { return *node_; }
    const std::string& path() const { return path_; }
    const std::string& source() const { return *source_; }

    // Throws SceneError "<source>: <path>: <message>" ("<source>: <message>" at the root).
    [[noreturn]] void fail(const std::string& message) const;
    // "expected <what>, got <type>".
    [[noreturn]] void fail_type(std::string_view what) const;

    bool is_number() const { return node_->is_number(); }
    bool is_array() const { return node_->is_array(); }

    // ---- containers ----
    void expect_object() const;
    void expect_array() const;
    // The elements of an array, and the members of an object in file order.
    std::vector<JsonCursor> elements() const;
    std::vector<std::pair<std::string, JsonCursor>> members() const;
    // A member of an object, if present.
    std::optional<JsonCursor> find(std::string_view key) const;
    // A member of an object; "missing required field \"key\"" when absent.
    JsonCursor require(std::string_view key) const;
    // Fails on the first key not in `allowed`, suggesting the nearest allowed key.
    void check_keys(const std::vector<std::string>& allowed) const;

    // ---- values ----
    double number(const Bounds& bounds = Bounds::any()) const;  // finite and within bounds
    std::int64_t integer(const Bounds& bounds) const;           // integral; bounds must fit int64
    std::uint64_t unsigned_integer() const;                     // any integer in [0, 2^64)
    bool boolean() const;
    std::string string() const;
    // [x, y, z]; each component within `bounds`.
    Vec3 vec3(const Bounds& bounds = Bounds::any()) const;
    // The same in double precision, for positions.
    DVec3 dvec3(const Bounds& bounds = Bounds::any()) const;

  private:
    JsonCursor child(const Json& node, std::string path) const;

    const Json* node_;
    const std::string* source_;
    std::string path_;
};

}  // namespace fastrt
