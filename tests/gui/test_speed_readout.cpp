// The edge-speed readout (the status panel's "da/dt = ... c1  <regime>"): a
// speed that rounds to zero at the shown precision reads "standing", printed
// as 0.0000 and never as "-0.0000 receding" (seen in an r-z run whose contact
// radius had stopped); a speed that shows as negative reads "receding"; any
// other the regime of classify_speed against cR, c2, c1.

#include <cmath>

#include <gtest/gtest.h>

#include "indentlab/analytic.hpp"
#include "indentlab/gui/speed_gauge.hpp"

namespace {

using indentlab::gui::speed_readout;

TEST(SpeedReadout, ATinyNegativeSpeedIsStandingNotMinusZero) {
  for (double a : {-4.9e-5, -1e-9, -0.0, 0.0, 1e-9, 4.9e-5}) {
    const auto r = speed_readout(a, 0.3, 4);
    EXPECT_EQ(r.number.toStdString(), "0.0000") << a;
    EXPECT_EQ(r.word.toStdString(), "standing") << a;
  }
  // At 2 decimals the same rule at its own precision.
  EXPECT_EQ(speed_readout(-0.004, 0.3, 2).number.toStdString(), "0.00");
  EXPECT_EQ(speed_readout(-0.004, 0.3, 2).word.toStdString(), "standing");
}

TEST(SpeedReadout, ANegativeSpeedThatShowsIsReceding) {
  const auto r = speed_readout(-5.1e-5, 0.3, 4);
  EXPECT_EQ(r.number.toStdString(), "-0.0001");
  EXPECT_EQ(r.word.toStdString(), "receding");
  EXPECT_EQ(speed_readout(-0.25, 0.3, 4).word.toStdString(), "receding");
}

TEST(SpeedReadout, PositiveSpeedsNameTheirRegime) {
  const double kappa = 0.3, cR = indentlab::analytic::rayleigh_speed(kappa);
  EXPECT_EQ(speed_readout(5.1e-5, kappa).word.toStdString(), "sub-Rayleigh");
  EXPECT_EQ(speed_readout(0.5 * cR, kappa).word.toStdString(), "sub-Rayleigh");
  EXPECT_EQ(speed_readout(0.5 * (cR + std::sqrt(kappa)), kappa).word.toStdString(), "transonic (cR..c2)");
  EXPECT_EQ(speed_readout(0.8, kappa).word.toStdString(), "transonic (c2..c1)");
  EXPECT_EQ(speed_readout(1.7, kappa).word.toStdString(), "supersonic");
  EXPECT_EQ(speed_readout(1.7, kappa).number.toStdString(), "1.7000");
}

} // namespace
