// romie run's frames and romie render: the frames drawn again from the records equal the live
// run's byte for byte; other cameras and times join the index; a damaged run directory is bad
// input naming its file; backends are chosen by name or refused; the report stands alone.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "temp_files.h"
#include "tools/romie_process.h"

namespace {

namespace fs = std::filesystem;
using romie::testing::read_file;
using romie::testing::TempDir;

using Result = romie::testing::RomieResult;
using romie::testing::romie;

const std::string kBlocked = ROMIE_SOURCE_DIR "/scenarios/blocked-site.yaml";

TEST(CliRender, FramesDrawnAgainFromTheRecordsEqualTheLiveRunsByteForByte) {
  TempDir dir;
  const std::string run = dir.path("run");
  ASSERT_EQ(romie("run " + kBlocked + " --quiet --out " + run, dir).code, 0);
  std::map<std::string, std::string> live;
  for (const fs::directory_entry& e : fs::directory_iterator(run + "/frames"))
    if (e.path().extension() == ".png") live[e.path().filename().string()] = read_file(e.path().string());
  ASSERT_EQ(live.size(), 8u);
  for (const auto& [name, bytes] : live) fs::remove(run + "/frames/" + name);
  const Result r = romie("render " + run, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  for (const auto& [name, bytes] : live) EXPECT_EQ(read_file(run + "/frames/" + name), bytes) << name;
  // another camera, a frame a minute: added to the index beside the run's own
  const Result f = romie("render " + run + " --camera follow --every 60", dir);
  ASSERT_EQ(f.code, 0) << f.err;
  const nlohmann::json index = nlohmann::json::parse(read_file(run + "/frames/frames.json"));
  int follow = 0;
  for (const auto& e : index) {
    EXPECT_TRUE(fs::exists(run + "/" + e["file"].get<std::string>())) << e;
    follow += e["camera"] == "follow";
  }
  EXPECT_EQ(follow, 10);  // start, 8 minutes of 481 s, end
  EXPECT_EQ(index.size(), 18u);
  // the map and lidar overlays exist only at the live run's frame times, and it says so
  EXPECT_NE(f.err.find("8 of these frames show no map or lidar overlay"), std::string::npos) << f.err;
}

TEST(CliRender, ADamagedRunDirectoryIsBadInputNamingItsFile) {
  TempDir dir;
  const std::string run = dir.path("run");
  ASSERT_EQ(romie("run " + kBlocked + " --quiet --no-render --out " + run, dir).code, 0);
  EXPECT_FALSE(fs::exists(run + "/frames"));
  EXPECT_EQ(nlohmann::json::parse(read_file(run + "/metrics.json"))["renderer"]["backend"], "none");
  EXPECT_NE(read_file(run + "/report.html").find("made without frames"), std::string::npos);
  // frames afterwards, and the report shows them
  ASSERT_EQ(romie("render " + run, dir).code, 0);
  EXPECT_EQ(read_file(run + "/report.html").find("made without frames"), std::string::npos);
  EXPECT_NE(read_file(run + "/report.html").find("<img "), std::string::npos);
  std::string traj = read_file(run + "/trajectory.csv");
  const std::size_t third = traj.find('\n', traj.find('\n', traj.find('\n') + 1) + 1);
  traj.insert(third + 1, "1.0,x,2,3\n");
  std::ofstream(run + "/trajectory.csv") << traj;
  const Result bad = romie("render " + run, dir);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("trajectory.csv:4"), std::string::npos) << bad.err;
  traj.erase(third + 1, 10);
  std::ofstream(run + "/trajectory.csv") << traj;
  ASSERT_EQ(romie("render " + run, dir).code, 0);
  // an overlay's OctoMap that is not one
  const std::string bt = run + "/overlays/000157460-map.bt";
  ASSERT_TRUE(fs::exists(bt));
  std::ofstream(bt, std::ios::trunc) << "# Octomap OcTree binary file\nid OcTree\nsize 12\nres 0.1\ndata\n\x01";
  const Result map = romie("render " + run, dir);
  EXPECT_EQ(map.code, 2);
  EXPECT_NE(map.err.find("000157460-map.bt"), std::string::npos) << map.err;
  fs::remove(run + "/scene.json");
  const Result gone = romie("render " + run, dir);
  EXPECT_EQ(gone.code, 2);
  EXPECT_NE(gone.err.find("scene.json"), std::string::npos) << gone.err;
}

TEST(CliRender, BackendsAreChosenByNameOrRefused) {
  TempDir dir;
  const Result egl = romie("run " + kBlocked + " --quiet --gl egl --out " + dir.path("egl"), dir);
  ASSERT_EQ(egl.code, 0) << egl.err;
  EXPECT_EQ(nlohmann::json::parse(read_file(dir.path("egl/metrics.json")))["renderer"]["backend"], "egl");
  EXPECT_EQ(romie("run " + kBlocked + " --gl vulkan --out " + dir.path("v"), dir).code, 2);
  EXPECT_EQ(romie("run " + kBlocked + " --gl egl --no-render --out " + dir.path("v"), dir).code, 2);
}

TEST(CliReport, EveryRunHasASelfContainedReportWithEverySectionAndFrame) {
  TempDir dir;
  const std::string run = dir.path("run");
  ASSERT_EQ(romie("run " + kBlocked + " --quiet --out " + run, dir).code, 0);
  const std::string html = read_file(run + "/report.html");
  for (const char* id : {"provenance", "metrics", "expectations", "sites", "timeline", "plots", "frames"})
    EXPECT_NE(html.find("id=\"" + std::string(id) + "\""), std::string::npos) << id;
  const nlohmann::json index = nlohmann::json::parse(read_file(run + "/frames/frames.json"));
  std::size_t imgs = 0;
  for (std::size_t at = 0; (at = html.find("<img ", at)) != std::string::npos; ++at) ++imgs;
  EXPECT_EQ(imgs, index.size());
  for (const auto& f : index) {
    std::string a = "frame-";
    for (char c : f["file"].get<std::string>()) a += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
    EXPECT_NE(html.find("id=\"" + a + "\""), std::string::npos) << a;
  }
  EXPECT_NE(html.find("romie run"), std::string::npos);              // the command that reproduces it
  EXPECT_NE(html.find("skipped site 3"), std::string::npos);          // the timeline
  EXPECT_NE(html.find("<svg"), std::string::npos);                    // plots inline
  // nothing outside the file: no URL, no script, no link but to its own anchors
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("url("), std::string::npos);
  for (std::size_t at = 0; (at = html.find("src=\"", at)) != std::string::npos; ++at) EXPECT_EQ(html.compare(at + 5, 5, "data:"), 0);
  for (std::size_t at = 0; (at = html.find("href=\"", at)) != std::string::npos; ++at) EXPECT_EQ(html[at + 6], '#');
  const std::string md = read_file(run + "/summary.md");
  EXPECT_LT(md.size(), 8192u);
  EXPECT_NE(md.find("| drill_stops | 5 |"), std::string::npos) << md;
  EXPECT_NE(md.find("- site 3: skipped"), std::string::npos) << md;
}

TEST(CliReport, SeveralRunsGiveOneComparisonAndADamagedOneNoFile) {
  TempDir dir;
  ASSERT_EQ(romie("run " + kBlocked + " --quiet --out " + dir.path("a"), dir).code, 0);
  ASSERT_EQ(romie("run " + kBlocked + " --quiet --seed 2 --out " + dir.path("b"), dir).code, 0);
  const Result r = romie("report " + dir.path("a") + " " + dir.path("b") + " --out " + dir.path("cmp.html"), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string html = read_file(dir.path("cmp.html"));
  EXPECT_NE(html.find("2 runs compared"), std::string::npos);
  EXPECT_NE(html.find("class=\"num diff\">2<"), std::string::npos);  // the seed that differs
  std::size_t imgs = 0;
  for (std::size_t at = 0; (at = html.find("<img ", at)) != std::string::npos; ++at) ++imgs;
  EXPECT_EQ(imgs, 2u);
  fs::remove(dir.path("b/metrics.json"));
  const Result bad = romie("report " + dir.path("a") + " " + dir.path("b") + " --out " + dir.path("bad.html"), dir);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("metrics.json"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir.path("bad.html")));
}

}  // namespace
