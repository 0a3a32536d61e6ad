#include "common/scene/obj_mesh.h"

#include <algorithm>
#include <cmath>
#include <istream>
#include <map>
#include <sstream>
#include <streambuf>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <tiny_obj_loader.h>

#include "common/base/message_text.h"
#include "common/base/stop_request.h"
#include "common/scene/text_place.h"

namespace fastrt {

namespace {

using Corner = tinyobj::index_t;

// Loops over every line, face or corner of a file poll for a stop request this often.
constexpr std::size_t kItemsPerStopPoll = 4096;

void poll_stop(std::size_t item) {
    if (item % kItemsPerStopPoll == 0) throw_if_stop_requested();
}

// Hands the text to tinyobjloader in windows and polls for a stop request before each: the
// parse of a million-vertex file takes seconds and offers no other place to stop. The
// exception leaves through tinyobjloader's reads (it calls sbumpc directly; peek goes through
// the istream, which rethrows it when badbit is in its exception mask).
class StopPollingBuffer final : public std::streambuf {
  public:
    explicit StopPollingBuffer(std::string& text) : text_(text) {}

  protected:
    int_type underflow() override {
        if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
        throw_if_stop_requested();
        if (next_ >= text_.size()) return traits_type::eof();
        const std::size_t n = std::min(kWindowBytes, text_.size() - next_);
        char* begin = text_.data() + next_;
        setg(begin, begin, begin + n);
        next_ += n;
        return traits_type::to_int_type(*gptr());
    }

  private:
    static constexpr std::size_t kWindowBytes = std::size_t{1} << 16;
    std::string& text_;
    std::size_t next_ = 0;
};

std::string read_all(std::istream& in) {
    std::string text;
    char buffer[1 << 16];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
        throw_if_stop_requested();
        text.append(buffer, static_cast<std::size_t>(in.gcount()));
    }
    return text;
}

constexpr std::size_t kMaxObjMessageChars = 200;

// tinyobjloader's messages can quote the file's bytes: one escaped line, of bounded length.
std::string first_line(const std::string& text) {
    const std::string line = text.substr(0, text.find('\n'));
    return line.empty() ? "cannot parse the file" : printable(line, kMaxObjMessageChars);
}

// tinyobjloader reads lines with getline and parses them as C strings, so whatever follows a
// NUL on its line is silently dropped. Refuse a NUL anywhere, at its place.
void check_no_nul(const std::string& text) {
    const std::size_t nul = text.find('\0');
    if (nul == std::string::npos) return;
    const auto [line, column] = line_and_column(text, nul);
    throw ObjError("line " + std::to_string(line) + ", column " + std::to_string(column) +
                   ": NUL byte in the file");
}

// tinyobjloader (as Debian builds it) stores positions as float and reads a malformed number
// as 0. Positions are read here instead, in double, from the same lines it takes for vertices
// (`v` then a space or tab, after leading blanks; a line ends at LF, CR or CRLF), and a
// coordinate that is missing or not a number is refused at its line.
std::vector<DVec3> read_positions(const std::string& text) {
    std::vector<DVec3> positions;
    const char* p = text.c_str();
    const char* const end = p + text.size();
    for (std::size_t number = 1; p < end; ++number) {
        poll_stop(number);
        const char* line_end = p;
        while (line_end < end && *line_end != '\n' && *line_end != '\r') ++line_end;
        const char* q = p;
        while (q < line_end && (*q == ' ' || *q == '\t')) ++q;
        if (line_end - q >= 2 && q[0] == 'v' && (q[1] == ' ' || q[1] == '\t')) {
            q += 2;
            DVec3 v;
            for (int axis = 0; axis < 3; ++axis) {
                while (q < line_end && (*q == ' ' || *q == '\t')) ++q;
                const char* token_end = q;
                while (token_end < line_end && *token_end != ' ' && *token_end != '\t') {
                    ++token_end;
                }
                const std::string token(q, token_end);
                char* parsed_end = nullptr;
                v[axis] = token.empty() ? 0.0 : std::strtod(token.c_str(), &parsed_end);
                if (token.empty() || parsed_end != token.c_str() + token.size()) {
                    throw ObjError("line " + std::to_string(number) + ": vertex coordinate " +
                                   std::to_string(axis + 1) +
                                   (token.empty()
                                        ? std::string(" is missing")
                                        : " " + quote_text(token, 40) + " is not a number"));
                }
                q = token_end;
            }
            positions.push_back(v);
        }
        p = line_end;
        if (p < end) {
            const bool cr = *p == '\r';
            ++p;
            if (cr && p < end && *p == '\n') ++p;
        }
    }
    return positions;
}

Vec3 read_triple(const std::vector<tinyobj::real_t>& values, int index) {
    const auto i = static_cast<std::size_t>(index) * 3;
    return Vec3(static_cast<float>(values[i]), static_cast<float>(values[i + 1]),
                static_cast<float>(values[i + 2]));
}

// Every face corner of every shape, three per triangle, after checking that faces are
// triangles and that vertex and normal indices are in range.
std::vector<Corner> collect_corners(const tinyobj::attrib_t& attrib,
                                    const std::vector<tinyobj::shape_t>& shapes) {
    const int num_positions = static_cast<int>(attrib.vertices.size() / 3);
    const int num_normals = static_cast<int>(attrib.normals.size() / 3);
    std::vector<Corner> corners;
    for (const tinyobj::shape_t& shape : shapes) {
        std::size_t offset = 0;
        for (const unsigned char face_size : shape.mesh.num_face_vertices) {
            const std::size_t triangle = corners.size() / 3 + 1;
            poll_stop(triangle);
            if (face_size != 3) {
                throw ObjError("a face has " + std::to_string(face_size) +
                               " vertices (at least 3 are needed)");
            }
            for (std::size_t k = 0; k < 3; ++k) {
                const Corner& c = shape.mesh.indices[offset + k];
                if (c.vertex_index < 0 || c.vertex_index >= num_positions) {
                    throw ObjError("triangle " + std::to_string(triangle) + " refers to vertex " +
                                   std::to_string(c.vertex_index + 1) + ", but the file has " +
                                   std::to_string(num_positions) + " vertices");
                }
                if (c.normal_index >= num_normals) {
                    throw ObjError("triangle " + std::to_string(triangle) + " refers to normal " +
                                   std::to_string(c.normal_index + 1) + ", but the file has " +
                                   std::to_string(num_normals) + " normals");
                }
                corners.push_back(c);
            }
            offset += face_size;
        }
    }
    return corners;
}

// Whether every corner names a normal that can be normalised.
bool all_corners_have_normals(const tinyobj::attrib_t& attrib, const std::vector<Corner>& corners) {
    for (const Corner& c : corners) {
        if (c.normal_index < 0) return false;
        const Vec3 n = read_triple(attrib.normals, c.normal_index);
        if (!all_finite(n) || glm::dot(n, n) == 0.0f) return false;
    }
    return true;
}

// Positions as in the file; triangles index them directly.
Mesh mesh_without_normals(std::vector<DVec3> positions, const std::vector<Corner>& corners) {
    Mesh mesh;
    mesh.positions = std::move(positions);
    for (std::size_t t = 0; t < corners.size(); t += 3) {
        mesh.triangles.emplace_back(corners[t].vertex_index, corners[t + 1].vertex_index,
                                    corners[t + 2].vertex_index);
    }
    return mesh;
}

// One vertex per distinct (position, normal) pair, in order of first use.
Mesh mesh_with_normals(const tinyobj::attrib_t& attrib, const std::vector<DVec3>& positions,
                       const std::vector<Corner>& corners) {
    Mesh mesh;
    std::map<std::pair<int, int>, unsigned> vertex_of;
    std::vector<unsigned> indices;
    for (const Corner& c : corners) {
        poll_stop(indices.size());
        const auto key = std::make_pair(c.vertex_index, c.normal_index);
        auto [it, inserted] = vertex_of.emplace(key, static_cast<unsigned>(mesh.positions.size()));
        if (inserted) {
            mesh.positions.push_back(positions[static_cast<std::size_t>(c.vertex_index)]);
            mesh.normals.push_back(glm::normalize(read_triple(attrib.normals, c.normal_index)));
        }
        indices.push_back(it->second);
    }
    for (std::size_t t = 0; t < indices.size(); t += 3) {
        mesh.triangles.emplace_back(indices[t], indices[t + 1], indices[t + 2]);
    }
    return mesh;
}

// Calls line(number, text) for every line, split as read_positions splits them (LF, CR, CRLF).
template <typename Line>
void for_each_line(const std::string& text, Line line) {
    std::size_t begin = 0;
    for (std::size_t number = 1; begin < text.size(); ++number) {
        poll_stop(number);
        std::size_t end = begin;
        while (end < text.size() && text[end] != '\n' && text[end] != '\r') ++end;
        line(number, std::string_view(text).substr(begin, end - begin));
        begin = end;
        if (begin < text.size()) {
            const bool cr = text[begin] == '\r';
            ++begin;
            if (cr && begin < text.size() && text[begin] == '\n') ++begin;
        }
    }
}

// The blank-separated words of a line. A '#' is a word too: tinyobjloader takes a comment only
// as a whole line, and after a face's corners would read it as an index.
std::vector<std::string_view> words_of(std::string_view line) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        if (i >= line.size()) break;
        std::size_t end = i;
        while (end < line.size() && line[end] != ' ' && line[end] != '\t') ++end;
        words.push_back(line.substr(i, end - i));
        i = end;
    }
    return words;
}

// Refuses an OBJ index of face corner `corner` that is not digits with an optional '-'
// (counting from the end), is 0, or is beyond an int.
void check_index(const std::string& at, std::string_view corner, std::string_view index) {
    const std::string_view digits = !index.empty() && index[0] == '-' ? index.substr(1) : index;
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string_view::npos) {
        throw ObjError(at + "face corner " + quote_text(corner, 40) +
                       " is not v, v/vt, v//vn or v/vt/vn with integer indices");
    }
    const std::string_view value =
        digits.substr(std::min(digits.find_first_not_of('0'), digits.size()));
    if (value.empty()) {
        throw ObjError(at + "index 0 in face corner " + quote_text(corner, 40) +
                       ": OBJ counts from 1");
    }
    if (value.size() > 10 || (value.size() == 10 && value > "2147483647")) {
        throw ObjError(at + "index " + std::string(index) + " is too large");
    }
}

// What fastrt takes from the lines tinyobjloader reads for it: the normals (`vn x y z`) and
// the faces' vertex and normal indices (`f v`, `v/vt`, `v//vn` or `v/vt/vn` per corner).
// tinyobjloader reads a malformed number as 0 (a normal (0, 0, 0), an index 0) and an index
// too large for an int as another one (-1: the last vertex), silently; refuse each at its line.
// (Texture coordinates are not used; their `vt` lines are not checked.)
void check_normals_and_faces(const std::string& text) {
    for_each_line(text, [](std::size_t number, std::string_view line) {
        const std::vector<std::string_view> words = words_of(line);
        if (words.empty()) return;
        const std::string at = "line " + std::to_string(number) + ": ";
        if (words[0] == "vn") {
            for (std::size_t axis = 1; axis <= 3; ++axis) {
                if (axis >= words.size()) {
                    throw ObjError(at + "normal coordinate " + std::to_string(axis) +
                                   " is missing");
                }
                const std::string token(words[axis]);
                char* parsed_end = nullptr;
                const double value = std::strtod(token.c_str(), &parsed_end);
                if (parsed_end != token.c_str() + token.size() || !std::isfinite(value)) {
                    throw ObjError(at + "normal coordinate " + std::to_string(axis) + " " +
                                   quote_text(token, 40) + " is not a finite number");
                }
            }
        } else if (words[0] == "f") {
            for (std::size_t k = 1; k < words.size(); ++k) {
                const std::string_view corner = words[k];
                const std::size_t slash = corner.find('/');
                const std::size_t second =
                    slash == std::string_view::npos ? slash : corner.find('/', slash + 1);
                std::vector<std::string_view> indices{corner.substr(0, slash)};
                if (slash != std::string_view::npos) {
                    const std::string_view vt = corner.substr(slash + 1, second - slash - 1);
                    // "v//vn" leaves the texture index out; "v/" and "v/vt/" are malformed.
                    if (!vt.empty() || second == std::string_view::npos) indices.push_back(vt);
                    if (second != std::string_view::npos)
                        indices.push_back(corner.substr(second + 1));
                }
                for (const std::string_view index : indices) check_index(at, corner, index);
            }
        }
    });
}

}  // namespace

Mesh read_obj_mesh(std::istream& in) {
    std::string text = read_all(in);
    check_no_nul(text);
    check_normals_and_faces(text);
    std::vector<DVec3> positions = read_positions(text);
    StopPollingBuffer buffer(text);
    std::istream text_in(&buffer);
    text_in.exceptions(std::ios::badbit);
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warning;
    std::string error;
    // No material reader: "mtllib" lines are ignored. No vertex colour fallback.
    if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warning, &error, &text_in, nullptr, true,
                          false)) {
        throw ObjError(first_line(error));
    }
    throw_if_stop_requested();
    if (positions.size() != attrib.vertices.size() / 3) {
        // Both read the same lines; a difference is a line this reader does not know.
        throw ObjError("found " + std::to_string(positions.size()) +
                       " vertex lines, the OBJ reader " +
                       std::to_string(attrib.vertices.size() / 3));
    }
    for (std::size_t i = 0; i < positions.size(); ++i) {
        if (!all_finite(positions[i])) {
            throw ObjError("vertex " + std::to_string(i + 1) + " is not finite");
        }
    }
    const std::vector<Corner> corners = collect_corners(attrib, shapes);
    if (corners.empty()) throw ObjError("no triangles in the file");
    return all_corners_have_normals(attrib, corners)
               ? mesh_with_normals(attrib, positions, corners)
               : mesh_without_normals(std::move(positions), corners);
}

}  // namespace fastrt
