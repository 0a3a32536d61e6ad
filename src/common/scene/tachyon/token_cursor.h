// Reading Tachyon's tokens as values: keywords, numbers, integers, vectors and colours, each
// failure a SceneError with one line "file:line:col: message". Ranges are the Bounds the JSON
// reader takes, said the same way ("OPACITY must be in [0, 1], got 1.5"), but where JSON
// refuses, a Tachyon value is clamped with a warning: Tachyon itself renders any number.
#pragma once

#include <cstddef>
#include <set>
#include <string>
#include <string_view>

#include "common/base/math.h"
#include "common/scene/scene_loader.h"
#include "common/scene/tachyon/tachyon_tokenizer.h"
#include "common/scene/value_bounds.h"

namespace fastrt::tachyon {

// What all the cursors of one load share (an INCLUDE opens a cursor of its own): the options
// and the warnings so far.
struct Diagnostics {
    explicit Diagnostics(const SceneLoadOptions& load_options) : options(load_options) {}

    // One line "source: warning: N more warnings not shown" when some were held back.
    void report_hidden(const std::string& source) const;

    const SceneLoadOptions& options;
    long long warnings = 0;
    std::set<std::string> warned_once;  // the keys of warn_once so far
};

class TokenCursor {
  public:
    // `text`, `source` and `diagnostics` must outlive the cursor.
    TokenCursor(std::string_view text, const std::string& source, Diagnostics& diagnostics);
    // A file read as the cursor goes (TachyonTokenizer's streamed constructor).
    TokenCursor(StreamedText& text, const std::string& source, Diagnostics& diagnostics);
    // TachyonTokenizer::compact: between blocks, where no token is held.
    void compact(std::size_t keep) { tokens_.compact(keep); }

    // A NUL byte is an error at its place ("NUL byte in the file") as soon as reading reaches
    // it, so that the first problem in the file is the one reported: the tokenizer would take
    // it into a token, and a comment or the text after END_SCENE would hide it.
    TachyonToken next();
    TachyonToken peek();
    // After the last token a file's reader needs: a NUL in the rest is an error too.
    void finish();
    std::size_t offset() const { return tokens_.offset(); }
    // TachyonTokenizer::text_since and skip_if_next: a block's text seen before is not read
    // again (grammar_textures.cpp).
    std::string_view text_since(std::size_t from) const { return tokens_.text_since(from); }
    bool skip_if_next(std::string_view bytes) { return tokens_.skip_if_next(bytes); }
    bool range_checks() const { return range_checks_; }
    // Bytes not yet read: a bound on how many values can still follow.
    std::size_t remaining() const {
        const std::size_t size = tokens_.size();
        return size > offset() ? size - offset() : 0;
    }
    bool lenient() const { return diagnostics_->options.lenient; }

    // ---- problems ----

    [[noreturn]] void fail(std::size_t offset, const std::string& message) const;
    // At most a fixed number of lines (a VMD file can repeat one problem 100 000 times); the
    // rest are counted for Diagnostics::report_hidden.
    void warn(std::size_t offset, const std::string& message);
    // The first time `key` (a keyword, upper case) is met in the whole load, warn(); after
    // that nothing: a construct fastrt reads but does not honour is said once, not per object.
    void warn_once(std::size_t offset, std::string_view key, const std::string& message);
    // A keyword outside the subset: an error, or with --lenient a warning; the caller then
    // reads (skips) exactly its tokens.
    void unsupported(std::size_t offset, std::string_view keyword, std::string_view why,
                     std::string_view lenient_does);
    // A degenerate object (Tachyon draws nothing of it): one warning per message, and false
    // (no object).
    bool degenerate(std::size_t offset, const std::string& message);

    // ---- tokens and values ----

    // The next token; at the end of the input "unexpected end of file, expected <what><more>".
    TachyonToken need(std::string_view what, std::string_view more = {});
    // The next token must be `keyword` (upper case); `in` names the block. Returns its offset.
    std::size_t expect(const char* keyword, const char* in);

    // A finite single-precision number; `after` names it in messages. Tachyon takes any
    // number where fastrt has a range: a value outside `bounds` (or, for vec3 and colour, the
    // coordinate or colour range), also one too large for a float or "inf", is clamped into
    // it, with one warning per keyword. NaN is an error everywhere.
    float number(const char* after);
    float number(const char* after, const Bounds& bounds);
    long long integer(const char* after, long long lo, long long hi);
    // An integer setting (not a count of what follows): outside [lo, hi] it is clamped, with
    // one warning per keyword.
    long long clamped_integer(const char* after, long long lo, long long hi);
    // Three numbers, each within coordinate_bounds() (coordinate_limits.h).
    Vec3 vec3(const char* after);
    // A position's coordinate, read in double precision (a position keeps every digit it is
    // written with: scene.h) and clamped into coordinate_bounds() like number().
    double coordinate(const char* after);
    // Three coordinates: a position.
    DVec3 point(const char* after);
    // `keyword` then a position.
    DVec3 keyword_point(const char* keyword, const char* in);
    // Three numbers, each in [0, max] (radiometric_limits.h).
    Vec3 colour(const char* after, double max);
    // `keyword` then three numbers.
    Vec3 keyword_vec3(const char* keyword, const char* in);

    // Where the last value began (for a vector or colour: its first component).
    std::size_t last_offset() const { return last_offset_; }
    // "file:line:col" of an offset in this file.
    std::string where(std::size_t offset) const;

    // Numbers go unchecked against their Bounds while off: an unsupported object's texture is
    // read only to be skipped.
    void set_range_checks(bool on) { range_checks_ = on; }

  private:
    void check_nul() const;
    // The next token, read as a number named `after` in messages: [first, last) is its text
    // after a leading '+'.
    TachyonToken number_token(const char* after, const char*& first, const char*& last);
    // number(), except that "inf" and a number beyond a float's range give an infinity (as
    // Tachyon's scanf reads them), for the callers that clamp.
    float ranged_number(const char* after);
    // The float of a number token read by number_token: number()'s checks and messages.
    float float_value(const TachyonToken& t, const char* first, const char* last,
                      const char* after) const;
    void warn_clamped(std::size_t offset, const char* after, const Bounds& bounds,
                      const std::string& got, const std::string& used);
    // Three numbers and where each began; last_offset() is the first's.
    Vec3 three_numbers(const char* after, std::size_t (&at)[3], bool ranged);

    TachyonTokenizer tokens_;
    Diagnostics* diagnostics_;
    std::size_t last_offset_ = 0;
    bool range_checks_ = true;
};

// A token as messages show it: printable() (message_text.h), cut after 40 characters, so that
// a message stays one short printable line whatever the file holds.
std::string shown(std::string_view token);

}  // namespace fastrt::tachyon
