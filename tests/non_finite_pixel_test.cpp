// A pixel that is NaN or infinite never reaches an output: the scene's value limits keep every
// rendered pixel finite (value_limits_render_test.cpp), so one arriving at the FrameJob is an
// internal error, not something to clamp; one in a checkpoint makes the checkpoint bad input
// (docs/robustness.md, class 4).
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "common/codec/checkpoint.h"
#include "master/frame_job.h"
#include "temp_folder_test.h"

namespace fastrt {
namespace {

constexpr int kWidth = 4;
constexpr int kHeight = 4;

TileResult tile_with(Vec3 pixel) {
    TileResult r;
    r.tile = Tile{0, 0, kWidth, 2};
    r.pixels.assign(static_cast<std::size_t>(kWidth) * 2, Vec3(0.5f));
    r.refined.assign(r.pixels.size(), 0);
    r.pixels[5] = pixel;  // (1, 1)
    return r;
}

FrameJobOptions quiet() {
    FrameJobOptions o;
    o.progress = false;
    return o;
}

struct NonFinite {
    const char* name;
    Vec3 pixel;
};

class NonFinitePixel : public ::testing::TestWithParam<NonFinite> {};

TEST_P(NonFinitePixel, IsAnInternalErrorAtTheFrame) {
    FrameJob job(kWidth, kHeight, 1, "b", quiet());
    try {
        job.accept(tile_with(GetParam().pixel));
        FAIL() << "accepted " << GetParam().name;
    } catch (const std::logic_error& e) {
        EXPECT_EQ(std::string(e.what()), "rendered pixel (1, 1) is not finite");
    }
    EXPECT_EQ(job.done_tiles(), 0u);
}

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

INSTANTIATE_TEST_SUITE_P(Value, NonFinitePixel,
                         ::testing::Values(NonFinite{"PlusInf", Vec3(kInf, 0, 0)},
                                           NonFinite{"MinusInf", Vec3(0, -kInf, 0)},
                                           NonFinite{"NaN", Vec3(0, 0, kNan)}),
                         [](const ::testing::TestParamInfo<NonFinite>& p) {
                             return std::string(p.param.name);
                         });

TEST(NonFinitePixelFrame, FiniteExtremesAreAccepted) {
    FrameJob job(kWidth, kHeight, 1, "b", quiet());
    job.accept(tile_with(Vec3(std::numeric_limits<float>::max())));
    EXPECT_EQ(job.done_tiles(), 1u);
}

class NonFiniteCheckpoint : public testing::TempFolderTest {
  protected:
    NonFiniteCheckpoint() : TempFolderTest("fastrt_nonfinite_") {}
};

TEST_F(NonFiniteCheckpoint, IsRefusedOnResume) {
    const std::string path = file("c.ckpt");
    {
        CheckpointWriter w = CheckpointWriter::create(path, 7, kWidth, kHeight, "b");
        w.append(tile_with(Vec3(kInf)));
    }
    FrameJobOptions o = quiet();
    o.checkpoint_path = path;
    o.resume = true;
    try {
        FrameJob job(kWidth, kHeight, 7, "b", o);
        FAIL() << "resumed a checkpoint with an infinite pixel";
    } catch (const CheckpointError& e) {
        EXPECT_EQ(std::string(e.what()), path + ": pixel (1, 1) is not finite");
    }
}

}  // namespace
}  // namespace fastrt
