// START_CLIPGROUP NUMPLANES n a b c d ... and END_CLIPGROUP, as Tachyon's rt_clip_fv and
// rt_clip_off: the objects between them are clipped where a x + b y + c z > d for any plane.
// Tachyon lets a second START_CLIPGROUP replace the first, an END_CLIPGROUP come without a
// start and a scene end inside a group; none of that is how VMD writes groups (one start and
// one end around each representation), so fastrt refuses each as a likely damaged file. A
// group belongs to the file that starts it: an INCLUDEd file's objects inherit it, but may not
// end it, and a file may not end inside a group of its own.
#include <string>
#include <vector>

#include "common/scene/tachyon/grammar.h"

namespace fastrt::tachyon {

void read_start_clipgroup(Reader& r) {
    TokenCursor& in = *r.in;
    const std::size_t start = r.keyword_offset;
    if (r.clip_group_file) {
        in.fail(start,
                "START_CLIPGROUP inside an open clip group (END_CLIPGROUP the open one first)");
    }
    in.expect("NUMPLANES", "START_CLIPGROUP");
    const auto count = in.integer("NUMPLANES", 1, kMaxClipPlanes);
    std::vector<ClipPlane> planes;
    for (long long i = 0; i < count; ++i) {
        ClipPlane plane;
        plane.normal = in.vec3("NUMPLANES");
        const std::size_t normal_at = in.last_offset();
        plane.distance = in.coordinate("NUMPLANES");
        if (is_zero(plane.normal) &&
            !in.degenerate(normal_at, "START_CLIPGROUP plane normal must be non-zero")) {
            continue;
        }
        planes.push_back(plane);
    }
    r.builder.begin_clip_group(std::move(planes));
    r.clip_group_file = r.include_stack.size();
    r.clip_group_offset = start;
}

void read_end_clipgroup(Reader& r) {
    TokenCursor& in = *r.in;
    if (r.clip_group_file != r.include_stack.size()) {
        in.fail(r.keyword_offset, r.clip_group_file
                                      ? "END_CLIPGROUP of a clip group started in another file"
                                      : "END_CLIPGROUP without START_CLIPGROUP");
    }
    r.builder.end_clip_group();
    r.clip_group_file = 0;
}

void check_no_open_clip_group(Reader& r, std::size_t at, const char* end) {
    if (r.clip_group_file != r.include_stack.size()) return;
    r.in->fail(at, std::string(end) + " inside the clip group started at " +
                       r.in->where(r.clip_group_offset) + " (END_CLIPGROUP missing)");
}

}  // namespace fastrt::tachyon
