// Numbers printed in seed 003 (Lee & Lee 1998) that the code needs: the cutting
// conditions of Table 1 and the LMS A coefficients of Table 4; and synthetic tests
// over Table 1 for studies and benchmarks that need the paper's 74-test size (the
// paper prints only 18 of its 74 tests).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "cutting/lms.h"
#include "cutting/test_data.h"

namespace cl::cutting::lee1998 {

// Table 4 as printed (SI: K_T in N/m^2 from RD, AD, f in m, f per tooth).
extern const std::array<double, 10> kTable4A;  // a_0 .. a_9 (K_T)
extern const std::array<double, 10> kTable4B;  // b_0 .. b_9 (K_R)

// Table 4 converted to our units (mm, mm/tooth, K_T in N/mm^2): a term of degree
// g gets a factor 1e-3^g, K_T a further 1e-6.
LmsModel table4Model();

// Table 1: diameters 16/20 mm, radial depth 2-10 mm, axial depth 12/20 mm, feed
// 67/85/120 mm/min, spindle 480/600/900 rpm; 2 flutes, down milling (180 conditions).
std::vector<CuttingConditions> table1Conditions();

// `count` tests on Table 1 conditions that are not among `published` (same D, RD,
// AD, feed and rpm), drawn in a seeded order, with the average forces the model
// predicts (tests where it predicts K_T <= 0 or K_R < 0 are skipped). Ids "s1", ...
std::vector<CuttingTest> syntheticTests(const CoefficientModel& truth, const std::vector<CuttingTest>& published,
                                        int count, std::uint64_t seed);

}  // namespace cl::cutting::lee1998
