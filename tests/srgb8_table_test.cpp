#include "common/image/srgb8_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "common/image/image_io.h"
#include "float_bits.h"

namespace fastrt {
namespace {

// Every float from 2^-20 to 1 (1.7e8 of them; below, all codes are 0 and every 4099th float
// is tried): the table gives the formula's code to the bit. A second or two, mostly std::pow.
TEST(Srgb8Table, EveryFloatInTheCurveGetsTheFormulasCode) {
    const std::uint32_t one = 0x3f800000;
    std::uint64_t wrong = 0;
    float first_wrong = 0.0f;
    // Below 2^-20 every code is 0 by the linear segment; step through those in big strides.
    for (std::uint32_t b = 0; b <= one; b += b < 0x35800000 ? 4099 : 1) {
        const float f = testing::float_from_bits(b);
        if (srgb8_by_table(f) != srgb8_by_formula(f)) {
            if (wrong++ == 0) first_wrong = f;
        }
    }
    EXPECT_EQ(wrong, 0u) << "first at " << first_wrong;
}

TEST(Srgb8Table, OutsideTheCurveClampsAndZeroesNonFinite) {
    const float inf = std::numeric_limits<float>::infinity();
    for (float f : {-inf, -1.0f, -0.0f, 0.0f, 1.0f, 1.5f, 1e30f, inf,
                    std::numeric_limits<float>::quiet_NaN(), std::nextafter(1.0f, 2.0f)}) {
        EXPECT_EQ(srgb8_by_table(f), srgb8_by_formula(f)) << f;
    }
    EXPECT_EQ(to_srgb8(0.5f), 188);
}

}  // namespace
}  // namespace fastrt
