// romie check and romie merge as CI runs them: a process per scenario, a line each and the
// totals, exit codes, JUnit read back, shards that merge into the unsharded result, --repeat,
// and a child that is killed.
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>

#include "temp_files.h"
#include "tools/romie_process.h"

namespace {

namespace fs = std::filesystem;
using romie::testing::read_file;
using romie::testing::TempDir;

using Result = romie::testing::RomieResult;
using romie::testing::romie;

// a bundled scenario copied into `dir` with its paths made absolute, `edit` appended
std::string scenario(const TempDir& dir, const std::string& name, const std::string& edit = "", const std::string& as = "") {
  const std::string src = ROMIE_SOURCE_DIR "/scenarios/";
  std::string text = read_file(src + name + ".yaml");
  for (std::size_t at; (at = text.find("../")) != std::string::npos;) text.replace(at, 3, ROMIE_SOURCE_DIR "/");
  const std::string sites = name + ".sites.csv";
  if (text.find(" " + sites) != std::string::npos) text.replace(text.find(" " + sites), sites.size() + 1, " " + src + sites);
  if (!as.empty()) text.replace(text.find("name: " + name), 6 + name.size(), "name: " + as);
  return dir.write("scenarios/" + (as.empty() ? name : as) + ".yaml", text + edit);
}

// every testcase of a JUnit file as "suite/case: failure|error message" (times and paths aside)
std::vector<std::string> testcases(const std::string& junit_path) {
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_file(junit_path.c_str())) << junit_path;
  std::vector<std::string> out;
  for (pugi::xml_node s : doc.child("testsuites").children("testsuite"))
    for (pugi::xml_node c : s.children("testcase")) {
      std::string line = std::string(s.attribute("name").value()) + "/" + c.attribute("name").value() + ":";
      if (c.child("failure")) line += " failure " + std::string(c.child("failure").attribute("message").value());
      if (c.child("error")) line += " error " + std::string(c.child("error").attribute("message").value());
      out.push_back(line);
    }
  return out;
}

TEST(CliCheck, RunsEachScenarioPrintsALineEachAndWritesJunit) {
  TempDir dir;
  scenario(dir, "wall-detour");
  scenario(dir, "blocked-site");
  dir.write("scenarios/bad.yaml", "name: bad\nworld: nowhere.yaml\n");
  const Result r = romie("check " + dir.path("scenarios") + " --out " + dir.path("out") + " --junit " + dir.path("j.xml") + " --jobs 2", dir, "c");
  EXPECT_EQ(r.code, 2) << r.out << r.err;  // a bad scenario is bad input; the others still ran
  EXPECT_NE(r.out.find("PASS  wall-detour "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("PASS  blocked-site           5/6 drilled, 1 skipped, 0 collisions, sim 483.1 s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ERROR bad"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bad.yaml:2: world: nowhere.yaml: cannot open"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n2 passed, 0 failed, 1 error\n"), std::string::npos) << r.out;
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file(dir.path("j.xml").c_str()));
  const pugi::xml_node all = doc.child("testsuites");
  EXPECT_EQ(all.attribute("errors").as_int(), 1);
  EXPECT_EQ(all.attribute("failures").as_int(), 0);
  int suites = 0;
  for (pugi::xml_node s : all.children("testsuite")) {
    ++suites;
    const std::string run = s.child("properties").find_child_by_attribute("property", "name", "run_directory").attribute("value").value();
    if (std::string(s.attribute("name").value()) != "bad") {
      EXPECT_TRUE(fs::exists(run + "/metrics.json")) << run;
    }
  }
  EXPECT_EQ(suites, 3);
  const std::vector<std::string> cases = testcases(dir.path("j.xml"));
  EXPECT_NE(std::find(cases.begin(), cases.end(), "blocked-site/site.3:"), cases.end());
  EXPECT_NE(std::find(cases.begin(), cases.end(), "wall-detour/drill_stops:"), cases.end());
  // the suite's report: a row per scenario, linked to its run's report, the error in words
  const std::string html = read_file(dir.path("out/report.html"));
  for (const char* name : {">wall-detour</a>", ">blocked-site</a>", "<td>bad<br>", "bad_input: ", "nowhere.yaml: cannot open file",
                           "2 passed, 0 failed, 1 error (exit code 2)", "href=\"blocked-site/report.html\""})
    EXPECT_NE(html.find(name), std::string::npos) << name;
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_NE(html.find("ran without frames"), std::string::npos);  // romie check without --render
  const std::string md = read_file(dir.path("out/summary.md"));
  EXPECT_NE(md.find("| blocked-site | PASS | 5/6 | 1 | 0 | 483.1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| bad | **ERROR** | - | - | - | - | bad_input: "), std::string::npos) << md;
}

TEST(CliCheck, AnUnmetExpectationFailsTheGateWithItsBoundAndValue) {
  TempDir dir;
  const std::string s = scenario(dir, "wall-detour", "", "");
  std::string text = read_file(s);
  text.replace(text.find("drill_stops: {eq: 2}"), 20, "drill_stops: {eq: 3}");
  dir.write("scenarios/wall-detour.yaml", text);
  const Result r = romie("check " + s + " --out " + dir.path("out") + " --junit " + dir.path("j.xml"), dir, "c");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("FAIL  wall-detour"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("FAIL drill_stops: expected == 3, got 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0 passed, 1 failed\n"), std::string::npos) << r.out;
  EXPECT_NE(read_file(dir.path("out/summary.md")).find("| wall-detour | **FAIL** | 2/2 | 0 | 0 | 137.2 | drill_stops: expected == 3, got 2 |"), std::string::npos)
      << read_file(dir.path("out/summary.md"));
  const std::vector<std::string> cases = testcases(dir.path("j.xml"));
  EXPECT_NE(std::find(cases.begin(), cases.end(), "wall-detour/drill_stops: failure expected == 3, got 2"), cases.end());
}

TEST(CliCheck, ShardsSplitTheListAndMergeIntoTheUnshardedResult) {
  TempDir dir;
  scenario(dir, "wall-detour");
  scenario(dir, "blocked-site");
  scenario(dir, "corridor");
  // a failing one too, so failures merge as well as passes
  scenario(dir, "wall-detour", "", "wall-detour-strict");
  std::string strict = read_file(dir.path("scenarios/wall-detour-strict.yaml"));
  strict.replace(strict.find("distance_driven_m: {min: 25}"), 28, "distance_driven_m: {max: 20}");  // the wall makes it 32 m
  dir.write("scenarios/wall-detour-strict.yaml", strict);
  const std::string list = dir.path("scenarios");
  std::vector<std::string> names;
  for (const char* shard : {"1/2", "2/2"}) {
    const Result l = romie("check " + list + " --list --json --shard " + shard, dir, "l");
    ASSERT_EQ(l.code, 0) << l.err;
    for (const auto& s : nlohmann::json::parse(l.out)) names.push_back(s["name"]);
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"blocked-site", "corridor", "wall-detour", "wall-detour-strict"}));  // all, none twice

  const Result whole = romie("check " + list + " --out " + dir.path("whole") + " --junit " + dir.path("whole.xml"), dir, "w");
  EXPECT_EQ(whole.code, 1) << whole.out << whole.err;
  for (const char* k : {"1", "2"})
    romie("check " + list + " --shard " + std::string(k) + "/2 --out " + dir.path(std::string("shard") + k), dir, std::string("s") + k);
  const Result merged = romie("merge " + dir.path("shard1") + " " + dir.path("shard2") + " --junit " + dir.path("merged.xml") + " --out " +
                                  dir.path("merged"),
                              dir, "m");
  EXPECT_EQ(merged.code, 1) << merged.out << merged.err;
  EXPECT_NE(merged.out.find("3 passed, 1 failed\n"), std::string::npos) << merged.out;
  const std::vector<std::string> a = testcases(dir.path("whole.xml")), b = testcases(dir.path("merged.xml"));
  EXPECT_GT(a.size(), 20u);
  EXPECT_EQ(a, b);
  EXPECT_TRUE(fs::exists(dir.path("merged/check.json")));
  // the merged suite report holds what the unsharded one does, each run linked where its shard put it
  EXPECT_EQ(read_file(dir.path("merged/summary.md")), read_file(dir.path("whole/summary.md")));
  const std::string html = read_file(dir.path("merged/report.html"));
  EXPECT_NE(html.find("href=\"../shard"), std::string::npos);
  EXPECT_NE(html.find("wall-detour-strict</a>"), std::string::npos);

  // a shard twice is refused; a shard alone names what no shard ran
  const Result twice = romie("merge " + dir.path("shard1") + " " + dir.path("shard1"), dir, "t");
  EXPECT_EQ(twice.code, 2);
  EXPECT_NE(twice.err.find("overlapping shards"), std::string::npos) << twice.err;
  const Result half = romie("merge " + dir.path("shard1"), dir, "h");
  EXPECT_EQ(half.code, 3);
  EXPECT_NE(half.out.find("not_run: no shard's results hold it"), std::string::npos) << half.out;
  EXPECT_NE(half.out.find(", 2 errors"), std::string::npos) << half.out;
}

TEST(CliCheck, RepeatRunsTwiceAndFindsTheSameRecords) {
  TempDir dir;
  const Result r = romie("check " + scenario(dir, "wall-detour") + " --repeat 2 --out " + dir.path("out") + " --junit " + dir.path("j.xml"),
                         dir, "r");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_TRUE(fs::exists(dir.path("out/wall-detour@2/events.jsonl")));
  const std::vector<std::string> cases = testcases(dir.path("j.xml"));
  EXPECT_NE(std::find(cases.begin(), cases.end(), "wall-detour/repeat:"), cases.end());
}

TEST(CliCheck, UsageMistakesAreBadInput) {
  TempDir dir;
  const std::string s = scenario(dir, "wall-detour");
  EXPECT_EQ(romie("check " + s + " --shard 3/2", dir, "a").code, 2);
  EXPECT_EQ(romie("check " + s + " --shard x", dir, "b").code, 2);
  EXPECT_EQ(romie("check " + dir.path("nowhere"), dir, "c").code, 2);
  dir.write("busy/notes.txt", "mine");
  const Result busy = romie("check " + s + " --out " + dir.path("busy"), dir, "d");
  EXPECT_EQ(busy.code, 2);
  EXPECT_NE(busy.err.find("not a romie check folder"), std::string::npos) << busy.err;
  scenario(dir, "wall-detour", "", "again");
  std::string same = read_file(dir.path("scenarios/again.yaml"));
  same.replace(same.find("name: again"), 11, "name: wall-detour");
  dir.write("scenarios/again.yaml", same);
  const Result twins = romie("check " + dir.path("scenarios"), dir, "e");
  EXPECT_EQ(twins.code, 2);
  EXPECT_NE(twins.err.find("their run directories would collide"), std::string::npos) << twins.err;
}

// the pid of a running `romie run` whose command line holds `needle`, or -1
pid_t find_run(const std::string& needle) {
  for (const fs::directory_entry& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = read_file(e.path().string() + "/cmdline");
    std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
    if (cmdline.find(" run ") != std::string::npos && cmdline.find(needle) != std::string::npos) return std::stoi(name);
  }
  return -1;
}

// runs the check of wall-detour and ity-20-open and sends `sig` to ity-20-open's child once it runs
Result check_with_signal_to_child(const TempDir& dir, int sig) {
  scenario(dir, "wall-detour");
  scenario(dir, "ity-20-open");  // about a minute: long enough to be found running
  Result r;
  std::thread check([&] { r = romie("check " + dir.path("scenarios") + " --jobs 2 --out " + dir.path("out") + " --junit " + dir.path("j.xml"), dir, "k"); });
  pid_t child = -1;
  for (int i = 0; i < 600 && child < 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    child = find_run(dir.path("out") + "/ity-20-open");
  }
  EXPECT_GT(child, 0);
  // wait until it catches SIGTERM (SigCgt's bit 15), or the signal might come before romie run's handler
  for (int i = 0; i < 200 && child > 0; ++i) {
    const std::string status = read_file("/proc/" + std::to_string(child) + "/status");
    const std::size_t at = status.find("SigCgt:");
    if (at != std::string::npos && (std::stoull(status.substr(at + 7), nullptr, 16) >> (SIGTERM - 1) & 1)) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (child > 0) kill(child, sig);
  check.join();
  return r;
}

TEST(CliCheck, AChildThatCrashesIsThatScenariosErrorAndTheOthersStillRun) {
  TempDir dir;
  // SIGKILL, as the kernel's OOM killer ends a run: no handler (ASan's catches SIGSEGV) changes it
  const Result r = check_with_signal_to_child(dir, SIGKILL);
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  EXPECT_NE(r.out.find("PASS  wall-detour"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ERROR ity-20-open            crashed: romie run killed by signal 9"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 passed, 0 failed, 1 error"), std::string::npos) << r.out;
  const std::vector<std::string> cases = testcases(dir.path("j.xml"));
  ASSERT_FALSE(cases.empty());
  EXPECT_EQ(cases[0].rfind("ity-20-open/run: error romie run killed by signal 9", 0), 0u) << cases[0];
}

TEST(CliCheck, AChildStoppedBySigtermDidNotRunRatherThanFail) {
  TempDir dir;
  const Result r = check_with_signal_to_child(dir, SIGTERM);  // as a CI job's timeout stops it
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  EXPECT_NE(r.out.find("ERROR ity-20-open            not_run: interrupted (SIGINT or SIGTERM) at simulated t "), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir.path("out/ity-20-open/metrics.json")));  // the run directory says how far it got
}

}  // namespace
