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

inline std::string slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The parameter's file name as a test name: "bad_number.dat" -> "bad_number_dat".
inline std::string bad_input_test_name(const ::testing::TestParamInfo<BadInput>& info) {
    std::string name = info.param.file;
    for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    }
    return name;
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
