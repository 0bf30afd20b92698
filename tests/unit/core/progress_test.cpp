#include <gtest/gtest.h>

#include <sstream>
#include <thread>

#include <sylva/core/progress.hpp>

using namespace sylva;

TEST(Progress, LinesModePrintsAFinalLine) {
  std::ostringstream out;
  {
    Progress p("rays", 1000, "rays", ProgressMode::Lines, &out);
    p.add(400);
    p.add(600);
  }
  const std::string s = out.str();
  EXPECT_NE(s.find("rays: 100% (1000/1000 rays)"), std::string::npos) << s;
  EXPECT_NE(s.find("took"), std::string::npos) << s;
}

TEST(Progress, LinesModeReportsPeriodically) {
  std::ostringstream out;
  Progress p("work", 100, "items", ProgressMode::Lines, &out);
  p.set_line_interval(0.01);
  p.add(10);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  p.add(10);
  EXPECT_NE(out.str().find("work: 20% (20/100 items)"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("left"), std::string::npos);
}

TEST(Progress, BarModeDrawsABarWithRateAndEta) {
  std::ostringstream out;
  {
    Progress p("solve", 10, "steps", ProgressMode::Bar, &out);
    std::this_thread::sleep_for(std::chrono::milliseconds(120));
    p.add(5);
  }
  const std::string s = out.str();
  EXPECT_NE(s.find("\rsolve [###############               ]  50%"), std::string::npos) << s;
  EXPECT_NE(s.find("ETA"), std::string::npos) << s;
  EXPECT_EQ(s.back(), '\n');
}

TEST(Progress, QuietPrintsNothing) {
  std::ostringstream out;
  {
    Progress p("x", 10, "items", ProgressMode::Quiet, &out);
    p.add(10);
  }
  EXPECT_TRUE(out.str().empty());
}

TEST(Progress, DefaultModeQuietSilencesAuto) {
  std::ostringstream out;
  Progress::set_default_mode(ProgressMode::Quiet);
  {
    Progress p("x", 10, "items", ProgressMode::Auto, &out);
    p.add(10);
  }
  Progress::set_default_mode(ProgressMode::Auto);
  EXPECT_TRUE(out.str().empty());
}

TEST(Progress, HumanAndClock) {
  EXPECT_EQ(Progress::human(999), "999");
  // Rates below one per second keep their digits: a slow iteration is not "0 orders/s".
  EXPECT_EQ(Progress::human(0.63), "0.63");
  EXPECT_EQ(Progress::human(1.64), "1.6");
  EXPECT_EQ(Progress::human(42.4), "42");
  EXPECT_EQ(Progress::human(0), "0");
  EXPECT_EQ(Progress::human(1234), "1.23k");
  EXPECT_EQ(Progress::human(56'700'000), "56.7M");
  EXPECT_EQ(Progress::clock(7), "0:07");
  EXPECT_EQ(Progress::clock(3723), "1:02:03");
}
