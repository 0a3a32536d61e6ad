// AC3D text as tokens with their places: words separated by white space, a double-quoted
// string (spaces allowed inside) as one token. Typed values, and every problem a SceneError of
// one line "file:line:col: message"; warnings go to SceneLoadOptions::warn, each kind once.
// AC3D writes one item a line, but Tachyon reads the file word by word, so line breaks carry
// no meaning here either.
#pragma once

#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <string_view>

#include "common/base/math.h"
#include "common/scene/keyword_match.h"
#include "common/scene/scene_loader.h"

namespace fastrt::ac3d {

struct Token {
    std::string_view text;  // a quoted string keeps its quotes; empty at the end of the input
    std::size_t offset = 0;
    bool end() const { return text.empty(); }
};

class Cursor {
  public:
    // `text`, `source` and `options` must outlive the cursor.
    Cursor(std::string_view text, const std::string& source, const SceneLoadOptions& options);

    Token next();
    Token peek();
    // The next token; at the end "unexpected end of file, expected <what>".
    Token need(std::string_view what);
    // Bytes not yet read: a bound on how many values can still follow.
    std::size_t remaining() const { return text_.size() - pos_; }
    // Skips `count` bytes after the end of the current line (AC3D's `data` block).
    void skip_bytes_after_line(std::size_t count, std::size_t at);

    [[noreturn]] void fail(std::size_t offset, const std::string& message) const;
    // The first time `key` is met in the file: "file:line:col: warning: message".
    void warn_once(std::size_t offset, const std::string& key, const std::string& message);
    std::string where(std::size_t offset) const;

    // A finite single-precision number (`what` names it in messages).
    float number(const char* what);
    long long integer(const char* what, long long lo, long long hi);
    // A hexadecimal number such as 0x10 (SURF's flags), at most 32 bits.
    std::uint32_t hex(const char* what);
    Vec3 vec3(const char* what);
    // A string: the text between the quotes of a quoted token, else the word itself.
    std::string_view string(const char* what);
    // Where the last value began.
    std::size_t last_offset() const { return last_offset_; }

  private:
    std::string_view text_;
    const std::string* source_;
    const SceneLoadOptions* options_;
    std::size_t pos_ = 0;
    std::size_t last_offset_ = 0;
    std::size_t tokens_ = 0;
    std::set<std::string> warned_;
};

// A token as messages show it: quote_text() of at most 40 characters.
std::string shown(std::string_view token);

}  // namespace fastrt::ac3d
