// One comparison for vectors in the tests, of either precision (positions are double in the
// scene model, directions and colours float): each component within `eps` of the wanted one.
#pragma once

#include <gtest/gtest.h>

namespace fastrt {

template <class Got, class Want>
void expect_vec(const Got& got, const Want& want, double eps = 1e-5) {
    EXPECT_NEAR(double(got.x), double(want.x), eps);
    EXPECT_NEAR(double(got.y), double(want.y), eps);
    EXPECT_NEAR(double(got.z), double(want.z), eps);
}

}  // namespace fastrt
