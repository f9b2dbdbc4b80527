// Numbers printed in seed 003 that the tests compare against.
#pragma once

#include <array>

namespace cl::cutting::testing {

// Table 5: test number, K_T (x 1e10 N/m^2) experiment and calculated (LMS A),
// K_R experiment and calculated.
struct Table5Row {
  int test;
  double ktExp, ktCalc, krExp, krCalc;
};
inline constexpr std::array<Table5Row, 14> kTable5 = {{
    {1, 0.4047, 0.5324, 0.5076, 0.4589},  {2, 0.3833, 0.5211, 0.3593, 0.4566},
    {11, 0.3572, 0.4110, 0.3949, 0.4387}, {12, 0.3464, 0.4194, 0.3847, 0.4245},
    {25, 0.3991, 0.4139, 0.5054, 0.4536}, {26, 0.3231, 0.4067, 0.4136, 0.5064},
    {37, 0.3274, 0.4945, 0.7493, 0.5563}, {38, 0.4529, 0.5233, 0.4630, 0.3782},
    {39, 0.6056, 0.5011, 0.3512, 0.4230}, {48, 0.6156, 0.4681, 0.4695, 0.4284},
    {49, 0.6080, 0.4624, 0.4701, 0.4654}, {62, 0.5984, 0.4957, 0.5429, 0.4574},
    {63, 0.6119, 0.5018, 0.5411, 0.4600}, {74, 0.8107, 0.5529, 0.5562, 0.4468},
}};

// Table 6: the calculated average forces (from Table 5's calculated coefficients).
struct Table6Row {
  int test;
  double fxExp, fxCalc, fyExp, fyCalc;
};
inline constexpr std::array<Table6Row, 14> kTable6 = {{
    {1, 294.2, 400.3, 409.4, 513.1},    {2, 457.5, 551.7, 763.7, 1124.},
    {11, 576.9, 628.6, 1035., 1234.},   {12, 577.2, 641.8, 1584., 1968.},
    {25, 141.7, 167.7, 557.9, 560.4},   {26, 102.1, 75.0, 578.2, 761.8},
    {37, -254.4, -133.2, 1154., 1629.}, {38, 171.6, 208.0, 199.3, 209.0},
    {39, 389.8, 301.1, 542.5, 479.5},   {48, 447.6, 354.9, 778.4, 571.0},
    {49, 480.5, 368.4, 1221., 925.5},   {62, 435.7, 420.6, 1328., 1037.},
    {63, 353.4, 374.7, 1841., 1440.},   {74, 231.0, 371.6, 3888., 2515.},
}};

// 1e10 N/m^2 in N/mm^2.
inline constexpr double kTableKtUnit = 1e4;

}  // namespace cl::cutting::testing
