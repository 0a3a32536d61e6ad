#include "common/scene/json_reader.h"

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <unordered_set>

#include "common/base/message_text.h"
#include "common/base/stop_request.h"
#include "common/scene/scene_loader.h"

namespace fastrt {

namespace {

// Keys come from the file: escaped and cut here, so that every message showing a path is one
// printable line.
std::string join_key(const std::string& path, std::string_view key) {
    const std::string shown = printable(key);
    return path.empty() ? shown : path + "." + shown;
}

std::string join_index(const std::string& path, std::size_t index) {
    return path + "[" + std::to_string(index) + "]";
}

std::string place(const std::string& source, const std::string& path) {
    const std::string file = printable(source, kMaxQuotedPathChars);
    return path.empty() ? file + ": " : file + ": " + path + ": ";
}

// At most kMaxListedNames of them (a scene may define tens of thousands of materials), escaped:
// material names among the candidates come from the file.
std::string join_names(const std::vector<std::string>& names) {
    std::string out;
    const std::size_t shown = std::min(names.size(), kMaxListedNames);
    for (std::size_t i = 0; i < shown; ++i) out += (i == 0 ? "" : ", ") + printable(names[i]);
    if (shown < names.size()) out += " and " + std::to_string(names.size() - shown) + " more";
    return out;
}

// nlohmann's what() is "[json.exception.parse_error.101] parse error at line 1, column 5: <tail>";
// the place is reported separately, so keep only the tail. The tail quotes the bytes of the
// token being read ("; last read: '<token>'", then maybe "; expected <what>"), raw but for
// control bytes below 0x20: that token is escaped and cut, since it can be a whole string
// literal of the file.
std::string parse_error_tail(const std::string& what) {
    std::size_t start = what.find("parse error");
    if (start != std::string::npos) start = what.find(": ", start);
    if (start == std::string::npos) start = what.find("] ");
    const std::string tail = start == std::string::npos ? what : what.substr(start + 2);
    const std::string opening = "; last read: '";
    const std::size_t token_start = tail.find(opening);
    if (token_start == std::string::npos) return one_line(tail);
    const std::size_t first = token_start + opening.size();
    std::size_t last = tail.rfind("'; expected ");
    if (last == std::string::npos || last < first) last = tail.rfind('\'');
    if (last == std::string::npos || last < first) return one_line(tail);
    return one_line(tail.substr(0, first)) + printable(tail.substr(first, last - first)) +
           one_line(tail.substr(last));
}

// Byte offset of the bracket that opens a container nested deeper than `max_depth`, skipping
// strings; the text's size when there is none.
std::size_t offset_of_excess_nesting(std::string_view text, int max_depth) {
    int depth = 0;
    bool in_string = false;
    bool escaped = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (escaped) {
                escaped = false;
            } else if (c == '\\') {
                escaped = true;
            } else if (c == '"') {
                in_string = false;
            }
        } else if (c == '"') {
            in_string = true;
        } else if (c == '{' || c == '[') {
            if (++depth > max_depth) return i;
        } else if (c == '}' || c == ']') {
            --depth;
        }
    }
    return text.size();
}

// Builds the DOM from SAX events while tracking the JSON path, so that duplicate keys and
// overflowing numbers are reported by path and syntax errors by line and column.
class DomBuilder final : public nlohmann::json_sax<Json> {
  public:
    DomBuilder(std::string_view text, const std::string& source)
        : text_(text), source_(source), first_nul_(text.find('\0')) {}

    // nlohmann takes a NUL outside a string for the end of the input and ignores what follows;
    // a NUL anywhere is an error at its place.
    Json take() {
        if (first_nul_ != std::string_view::npos) fail_at(first_nul_, kNulByteMessage);
        return std::move(root_);
    }

    bool null() override { return add(nullptr); }
    bool boolean(bool value) override { return add(value); }
    bool number_integer(number_integer_t value) override { return add(value); }
    bool number_unsigned(number_unsigned_t value) override { return add(value); }
    bool number_float(number_float_t value, const string_t&) override { return add(value); }
    bool string(string_t& value) override { return add(std::move(value)); }
    bool binary(binary_t& value) override { return add(Json::binary(std::move(value))); }
    bool start_object(std::size_t) override { return open(Json::object()); }
    bool start_array(std::size_t) override { return open(Json::array()); }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }

    bool key(string_t& name) override {
        Frame& top = stack_.back();
        top.key = name;
        if (has_key(top, name)) fail(path_to_pending(), "duplicate key");
        return true;
    }

    bool parse_error(std::size_t position, const std::string&,
                     const nlohmann::detail::exception& error) override {
        // 406: a number literal too large for a double (1e999); the lexer never yields inf.
        if (error.id == 406) fail(path_to_pending(), "must be finite");
        const std::size_t offset = position == 0 ? 0 : position - 1;
        // At or past a NUL, the parser has seen an early end of input or a control character.
        if (offset >= first_nul_) fail_at(first_nul_, kNulByteMessage);
        fail_at(offset, parse_error_tail(error.what()));
    }

  private:
    struct Frame {
        Json* node;
        std::string key;        // objects: the key of the member being read
        std::size_t count = 0;  // arrays: elements added so far
        // Objects with many members: their keys, so that finding a duplicate is not linear
        // (nlohmann's ordered map searches its vector; 80,000 materials made that quadratic).
        std::unordered_set<std::string> keys;
    };

    static constexpr std::size_t kLinearKeySearch = 16;

    static bool has_key(Frame& frame, const std::string& name) {
        const Json::object_t& members = frame.node->get_ref<const Json::object_t&>();
        if (members.size() < kLinearKeySearch) {
            for (const auto& member : members) {
                if (member.first == name) return true;
            }
            return false;
        }
        if (frame.keys.empty()) {
            for (const auto& member : members) frame.keys.insert(member.first);
        }
        return !frame.keys.insert(name).second;
    }

    [[noreturn]] void fail(const std::string& path, const std::string& message) const {
        throw SceneError(place(source_, path) + message);
    }

    [[noreturn]] void fail_at(std::size_t offset, const std::string& message) const {
        const auto [line, column] = line_and_column(text_, offset);
        throw SceneError(printable(source_, kMaxQuotedPathChars) + ":" + std::to_string(line) +
                         ":" + std::to_string(column) + ": " + message);
    }

    // The path of the value the parser is about to deliver.
    std::string path_to_pending() const {
        std::string path;
        for (std::size_t i = 0; i < stack_.size(); ++i) {
            const Frame& frame = stack_[i];
            const bool innermost = i + 1 == stack_.size();
            if (frame.node->is_object()) {
                path = join_key(path, frame.key);
            } else {
                path = join_index(path, innermost ? frame.count : frame.count - 1);
            }
        }
        return path;
    }

    // Places `value` where the parser is (root, next array element, or current key).
    Json* insert(Json value) {
        // A big document takes seconds to parse: poll for a stop request as the values come.
        if ((++values_ & kValuesPerStopPoll) == 0) throw_if_stop_requested();
        if (stack_.empty()) {
            root_ = std::move(value);
            return &root_;
        }
        Frame& top = stack_.back();
        if (top.node->is_array()) {
            top.node->push_back(std::move(value));
            ++top.count;
            return &top.node->back();
        }
        // The key is new (key() checked): append without the ordered map's linear search.
        auto& members =
            static_cast<Json::object_t::Container&>(top.node->get_ref<Json::object_t&>());
        members.emplace_back(top.key, std::move(value));
        return &members.back().second;
    }

    bool add(Json value) {
        insert(std::move(value));
        return true;
    }

    bool open(Json container) {
        if (stack_.size() >= static_cast<std::size_t>(kMaxJsonDepth)) {
            fail_at(offset_of_excess_nesting(text_, kMaxJsonDepth),
                    "nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels");
        }
        stack_.push_back({insert(std::move(container)), {}, 0, {}});
        return true;
    }

    bool close() {
        stack_.pop_back();
        return true;
    }

    static constexpr std::size_t kValuesPerStopPoll = 4095;  // a power of two, minus one
    static constexpr const char* kNulByteMessage = "NUL byte in the file";

    std::string_view text_;
    const std::string& source_;
    std::size_t values_ = 0;
    std::size_t first_nul_;  // npos: none
    Json root_;
    std::vector<Frame> stack_;
};

// Optimal string alignment distance on lower-cased text (a swap of neighbours is one edit), or
// limit + 1 when it is larger than `limit`. Only cells within `limit` of the diagonal can hold a
// distance <= limit, so only those are computed, and two rows whose cells all exceed the limit
// end it: O(|a| * limit) time and O(|b|) memory, whatever the names' lengths.
std::size_t bounded_edit_distance(std::string_view a, std::string_view b, std::size_t limit) {
    const std::size_t n = a.size();
    const std::size_t m = b.size();
    const std::size_t far = limit + 1;
    if ((n > m ? n - m : m - n) > limit) return far;
    const auto lower = [](char c) { return std::tolower(static_cast<unsigned char>(c)); };
    // Rows i - 2, i - 1 and i; cells outside the band hold `far`.
    std::vector<std::size_t> before(m + 1, far), prev(m + 1, far), row(m + 1, far);
    for (std::size_t j = 0; j <= std::min(m, limit); ++j) prev[j] = j;
    std::size_t prev_min = 0;
    for (std::size_t i = 1; i <= n; ++i) {
        const std::size_t lo = i > limit ? i - limit : 1;
        const std::size_t hi = std::min(m, i + limit);
        row[0] = i <= limit ? i : far;
        if (lo > 1) row[lo - 1] = far;
        std::size_t row_min = row[0];
        for (std::size_t j = lo; j <= hi; ++j) {
            const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
            std::size_t d = std::min({prev[j] + 1, row[j - 1] + 1, prev[j - 1] + cost});
            if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
                lower(a[i - 2]) == lower(b[j - 1])) {
                d = std::min(d, before[j - 2] + 1);
            }
            row[j] = std::min(d, far);
            row_min = std::min(row_min, row[j]);
        }
        if (hi < m) row[hi + 1] = far;
        // A transposition jumps from row i - 2 to row i, so it takes two rows over the limit.
        if (row_min > limit && prev_min > limit) return far;
        prev_min = row_min;
        std::swap(before, prev);
        std::swap(prev, row);
    }
    return std::min(prev[m], far);
}

}  // namespace

Json parse_json_document(std::string_view text, const std::string& source) {
    DomBuilder builder(text, source);
    Json::sax_parse(text.begin(), text.end(), &builder);
    return builder.take();
}

std::string format_vec3(Vec3 v) {
    return "[" + format_float(v.x) + ", " + format_float(v.y) + ", " + format_float(v.z) + "]";
}

std::string format_vec3(DVec3 v) {
    return "[" + format_number(v.x) + ", " + format_number(v.y) + ", " + format_number(v.z) + "]";
}

std::optional<std::string> nearest_name(std::string_view word,
                                        const std::vector<std::string>& candidates) {
    if (word.size() > kMaxSuggestedNameChars) return std::nullopt;
    std::optional<std::string> best;
    std::size_t best_distance = 0;
    for (const std::string& candidate : candidates) {
        // A plausible typo changes at most 3 characters and at most half of the name.
        const std::size_t limit =
            std::min<std::size_t>(3, std::max<std::size_t>(1, candidate.size() / 2));
        const std::size_t distance = bounded_edit_distance(word, candidate, limit);
        if (distance <= limit && (!best || distance < best_distance)) {
            best = candidate;
            best_distance = distance;
        }
    }
    return best;
}

std::string unknown_name_message(std::string_view what, std::string_view name,
                                 const std::vector<std::string>& candidates) {
    std::string message = "unknown " + std::string(what) + " " + quote_text(name);
    if (const auto suggestion = nearest_name(name, candidates)) {
        message += "; did you mean " + quote_text(*suggestion) + "?";
    } else if (!candidates.empty()) {
        message += " (expected one of: " + join_names(candidates) + ")";
    }
    return message;
}

void JsonCursor::fail(const std::string& message) const {
    throw SceneError(place(*source_, path_) + message);
}

void JsonCursor::fail_type(std::string_view what) const {
    fail("expected " + std::string(what) + ", got " + node_->type_name());
}

void JsonCursor::expect_object() const {
    if (!node_->is_object()) fail_type("an object");
}

void JsonCursor::expect_array() const {
    if (!node_->is_array()) fail_type("an array");
}

JsonCursor JsonCursor::child(const Json& node, std::string path) const {
    JsonCursor cursor(node, *source_);
    cursor.path_ = std::move(path);
    return cursor;
}

std::vector<JsonCursor> JsonCursor::elements() const {
    expect_array();
    std::vector<JsonCursor> out;
    out.reserve(node_->size());
    for (std::size_t i = 0; i < node_->size(); ++i) {
        if ((i & 4095) == 4095) throw_if_stop_requested();  // arrays of a million vertices
        out.push_back(child((*node_)[i], join_index(path_, i)));
    }
    return out;
}

std::vector<std::pair<std::string, JsonCursor>> JsonCursor::members() const {
    expect_object();
    std::vector<std::pair<std::string, JsonCursor>> out;
    for (const auto& [key, value] : node_->items()) {
        out.emplace_back(key, child(value, join_key(path_, key)));
    }
    return out;
}

std::optional<JsonCursor> JsonCursor::find(std::string_view key) const {
    expect_object();
    const auto it = node_->find(std::string(key));
    if (it == node_->end()) return std::nullopt;
    return child(*it, join_key(path_, key));
}

JsonCursor JsonCursor::require(std::string_view key) const {
    if (auto member = find(key)) return *member;
    fail("missing required field " + quote_text(key));
}

void JsonCursor::check_keys(const std::vector<std::string>& allowed) const {
    for (const auto& [key, member] : members()) {
        if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
        const auto suggestion = nearest_name(key, allowed);
        member.fail(suggestion ? "unknown key; did you mean " + quote_text(*suggestion) + "?"
                               : "unknown key (expected one of: " + join_names(allowed) + ")");
    }
}

double JsonCursor::number(const Bounds& bounds) const {
    throw_if_stop_requested();  // every vertex of an inline mesh comes through here
    if (!node_->is_number()) fail_type("a number");
    const double value = node_->get<double>();
    if (!std::isfinite(value)) fail("must be finite");
    if (std::fabs(value) > FLT_MAX)
        fail("too large for single precision, got " + format_number(value));
    if (!bounds.contains(value)) fail(bounds_violation(bounds, format_number(value)));
    return value;
}

std::int64_t JsonCursor::integer(const Bounds& bounds) const {
    throw_if_stop_requested();  // and every index
    if (!node_->is_number()) fail_type("an integer");
    const double value = node_->get<double>();
    if (!std::isfinite(value)) fail("must be finite");
    if (node_->is_number_float() && value != std::floor(value)) {
        fail("expected an integer, got " + format_number(value));
    }
    if (!bounds.contains(value)) fail(bounds_violation(bounds, format_number(value)));
    if (std::fabs(value) >= 9.2e18) fail("too large, got " + format_number(value));
    return node_->is_number_float() ? static_cast<std::int64_t>(value) : node_->get<std::int64_t>();
}

std::uint64_t JsonCursor::unsigned_integer() const {
    if (node_->is_number_unsigned()) return node_->get<std::uint64_t>();
    if (!node_->is_number()) fail_type("a non-negative integer");
    const double value = node_->get<double>();
    if (!std::isfinite(value)) fail("must be finite");
    if (value != std::floor(value)) fail("expected an integer, got " + format_number(value));
    if (value < 0) fail(bounds_violation(Bounds::at_least(0), format_number(value)));
    // Worded as the command line's --seed.
    if (value >= 18446744073709551616.0) {
        fail("too large (at most 18446744073709551615), got " + format_number(value));
    }
    return static_cast<std::uint64_t>(value);
}

bool JsonCursor::boolean() const {
    if (!node_->is_boolean()) fail_type("a boolean");
    return node_->get<bool>();
}

std::string JsonCursor::string() const {
    if (!node_->is_string()) fail_type("a string");
    return node_->get<std::string>();
}

Vec3 JsonCursor::vec3(const Bounds& bounds) const {
    return Vec3(dvec3(bounds));
}

DVec3 JsonCursor::dvec3(const Bounds& bounds) const {
    if (!node_->is_array()) fail_type("an array of 3 numbers");
    if (node_->size() != 3) {
        fail("expected an array of 3 numbers, got " + std::to_string(node_->size()) + " elements");
    }
    const std::vector<JsonCursor> e = elements();
    return DVec3(e[0].number(bounds), e[1].number(bounds), e[2].number(bounds));
}

}  // namespace fastrt
