// Running the real fastrt program on a bad input file, and what every bad input must give:
// exit code 2, exactly the expected one line on stderr, nothing on stdout, no output file.
// Shared by the JSON corpus (bad_scenes_cli_test.cpp) and the Tachyon one
// (bad_tachyon_cli_test.cpp).
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "file_bytes.h"

namespace fastrt::testing {

namespace fs = std::filesystem;

struct BadInput {
    const char* file;     // in the corpus folder, passed as is with that folder as the cwd
    const char* message;  // the whole stderr, less its final newline
};

inline std::string shell_quoted(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

// The parameter's file name as a test name: "bad_number.dat" -> "bad_number_dat".
inline std::string bad_input_test_name(const ::testing::TestParamInfo<BadInput>& info) {
    std::string name = info.param.file;
    for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    }
    return name;
}

// Whether `text` is one line a terminal shows as it is: no byte below 0x20 but a final newline,
// no DEL, only well-formed UTF-8 and no C1 control (U+0080..U+009F). Written apart from
// message_text.h, so that it checks that code rather than repeats it.
inline ::testing::AssertionResult is_one_printable_line(const std::string& text) {
    const std::size_t n = !text.empty() && text.back() == '\n' ? text.size() - 1 : text.size();
    for (std::size_t i = 0; i < n;) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c < 0x20 || c == 0x7F) {
            return ::testing::AssertionFailure() << "control byte " << int(c) << " at " << i;
        }
        if (c < 0x80) {
            ++i;
            continue;
        }
        const std::size_t len = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 ? 2 : 0;
        bool ok = len != 0 && c <= 0xF4 && i + len <= n;
        for (std::size_t k = 1; ok && k < len; ++k) {
            ok = (static_cast<unsigned char>(text[i + k]) & 0xC0) == 0x80;
        }
        if (ok && len == 2 && c == 0xC2 && static_cast<unsigned char>(text[i + 1]) < 0xA0) {
            return ::testing::AssertionFailure() << "C1 control at " << i;
        }
        if (!ok) return ::testing::AssertionFailure() << "ill-formed UTF-8 at " << i;
        i += len;
    }
    return ::testing::AssertionSuccess();
}

// A fresh folder per test: out/ for the image, and the program's stdout and stderr.
class BadInputFolder : public ::testing::Test {
  protected:
    void SetUp() override {
        std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        std::replace(name.begin(), name.end(), '/', '_');
        dir_ = fs::temp_directory_path() /
               ("fastrt_badinput_" + std::to_string(::getpid()) + "_" + name);
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "out");
    }
    void TearDown() override { fs::remove_all(dir_); }

    void expect_refused_with_one_line(int status, const BadInput& bad) {
        ASSERT_TRUE(WIFEXITED(status)) << bad.file << ": status " << status;
        EXPECT_EQ(WEXITSTATUS(status), 2) << bad.file;
        const std::string err = slurp(dir_ / "stderr");
        EXPECT_EQ(err, std::string(bad.message) + "\n") << bad.file;
        EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
        EXPECT_TRUE(is_one_printable_line(err)) << bad.file;
        EXPECT_EQ(slurp(dir_ / "stdout"), "") << bad.file;
        EXPECT_TRUE(fs::is_empty(dir_ / "out")) << bad.file << " left a file in the output folder";
    }

    fs::path dir_;
};

// One bad input file per test (the corpora's TEST_P).
class BadInputCli : public BadInputFolder, public ::testing::WithParamInterface<BadInput> {
  protected:
    // fastrt `file` `extra` -o out/o.png, run in `folder`; returns std::system's status.
    int run(const fs::path& folder, const std::string& file, const std::string& extra = "") {
        const std::string cmd = "cd " + shell_quoted(folder.string()) + " && " +
                                shell_quoted(FASTRT_BINARY) + " " + shell_quoted(file) + " " +
                                extra + " -o " + shell_quoted((dir_ / "out" / "o.png").string()) +
                                " >" + shell_quoted((dir_ / "stdout").string()) + " 2>" +
                                shell_quoted((dir_ / "stderr").string());
        return std::system(cmd.c_str());
    }
};

}  // namespace fastrt::testing
