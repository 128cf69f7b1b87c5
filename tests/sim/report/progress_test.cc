// The progress line is an observer: what it prints, how often, and that the run is the same.
#include "sim/report/progress.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "sim/mission/mission.h"

namespace romie::sim {
namespace {

std::string printed(std::FILE* f) {
  std::rewind(f);
  std::string text;
  for (int c = std::fgetc(f); c != EOF; c = std::fgetc(f)) text += static_cast<char>(c);
  return text;
}

TEST(ProgressLine, OnATerminalRewritesOneLineEachSimulatedMinute) {
  const Scenario s = load_scenario(ROMIE_SOURCE_DIR "/scenarios/blocked-site.yaml");
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  ProgressLine progress("romie run blocked-site", out, true);
  const RunRecord run = run_mission(s, s.seed, {&progress});
  progress.finish();
  const std::string text = printed(out);
  std::fclose(out);
  // at most one update a simulated minute of the 481 s run, each rewriting the line in place (a
  // drill's hold moves the clock past a minute in one go: one update for it)
  const auto updates = std::count(text.begin(), text.end(), '\r');
  EXPECT_GE(updates, static_cast<long>(run.metrics.driving_time_s / 60));
  EXPECT_LE(updates, static_cast<long>(run.metrics.time_to_complete_s / 60) + 1);
  EXPECT_NE(text.find("romie run blocked-site: sites "), std::string::npos) << text;
  EXPECT_NE(text.find("/6, simulated "), std::string::npos) << text;
  EXPECT_NE(text.find("x real time, about "), std::string::npos) << text;  // once a site is done, the time left
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1);
}

TEST(ProgressLine, ElsewherePrintsPlainLinesEveryTenSimulatedMinutes) {
  ProgressLine plain("x", stderr, false);
  EXPECT_EQ(plain.period_s(), 600);
  ProgressLine terminal("x", stderr, true);
  EXPECT_EQ(terminal.period_s(), 60);
}

}  // namespace
}  // namespace romie::sim
