// The contour-controller table and the parameters each controller declares.
#include <gtest/gtest.h>

#include <algorithm>

#include "control/contour_controller.h"
#include "util/error.h"

using namespace cl;

TEST(ContourTable, HasNoneCccVgcccCec) {
  std::vector<std::string> types;
  for (const auto* d : contourControllerDescs()) types.push_back(d->type);
  for (const char* t : {"none", "ccc", "vgccc", "cec"})
    EXPECT_NE(std::find(types.begin(), types.end(), t), types.end()) << t;
  EXPECT_EQ(types.front(), "none");
}

TEST(ContourTable, CecDefaultsAreSeed002s) {
  const ModelDesc* d = findModel(contourControllerDescs(), "cec");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->find("kp")->def, 7.0);
  EXPECT_EQ(d->find("ki")->def, 50.0);
  EXPECT_EQ(d->find("kd")->def, 0.5);
  EXPECT_EQ(d->find("inject")->defText, "output");
  EXPECT_EQ(d->find("signed")->def, 0.0);  // the magnitude, as printed
}

TEST(ContourTable, CrossCoupledControllersFeedTheAxisErrorsByDefault) {
  for (const char* t : {"ccc", "vgccc"}) {
    const ModelDesc* d = findModel(contourControllerDescs(), t);
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->find("inject")->defText, "error") << t;
    EXPECT_EQ(d->find("inject")->choices, (std::vector<std::string>{"error", "output"}));
    EXPECT_EQ(d->find("gain")->def, 1.0);
    EXPECT_EQ(d->find("kp")->def, 1.0);
    EXPECT_EQ(d->find("ki")->def, 0.0);
    EXPECT_EQ(d->find("kd")->def, 0.0);
  }
}

TEST(ContourTable, GainsAreTunableOnALogScale) {
  for (const char* t : {"ccc", "vgccc", "cec"}) {
    const ModelDesc* d = findModel(contourControllerDescs(), t);
    for (const char* k : {"kp", "ki", "kd"}) {
      const ParamDesc* p = d->find(k);
      ASSERT_NE(p, nullptr) << t << "." << k;
      EXPECT_TRUE(p->logScale && p->tunable) << t << "." << k;
      EXPECT_FALSE(p->doc.empty());
    }
  }
}

TEST(ContourTable, EveryControllerNeedsAnEstimateButNone) {
  for (const auto& e : contourControllerTable()) {
    auto c = e.make(defaultValues(*e.desc));
    EXPECT_EQ(c->type(), e.desc->type);
    const bool estimated = e.desc->type == "ccc" || e.desc->type == "vgccc" || e.desc->type == "cec";
    if (e.desc->type == "none" || estimated) {
      EXPECT_EQ(c->needsEstimate(), estimated) << e.desc->type;
    }
  }
}
