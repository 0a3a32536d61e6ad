// Small inputs that ask for gigabytes (docs/robustness.md, "Class 3"), run through the real
// fastrt program: image headers that claim huge sizes, names that made the did-you-mean search
// quadratic, sparse files far beyond the stated limits, a legal scene with 80,000 materials,
// and running out of memory. Each hostile case must exit 2 with exactly one line, write
// nothing, finish within a second and, outside sanitizer builds (ASan reserves terabytes of
// address space), do so with its address space limited to 1 GiB.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bad_input_cli.h"
#include "common/base/message_text.h"
#include "common/image/image_io.h"
#include "common/scene/json_reader.h"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define FASTRT_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define FASTRT_TEST_SANITIZED 1
#endif
#endif

namespace fastrt {
namespace {

namespace fs = std::filesystem;

using testing::shell_quoted;
using testing::slurp;

#ifdef FASTRT_TEST_SANITIZED
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

constexpr std::uint64_t kGiBytes = std::uint64_t{1} << 30;
constexpr std::uint64_t k100G = 100 * kGiBytes;

double time_scale() {
    const char* scale = std::getenv("FASTRT_TIME_SCALE");
    return scale != nullptr && std::atof(scale) > 0 ? std::atof(scale) : 1.0;
}

void write_file(const fs::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out << bytes;
}

// A file of `size` bytes that takes no disk: a hole.
void write_sparse(const fs::path& path, std::uint64_t size) {
    write_file(path, "");
    ASSERT_EQ(::truncate(path.c_str(), static_cast<off_t>(size)), 0) << path;
}

std::uint32_t crc32(const std::string& bytes) {
    std::uint32_t crc = 0xffffffffu;
    for (const char ch : bytes) {
        crc ^= static_cast<unsigned char>(ch);
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

std::string be32(std::uint32_t v) {
    return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
            static_cast<char>(v)};
}

std::string png_chunk(const std::string& type, const std::string& data) {
    return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32(type + data));
}

// A valid PNG signature, an IHDR claiming width x height (8-bit RGB) with a correct CRC, one
// IDAT holding 16 deflated zero bytes, and IEND: 68 bytes.
std::string png_claiming(std::uint32_t width, std::uint32_t height) {
    const std::string ihdr = be32(width) + be32(height) + std::string("\x08\x02\x00\x00\x00", 5);
    static const unsigned char kIdat[] = {0x78, 0x9c, 0x63, 0x60, 0x40, 0x05,
                                          0x00, 0x00, 0x10, 0x00, 0x01};
    return std::string("\x89PNG\r\n\x1a\n", 8) + png_chunk("IHDR", ihdr) +
           png_chunk("IDAT", std::string(reinterpret_cast<const char*>(kIdat), sizeof kIdat)) +
           png_chunk("IEND", "");
}

// A real 64x48 EXR whose data window is then patched to [0, 0] - [width - 1, height - 1].
void write_exr_claiming(const fs::path& path, std::int32_t width, std::int32_t height) {
    write_exr(Image(64, 48, Vec3(0.5f)), path.string());
    std::string bytes = slurp(path);
    const std::string key("dataWindow\0box2i\0", 17);
    const std::size_t at = bytes.find(key);
    ASSERT_NE(at, std::string::npos);
    const std::int32_t box[4] = {0, 0, width - 1, height - 1};
    std::memcpy(&bytes[at + key.size() + 4], box, sizeof box);  // little-endian, as EXR is
    write_file(path, bytes);
}

std::string long_name(std::size_t n, char c = 'x') {
    return std::string(n, c);
}

std::string json_scene(const std::string& materials, const std::string& objects,
                       const std::string& extra = "") {
    return "{\"image\": {\"width\": 64, \"height\": 48}" + extra + ", \"materials\": {" +
           materials + "}, \"objects\": [" + objects + "]}";
}

const std::string kTachyonHead = "BEGIN_SCENE\nRESOLUTION 64 48\n";
const std::string kTexture =
    "TEXTURE AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 0 OPACITY 1 COLOR 1 0 0 TEXFUNC 0";

struct SizeCase {
    const char* name;
    std::function<void(const fs::path&)> setup;  // writes the inputs into the test's folder
    std::string args;                            // before "-o out/o.png"
    std::string message;                         // the whole stderr, less its final newline
    int exit_code = 2;
};

std::string dots(const std::string& prefix) {
    return prefix + "...";
}

// A long name as messages show it: quoted and cut by quote_text (JSON), or cut to 40
// characters by the Tachyon reader.
std::string shown_long() {
    return "\"" + dots(std::string(kMaxQuotedChars, 'x')) + "\"";
}
std::string shown_long_tachyon() {
    return dots(std::string(40, 'x'));
}

const std::vector<SizeCase>& size_cases() {
    static const std::vector<SizeCase> cases = [] {
        std::vector<SizeCase> v;
        const auto png_case = [&v](const char* name, std::uint32_t w, std::uint32_t h,
                                   const std::string& args, const std::string& message) {
            v.push_back(
                {name, [w, h](const fs::path& d) { write_file(d / "ref.png", png_claiming(w, h)); },
                 args + " --reference ref.png", message});
        };
        const std::string render = " --width 64 --height 48";
        png_case("PngHeader37800Square", 37800, 37800, render,
                 "ref.png: reference is 37800x37800, the render is 64x48");
        png_case("PngHeader65536Square", 65536, 65536, render,
                 "ref.png: reference is 65536x65536, the render is 64x48");
        png_case("PngHeader16384SquareLegalSize", 16384, 16384, render,
                 "ref.png: reference is 16384x16384, the render is 64x48");
        png_case("PngHeaderOneRowOf999999", 999999, 1, render,
                 "ref.png: reference is 999999x1, the render is 64x48");
        png_case("PngHeaderBeyondLibpngLimit", 2000000000, 2000000000, render,
                 "ref.png: cannot read PNG (Invalid IHDR data)");
        png_case("PngHeaderMatchingTheRenderTooSmallFile", 16384, 16384,
                 " --width 16384 --height 16384",
                 "ref.png: cannot read PNG (68 bytes cannot hold a 16384x16384 image)");
        png_case("PngHeaderMatchingAWideRender", 65536, 4096, " --width 65536 --height 4096",
                 "ref.png: cannot read PNG (68 bytes cannot hold a 65536x4096 image)");

        const auto exr_case = [&v](const char* name, std::int32_t w, std::int32_t h,
                                   const std::string& args, const std::string& message) {
            v.push_back({name,
                         [w, h](const fs::path& d) { write_exr_claiming(d / "ref.exr", w, h); },
                         args + " --reference ref.exr", message});
        };
        exr_case("ExrDataWindow12000Square", 12000, 12000, render,
                 "ref.exr: reference is 12000x12000, the render is 64x48");
        exr_case("ExrDataWindow40000Square", 40000, 40000, render,
                 "ref.exr: reference is 40000x40000, the render is 64x48");
        exr_case("ExrDataWindowTwoBillionRows", 64, 2000000000, render,
                 "ref.exr: reference is 64x2000000000, the render is 64x48");
        exr_case("ExrDataWindowEmpty", 0, 48, render,
                 "ref.exr: reference is 0x48, the render is 64x48");
        v.push_back({"ExrHeaderTruncated",
                     [](const fs::path& d) {
                         write_exr_claiming(d / "ref.exr", 64, 48);
                         write_file(d / "ref.exr", slurp(d / "ref.exr").substr(0, 40));
                     },
                     render + " --reference ref.exr", "ref.exr: cannot read EXR (bad header)"});

        // Names that made the edit distance ask for gigabytes.
        const std::string n32k = long_name(32768);
        v.push_back({"JsonMaterial32kAgainst32k",
                     [n32k](const fs::path& d) {
                         write_file(d / "s.json",
                                    json_scene("\"" + long_name(32768, 'y') + "\": {}",
                                               "{\"type\": \"sphere\", \"center\": [0, 0, 0], "
                                               "\"radius\": 1, \"material\": \"" +
                                                   n32k + "\"}"));
                     },
                     "s.json",
                     "s.json: objects[0].material: unknown material " + quote_text(n32k) +
                         " (expected one of: default, " + printable(long_name(32768, 'y')) + ")"});
        v.push_back({"JsonMaterial32kAgainstNearLengths",
                     [n32k](const fs::path& d) {
                         write_file(
                             d / "s.json",
                             json_scene("\"" + n32k + "y\": {}, \"" + n32k.substr(1) + "\": {}",
                                        "{\"type\": \"sphere\", \"center\": [0, 0, 0], "
                                        "\"radius\": 1, \"material\": \"" +
                                            n32k + "z\"}"));
                     },
                     "s.json",
                     "s.json: objects[0].material: unknown material " + quote_text(n32k + "z") +
                         " (expected one of: default, " + printable(n32k + "y") + ", " +
                         printable(n32k.substr(1)) + ")"});
        v.push_back({"JsonObjectType32k",
                     [n32k](const fs::path& d) {
                         write_file(d / "s.json", json_scene("", "{\"type\": \"" + n32k + "\"}"));
                     },
                     "s.json",
                     "s.json: objects[0].type: unknown object type " + shown_long() +
                         " (expected one of: sphere, plane, triangle, mesh, cylinder, "
                         "infinite_cylinder, ring)"});
        v.push_back({"JsonObjectType8MB",
                     [](const fs::path& d) {
                         write_file(d / "s.json",
                                    json_scene("", "{\"type\": \"" + long_name(8000000) + "\"}"));
                     },
                     "s.json",
                     "s.json: objects[0].type: unknown object type " + shown_long() +
                         " (expected one of: sphere, plane, triangle, mesh, cylinder, "
                         "infinite_cylinder, ring)"});
        v.push_back({"JsonLightType32k",
                     [n32k](const fs::path& d) {
                         write_file(
                             d / "s.json",
                             json_scene("", "", ", \"lights\": [{\"type\": \"" + n32k + "\"}]"));
                     },
                     "s.json",
                     "s.json: lights[0].type: unknown light type " + shown_long() +
                         " (expected one of: point, directional, rect, sphere)"});
        v.push_back({"JsonFogMode32k",
                     [n32k](const fs::path& d) {
                         write_file(d / "s.json",
                                    json_scene("", "", ", \"fog\": {\"mode\": \"" + n32k + "\"}"));
                     },
                     "s.json",
                     "s.json: fog.mode: unknown fog mode " + shown_long() +
                         " (expected one of: none, linear, exp, exp2)"});
        v.push_back({"JsonKey32k",
                     [n32k](const fs::path& d) {
                         write_file(d / "s.json",
                                    json_scene("", "{\"type\": \"sphere\", \"" + n32k + "\": 1}"));
                     },
                     "s.json",
                     "s.json: objects[0]." + dots(std::string(kMaxQuotedChars, 'x')) +
                         ": unknown key (expected one of: type, center, radius, material, "
                         "transform)"});
        v.push_back({"TachyonIncludeName32k",
                     [n32k](const fs::path& d) {
                         write_file(d / "s.dat",
                                    kTachyonHead + "INCLUDE " + n32k + "\nEND_SCENE\n");
                     },
                     "s.dat",
                     "s.dat:3:9: INCLUDE '" + shown_long_tachyon() +
                         "': cannot open (File name too long)"});
        v.push_back({"TachyonKeyword8MB",
                     [](const fs::path& d) {
                         write_file(d / "s.dat", kTachyonHead + long_name(8000000) + "\n");
                     },
                     "s.dat", "s.dat:3:1: unknown keyword '" + shown_long_tachyon() + "'"});

        // Sparse files beyond each stated limit: refused from stat, before a byte is read.
        v.push_back({"SparseJsonScene100G",
                     [](const fs::path& d) { write_sparse(d / "big.json", k100G); }, "big.json",
                     "big.json: is 107374182400 bytes, more than the 1 GiB limit for a JSON "
                     "scene"});
        v.push_back({"SparseJsonScene2G",
                     [](const fs::path& d) { write_sparse(d / "big.json", 2 * kGiBytes); },
                     "big.json",
                     "big.json: is 2147483648 bytes, more than the 1 GiB limit for a JSON "
                     "scene"});
        v.push_back({"SparseTachyonScene100G",
                     [](const fs::path& d) { write_sparse(d / "big.dat", k100G); }, "big.dat",
                     "big.dat: is 107374182400 bytes, more than the 4 GiB limit for a Tachyon "
                     "file"});
        v.push_back({"SparseTachyonScene5G",
                     [](const fs::path& d) { write_sparse(d / "big.dat", 5 * kGiBytes); },
                     "big.dat",
                     "big.dat: is 5368709120 bytes, more than the 4 GiB limit for a Tachyon "
                     "file"});
        const auto include_case = [&v](const char* name, std::uint64_t size,
                                       const std::string& message) {
            v.push_back({name,
                         [size](const fs::path& d) {
                             write_sparse(d / "big.inc", size);
                             write_file(d / "s.dat", kTachyonHead + "INCLUDE big.inc\nEND_SCENE\n");
                         },
                         "s.dat", message});
        };
        include_case("SparseTachyonInclude100G", k100G,
                     "s.dat:3:9: INCLUDE 'big.inc': is 107374182400 bytes, more than the 4 GiB "
                     "limit for a Tachyon file");
        include_case("SparseTachyonInclude5G", 5 * kGiBytes,
                     "s.dat:3:9: INCLUDE 'big.inc': is 5368709120 bytes, more than the 4 GiB "
                     "limit for a Tachyon file");
        const auto obj_case = [&v](const char* name, std::uint64_t size,
                                   const std::string& message) {
            v.push_back({name,
                         [size](const fs::path& d) {
                             write_sparse(d / "big.obj", size);
                             write_file(d / "s.json", json_scene("",
                                                                 "{\"type\": \"mesh\", \"file\": "
                                                                 "\"big.obj\"}"));
                         },
                         "s.json", message});
        };
        obj_case("SparseObjMesh100G", k100G,
                 "s.json: objects[0].file: \"big.obj\" is 107374182400 bytes, more than the 2 GiB "
                 "limit for an OBJ mesh");
        obj_case("SparseObjMesh3G", 3 * kGiBytes,
                 "s.json: objects[0].file: \"big.obj\" is 3221225472 bytes, more than the 2 GiB "
                 "limit for an OBJ mesh");
        v.push_back({"SparseReference100G",
                     [](const fs::path& d) {
                         write_file(d / "ref.png", png_claiming(64, 48));
                         ASSERT_EQ(::truncate((d / "ref.png").c_str(), k100G), 0);
                     },
                     render + " --reference ref.png",
                     "ref.png: is 107374182400 bytes, more than the 8 GiB limit for a reference "
                     "image"});
        v.push_back({"SparseCheckpoint100G",
                     [](const fs::path& d) { write_sparse(d / "ck.bin", k100G); },
                     render + " --checkpoint ck.bin --resume",
                     "ck.bin: is 107374182400 bytes, more than the 16 GiB limit for a checkpoint"});
        return v;
    }();
    return cases;
}

// A fresh folder per test (out/ for the image, the program's stdout and stderr), and fastrt
// run there with its address space limited unless sanitized.
class SizeRun {
  public:
    SizeRun() {
        static int counter = 0;
        dir_ = fs::temp_directory_path() /
               ("fastrt_sizes_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "out");
    }
    ~SizeRun() { fs::remove_all(dir_); }
    SizeRun(const SizeRun&) = delete;
    SizeRun& operator=(const SizeRun&) = delete;

    const fs::path& dir() const { return dir_; }

    int run(const std::string& args, std::uint64_t address_space = kGiBytes) const {
        const std::string limit =
            kSanitized ? "" : "ulimit -v " + std::to_string(address_space / 1024) + " && ";
        const std::string cmd = "cd " + shell_quoted(dir_.string()) + " && " + limit +
                                shell_quoted(FASTRT_BINARY) + " " + args + " -o " +
                                shell_quoted((dir_ / "out" / "o.png").string()) + " >" +
                                shell_quoted((dir_ / "stdout").string()) + " 2>" +
                                shell_quoted((dir_ / "stderr").string());
        return std::system(cmd.c_str());
    }

    std::string err() const { return slurp(dir_ / "stderr"); }

    void expect_one_line(int status, int code, const std::string& message) const {
        ASSERT_TRUE(WIFEXITED(status)) << "status " << status;
        EXPECT_EQ(WEXITSTATUS(status), code);
        const std::string text = err();
        EXPECT_EQ(text, message + "\n");
        EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text.substr(0, 2000);
        EXPECT_EQ(slurp(dir_ / "stdout"), "");
        EXPECT_TRUE(fs::is_empty(dir_ / "out")) << "left a file in the output folder";
    }

  private:
    fs::path dir_;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

class InputSizeCase : public ::testing::TestWithParam<const SizeCase*> {};

TEST_P(InputSizeCase, RefusedWithOneLineFastInBoundedMemory) {
    const SizeCase& c = *GetParam();
    const SizeRun r;
    c.setup(r.dir());
    const auto t0 = std::chrono::steady_clock::now();
    const int status = r.run(c.args);
    const double seconds = seconds_since(t0);
    r.expect_one_line(status, c.exit_code, c.message);
    // Wall time on a shared machine: each case costs at most 0.15 s of CPU; before the fixes the
    // slowest took 18 s, so 2 s still tells the two apart.
    EXPECT_LT(seconds, 2.0 * time_scale());
}

std::vector<const SizeCase*> case_pointers() {
    std::vector<const SizeCase*> out;
    for (const SizeCase& c : size_cases()) out.push_back(&c);
    return out;
}

std::string case_name(const ::testing::TestParamInfo<const SizeCase*>& param) {
    return param.param->name;
}

INSTANTIATE_TEST_SUITE_P(Input, InputSizeCase, ::testing::ValuesIn(case_pointers()), case_name);

// A legal scene of 80,000 materials, each named by one sphere: lookups by name, not by search.
std::string many_materials_scene(int n, const std::string& last_ref) {
    std::string materials;
    std::string objects;
    for (int i = 0; i < n; ++i) {
        const std::string name = "material_" + std::to_string(i);
        materials += (i ? ", \"" : "\"") + name + "\": {\"diffuse\": [0.5, 0.5, 0.5]}";
        objects += (i ? ", " : "") + std::string("{\"type\": \"sphere\", \"center\": [") +
                   std::to_string(i % 100) + ", " + std::to_string(i / 100) +
                   ", 50], \"radius\": 0.25, \"material\": \"" + (i + 1 == n ? last_ref : name) +
                   "\"}";
    }
    return "{\"image\": {\"width\": 4, \"height\": 4}, \"materials\": {" + materials +
           "}, \"objects\": [" + objects + "]}";
}

TEST(ManyNamesCli, EightyThousandMaterialsLoadInSeconds) {
    const SizeRun r;
    write_file(r.dir() / "many.json", many_materials_scene(80000, "material_79999"));
    const auto t0 = std::chrono::steady_clock::now();
    const int status = r.run("many.json --quiet --threads 1", 4 * kGiBytes);
    const double seconds = seconds_since(t0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << r.err();
    EXPECT_TRUE(fs::exists(r.dir() / "out" / "o.png"));
    EXPECT_LT(seconds, 5.0 * time_scale());
}

TEST(ManyNamesCli, EightyThousandTachyonTexturesLoadInSeconds) {
    const SizeRun r;
    std::string text = kTachyonHead;
    for (int i = 0; i < 80000; ++i) {
        const std::string name = "tex" + std::to_string(i);
        text += "TEXDEF " + name + " AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 0 OPACITY 1 COLOR " +
                std::to_string((i % 97) / 97.0) + " 0 0 TEXFUNC 0\nSPHERE CENTER " +
                std::to_string(i % 100) + " " + std::to_string(i / 100) + " 50 RAD 0.25 " + name +
                "\n";
    }
    write_file(r.dir() / "many.dat", text + "END_SCENE\n");
    const auto t0 = std::chrono::steady_clock::now();
    const int status = r.run("many.dat --quiet --threads 1 --width 4 --height 4", 4 * kGiBytes);
    const double seconds = seconds_since(t0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << r.err();
    EXPECT_LT(seconds, 5.0 * time_scale());
}

TEST(ManyNamesCli, TypoAmongEightyThousandMaterialsIsSuggestedFast) {
    const SizeRun r;
    write_file(r.dir() / "many.json", many_materials_scene(80000, "materail_79999"));
    const auto t0 = std::chrono::steady_clock::now();
    const int status = r.run("many.json");
    const double seconds = seconds_since(t0);
    r.expect_one_line(status, 2,
                      "many.json: objects[79999].material: unknown material \"materail_79999\"; "
                      "did you mean \"material_79999\"?");
    EXPECT_LT(seconds, 5.0 * time_scale());
}

// Running out of memory: while reading an input it is that input's error (exit 2, its name);
// during the render of a valid scene it is exit 1 and says so. Needs a limited address space,
// so not in sanitizer builds.
TEST(OutOfMemoryCli, OutOfMemoryDecodingAReferenceNamesItWithExit2) {
    if (kSanitized) GTEST_SKIP() << "sanitizers need more address space than the limit";
    const SizeRun r;
    // Large enough a file for its header (an IDAT of 40,000 bytes), so decoding starts.
    const std::string png = png_claiming(16384, 16384);
    const std::size_t iend = png.size() - 12;
    write_file(
        r.dir() / "ref.png",
        png.substr(0, iend) + png_chunk("IDAT", std::string(40000, '\0')) + png.substr(iend));
    const int status = r.run("--width 16384 --height 16384 --reference ref.png");
    r.expect_one_line(status, 2, "ref.png: out of memory decoding a 16384x16384 image");
}

// Within its size limit, a sparse 3 GiB Tachyon file (top level or INCLUDE) cannot even be
// buffered in a 1 GiB address space: the file's error, not an internal one.
TEST(OutOfMemoryCli, OutOfMemoryBufferingATachyonFileNamesIt) {
    if (kSanitized) GTEST_SKIP() << "sanitizers need more address space than the limit";
    const SizeRun r;
    write_sparse(r.dir() / "big.dat", 3 * kGiBytes);
    const int status = r.run("big.dat");
    r.expect_one_line(status, 2, "big.dat: out of memory reading it (3221225472 bytes)");
}

TEST(OutOfMemoryCli, OutOfMemoryBufferingAnIncludeNamesIt) {
    if (kSanitized) GTEST_SKIP() << "sanitizers need more address space than the limit";
    const SizeRun r;
    write_sparse(r.dir() / "big.inc", 3 * kGiBytes);
    write_file(r.dir() / "s.dat", kTachyonHead + "INCLUDE big.inc\nEND_SCENE\n");
    const int status = r.run("s.dat");
    r.expect_one_line(status, 2,
                      "s.dat:3:9: INCLUDE 'big.inc': out of memory reading it (3221225472 bytes)");
}

TEST(OutOfMemoryCli, OutOfMemoryRenderingAValidSceneIsExit1) {
    if (kSanitized) GTEST_SKIP() << "sanitizers need more address space than the limit";
    const SizeRun r;
    const int status = r.run("--width 16384 --height 16384 --threads 1 --exr out/o.exr --quiet");
    r.expect_one_line(status, 1,
                      "fastrt: out of memory while rendering (the scene is valid but too big for "
                      "the memory this process may use)");
}

// The banded distance agrees with the full one wherever it is within the limit.
std::size_t full_osa(const std::string& a, const std::string& b) {
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        for (std::size_t j = 1; j <= b.size(); ++j) {
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1,
                                d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
            }
        }
    }
    return d[a.size()][b.size()];
}

TEST(NearestName, SuggestsExactlyWhatTheFullDistanceAllows) {
    std::mt19937 rng(18);
    const auto word = [&rng](std::size_t n) {
        std::string s;
        for (std::size_t i = 0; i < n; ++i) s += static_cast<char>('a' + rng() % 3);
        return s;
    };
    for (int trial = 0; trial < 3000; ++trial) {
        const std::string a = word(rng() % 9);
        const std::string b = word(rng() % 9);
        const std::size_t limit = std::min<std::size_t>(3, std::max<std::size_t>(1, b.size() / 2));
        const bool near = full_osa(a, b) <= limit;
        EXPECT_EQ(nearest_name(a, {b}).has_value(), near) << a << " / " << b;
    }
    EXPECT_EQ(nearest_name("sphre", {"plane", "sphere"}), std::optional<std::string>("sphere"));
    EXPECT_EQ(nearest_name("hpsere", {"sphere"}), std::optional<std::string>("sphere"));
    EXPECT_FALSE(nearest_name(long_name(65), {long_name(65)}).has_value());
}

}  // namespace
}  // namespace fastrt
