// An observer attached to a run sees every drill stop and skip, in order, with the state as it
// is then; and a run with observers is the same run as one without.
#include <cmath>

#include <gtest/gtest.h>

#include "sim/mission/mission.h"
#include "sim/mission/run_state.h"

namespace romie::sim {
namespace {

const std::string kScenarios = ROMIE_SOURCE_DIR "/scenarios";

class SiteLog final : public RunObserver {
 public:
  void on_event(const RunState& state, const Event& event) override {
    if (const auto* d = event.as<DrillStartEvent>()) log.push_back("drill_start " + std::to_string(d->site));
    if (const auto* d = event.as<DrillEndEvent>()) {
      log.push_back("drill_end " + std::to_string(d->site));
      EXPECT_EQ(state.counters.drilled, d->drill_stops);
      ASSERT_FALSE(state.sites.empty());
      EXPECT_EQ(state.sites.back().site, d->site);
    }
    if (const auto* s = event.as<SkipEvent>()) {
      log.push_back("skip " + std::to_string(s->site));
      EXPECT_EQ(state.sites.back().status, SiteStatus::Skipped);
    }
    if (event.as<MissionEndEvent>()) ended = true;
    EXPECT_EQ(&state.events.back(), &event);  // told just after it was recorded
    EXPECT_GE(event.t, last_t);
    last_t = event.t;
  }
  double period_s() const override { return 30; }
  void on_time(const RunState& state) override {
    EXPECT_GE(state.now_s(), next_s);
    EXPECT_LT(state.now_s() - next_s, 72) << "a call is late by more than a drill stop's hold";
    next_s = (std::floor(state.now_s() / 30) + 1) * 30;  // on a grid of 30 s from the start
    ++ticks;
  }
  std::vector<std::string> log;
  bool ended = false;
  double last_t = 0, next_s = 30;
  int ticks = 0;
};

TEST(RunObserver, SeesEveryDrillStopAndSkipOfBlockedSiteInOrder) {
  const Scenario s = load_scenario(kScenarios + "/blocked-site.yaml");
  SiteLog observer;
  const RunRecord with = run_mission(s, s.seed, {&observer});
  // what the run record says happened, drill by drill and skip by skip
  std::vector<std::string> expected;
  for (const SiteOutcome& o : with.sites)
    if (o.status == SiteStatus::Drilled) {
      expected.push_back("drill_start " + std::to_string(o.site));
      expected.push_back("drill_end " + std::to_string(o.site));
    } else {
      expected.push_back("skip " + std::to_string(o.site));
    }
  EXPECT_EQ(observer.log, expected);
  EXPECT_EQ(std::count(observer.log.begin(), observer.log.end(), "skip 3"), 1);
  EXPECT_EQ(std::count_if(observer.log.begin(), observer.log.end(), [](const std::string& l) { return l.rfind("drill_end", 0) == 0; }), 5);
  EXPECT_TRUE(observer.ended);
  // one tick per 30 simulated seconds of the 481 s run, give or take the drill holds' ends
  EXPECT_GE(observer.ticks, 8);
  EXPECT_LE(observer.ticks, static_cast<int>(with.metrics.time_to_complete_s / 30) + 1);
  // watching changes nothing
  const RunRecord without = run_mission(s, s.seed);
  ASSERT_EQ(with.events.size(), without.events.size());
  for (std::size_t i = 0; i < with.events.size(); ++i) EXPECT_EQ(with.events[i].to_json(), without.events[i].to_json()) << i;
  ASSERT_EQ(with.trajectory.size(), without.trajectory.size());
  EXPECT_EQ(with.trajectory.back().x, without.trajectory.back().x);
}

}  // namespace
}  // namespace romie::sim
