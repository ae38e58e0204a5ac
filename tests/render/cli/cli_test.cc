// The aeroform program as a user runs it: exit codes, messages, outputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>
#include <nlohmann/json.hpp>
#include <set>
#include <sys/wait.h>

#include "render/image/image.h"
#include "tests/support/scratch.h"

#include <unistd.h>  // getpid: concurrent test runs on one machine use their own folders

namespace {

namespace fs = std::filesystem;

struct Result {
  int code;
  std::string out, err;
};

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path Scratch(const std::string& name) { return aeroform::test_support::ScratchDir("aeroform_cli_test_", name); }

// Runs `aeroform ARGS` in `cwd`, capturing both streams.
Result Aeroform(const std::string& args, const fs::path& cwd = fs::temp_directory_path()) {
  // ctest runs tests in parallel: capture into files named after this test
  static int call = 0;
  const std::string tag = std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                          "_" + std::to_string(getpid()) + "_" + std::to_string(++call);
  const fs::path out = cwd / ("aeroform_" + tag + ".out"), err = cwd / ("aeroform_" + tag + ".err");
  const std::string cmd = "cd '" + cwd.string() + "' && '" AEROFORM_BINARY "' " + args + " >'" +
                          out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  Result r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, Slurp(out), Slurp(err)};
  fs::remove(out);
  fs::remove(err);
  return r;
}

const std::string kDemo = AEROFORM_SOURCE_DIR "/scenes/demo.toml";

TEST(Cli, Version) {
  const Result r = Aeroform("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out.rfind("aeroform ", 0), 0u) << r.out;
}

TEST(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(Aeroform("").code, 2);
  EXPECT_EQ(Aeroform("fly scenes/x.toml").code, 2);
  EXPECT_EQ(Aeroform("run").code, 2);
}

TEST(Cli, BadSceneExitsWithTwoAndWritesNothing) {
  const fs::path dir = Scratch("bad");
  std::ofstream(dir / "bad.toml") << "[satellites.sat1]\nmass_kg = -1\n";
  const Result r = Aeroform("run bad.toml", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "bad.toml:2:11: satellites.sat1.mass_kg: must be > 0, got -1\n");
  EXPECT_FALSE(fs::exists(dir / "out"));
  const Result c = Aeroform("check bad.toml --set satellites.sat1.mass_kg=3", dir);
  EXPECT_EQ(c.code, 0) << c.err;  // the override fixes it
}

TEST(Cli, UnwritableOutputExitsWithThree) {
  const Result r = Aeroform("run '" + kDemo + "' -o /proc/aeroform-out");
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("/proc/aeroform-out"), std::string::npos) << r.err;
}

TEST(Cli, CheckPrintsTheResolvedSceneThatChecksAgain) {
  const fs::path dir = Scratch("check");
  const Result r = Aeroform("check '" + kDemo + "' --set physics.altitude_km=355", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("altitude_km = 355.0"), std::string::npos);
  std::ofstream(dir / "resolved.toml") << r.out;
  const Result again = Aeroform("check resolved.toml", dir);
  EXPECT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(again.out, r.out);
}

TEST(Cli, RunWritesResolvedSceneTelemetryAndSummary) {
  const fs::path dir = Scratch("run");
  const Result r = Aeroform("run '" + kDemo + "' --set time.duration_s=100", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("out/demo/"), std::string::npos) << r.out;
  const fs::path out = dir / "out" / "demo";
  EXPECT_TRUE(fs::exists(out / "scene.resolved.toml"));
  const std::string summary = Slurp(out / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"complete\""), std::string::npos) << summary;
  const std::string telemetry = Slurp(out / "telemetry.csv");
  EXPECT_EQ(std::count(telemetry.begin(), telemetry.end(), '\n'), 1 + 100);
  for (const auto& entry : fs::directory_iterator(out)) {
    EXPECT_NE(entry.path().extension(), ".tmp") << "left a temporary: " << entry.path();
  }
  // a second run gives identical telemetry
  const std::string first = telemetry;
  ASSERT_EQ(Aeroform("run '" + kDemo + "' --set time.duration_s=100 -q", dir).code, 0);
  EXPECT_EQ(Slurp(out / "telemetry.csv"), first);
}

std::string Bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kShort = " --set time.duration_s=600 --set view.width_px=320 --set view.height_px=180";

// Runs a bash script in `cwd`; returns its exit code (that of its last command).
int Shell(const std::string& script, const fs::path& cwd) {
  std::ofstream(cwd / "script.sh") << "cd '" << cwd.string() << "'\n" << script << "\necho $? > script.code\n";
  EXPECT_EQ(std::system(("bash '" + (cwd / "script.sh").string() + "'").c_str()), 0);
  return std::stoi(Slurp(cwd / "script.code"));
}


TEST(Cli, FrameRangesAndThreadCountsGiveIdenticalFrames) {
  const fs::path dir = Scratch("frames");
  ASSERT_EQ(Aeroform("run '" + kDemo + "' -q -o full --jobs 2" + kShort, dir).code, 0);
  // one encoder thread, and a repeated run: the same bytes
  ASSERT_EQ(Aeroform("run '" + kDemo + "' -q -o again --jobs 1" + kShort, dir).code, 0);
  for (const auto& e : fs::directory_iterator(dir / "full" / "frames")) {
    EXPECT_EQ(Bytes(dir / "again" / "frames" / e.path().filename()), Bytes(e.path())) << e.path().filename();
  }
  for (const char* f : {"telemetry.csv", "contact_sheet.png", "scene.resolved.toml"}) {
    EXPECT_EQ(Bytes(dir / "again" / f), Bytes(dir / "full" / f)) << f;
  }
  ASSERT_EQ(Aeroform("run '" + kDemo + "' -q -o part --jobs 1 --frames 20:45" + kShort, dir).code, 0);
  int frames = 0;
  for (const auto& e : fs::directory_iterator(dir / "full" / "frames")) {
    ++frames;
    const fs::path part = dir / "part" / "frames" / e.path().filename();
    const int index = std::stoi(e.path().filename().string().substr(6, 6));
    if (index >= 20 && index < 45) {
      EXPECT_EQ(Bytes(part), Bytes(e.path())) << part;
    } else {
      EXPECT_FALSE(fs::exists(part)) << part;
    }
  }
  EXPECT_EQ(frames, 61);  // 600 steps, a frame every 10, and frame 0
  EXPECT_TRUE(fs::exists(dir / "full" / "contact_sheet.png"));
  EXPECT_FALSE(fs::exists(dir / "part" / "contact_sheet.png"));  // a --frames run is not the whole run
  // the range run still writes the whole telemetry
  EXPECT_EQ(Bytes(dir / "part" / "telemetry.csv"), Bytes(dir / "full" / "telemetry.csv"));
  const Result bad = Aeroform("run '" + kDemo + "' -q -o x --frames 70:80" + kShort, dir);
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.err, "aeroform: --frames 70:80: the run has 61 frames (0:61)\n");
}

TEST(Cli, ThreeProcessesRenderingRangesFillOneFolderAsOneRunWould) {
  const fs::path dir = Scratch("split");
  ASSERT_EQ(Aeroform("run '" + kDemo + "' -q -o full --jobs 1" + kShort, dir).code, 0);
  // three processes at once into one folder
  const std::string run = "'" AEROFORM_BINARY "' run '" + kDemo + "' -q -o split --jobs 1" + kShort;
  const std::string cmd = "cd '" + dir.string() + "' && (" + run + " --frames 0:20 & " + run + " --frames 20:41 & " +
                          run + " --frames 41:61 & wait)";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::vector<std::string> full, split;
  for (const auto& e : fs::directory_iterator(dir / "full" / "frames")) full.push_back(e.path().filename());
  for (const auto& e : fs::directory_iterator(dir / "split" / "frames")) split.push_back(e.path().filename());
  std::sort(full.begin(), full.end());
  std::sort(split.begin(), split.end());
  ASSERT_EQ(split, full);
  for (const std::string& f : full) EXPECT_EQ(Bytes(dir / "split" / "frames" / f), Bytes(dir / "full" / "frames" / f)) << f;
  for (const char* f : {"telemetry.csv", "scene.resolved.toml"}) {
    EXPECT_EQ(Bytes(dir / "split" / f), Bytes(dir / "full" / f)) << f;
  }
  for (const auto& e : fs::recursive_directory_iterator(dir / "split")) {
    EXPECT_NE(e.path().extension(), ".tmp") << "left a temporary: " << e.path();
  }
}

TEST(Cli, ShardedStudiesMergeIntoTheFilesOfOneRun) {
  const fs::path dir = Scratch("shards");
  for (const std::string scene : {"k1_avoid_monte_carlo.toml", "k1_start_time_study.toml"}) {
    const std::string study = "run '" AEROFORM_SOURCE_DIR "/scenes/" + scene + "' -q --jobs 1 " +
                              (scene == "k1_avoid_monte_carlo.toml" ? "--set study.samples=24 " : "--set study.count=10 ");
    ASSERT_EQ(Aeroform(study + "-o whole", dir).code, 0);
    for (int i = 0; i < 3; ++i) {
      const Result r = Aeroform(study + "-o sharded --shard " + std::to_string(i) + "/3", dir);
      ASSERT_EQ(r.code, 0) << r.err;
      EXPECT_TRUE(fs::exists(dir / "sharded" / ("shard-" + std::to_string(i) + "-of-3") / "shard.json"));
    }
    // merged from elsewhere, in any order of the folders
    const Result m = Aeroform("merge '" + (dir / "sharded" / "shard-2-of-3").string() + "' '" +
                              (dir / "sharded" / "shard-0-of-3").string() + "' '" +
                              (dir / "sharded" / "shard-1-of-3").string() + "' -o '" + (dir / "merged").string() + "'");
    ASSERT_EQ(m.code, 0) << m.err;
    for (const char* f : {"study.csv", "chart.png", "scene.resolved.toml"}) {
      EXPECT_EQ(Bytes(dir / "merged" / f), Bytes(dir / "whole" / f)) << scene << " " << f;
    }
    // summary.json differs only in its timings
    auto without_timings = [](std::string text) { return text.substr(0, text.find("\"timings\"")); };
    EXPECT_EQ(without_timings(Slurp(dir / "merged" / "summary.json")), without_timings(Slurp(dir / "whole" / "summary.json")));
    fs::remove_all(dir / "sharded");
    fs::remove_all(dir / "merged");
    fs::remove_all(dir / "whole");
  }
  // bad shards and merges: exit 2 with the reason
  const std::string mc = "run '" AEROFORM_SOURCE_DIR "/scenes/k1_avoid_monte_carlo.toml' -q --set study.samples=6 ";
  EXPECT_EQ(Aeroform(mc + "--shard 3/3", dir).err, "aeroform: --shard 3/3: expected I/N with 0 <= I < N, e.g. --shard 0/4\n");
  ASSERT_EQ(Aeroform(mc + "-o s --shard 0/2", dir).code, 0);
  const Result missing = Aeroform("merge s -o m", dir);
  EXPECT_EQ(missing.code, 2);
  EXPECT_EQ(missing.err, "aeroform merge: missing shard(s) 1 of 2\n");
  EXPECT_FALSE(fs::exists(dir / "m"));
  const Result none = Aeroform("merge . -o m", dir);
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.err.find("neither a shard folder"), std::string::npos) << none.err;
  EXPECT_EQ(Aeroform("run '" + kDemo + "' -q --shard 0/2", dir).code, 2);
}

TEST(Cli, DashOStreamsTheFramesAsPpmToStandardOutput) {
  const fs::path dir = Scratch("stream");
  ASSERT_EQ(Aeroform("run '" + kDemo + "' -q -o png --jobs 1" + kShort, dir).code, 0);
  const std::string cmd = "cd '" + dir.string() + "' && '" AEROFORM_BINARY "' run '" + kDemo + "' -o -" + kShort +
                          " > stream.ppm 2> stream.err";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << Slurp(dir / "stream.err");
  // 61 P6 images, each the same pixels as the PNG frame of a file run
  const std::string ppm = Bytes(dir / "stream.ppm");
  const std::string header = "P6\n320 180\n255\n";
  const size_t frame_bytes = header.size() + 320 * 180 * 3;
  ASSERT_EQ(ppm.size(), 61 * frame_bytes);
  for (int k : {0, 30, 60}) {
    const size_t at = static_cast<size_t>(k) * frame_bytes;
    EXPECT_EQ(ppm.substr(at, header.size()), header);
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", k);
    const aeroform::image::Rgb8 png = aeroform::image::ReadPng((dir / "png" / "frames" / name).string());
    EXPECT_EQ(ppm.compare(at + header.size(), png.pixels.size(),
                          std::string(png.pixels.begin(), png.pixels.end())), 0) << k;
  }
  // the messages went to standard error, the telemetry and summary to out/<stem>/
  EXPECT_NE(Slurp(dir / "stream.err").find("results in out/demo/"), std::string::npos);
  EXPECT_EQ(Bytes(dir / "out" / "demo" / "telemetry.csv"), Bytes(dir / "png" / "telemetry.csv"));
  EXPECT_FALSE(fs::exists(dir / "out" / "demo" / "frames"));

  // a reader that goes away: exit 3, and the summary says how far the outputs are valid
  EXPECT_EQ(Shell("'" AEROFORM_BINARY "' run '" + kDemo + "' -q -o -" + kShort +
                      " 2> closed.err | head -c 200000 > /dev/null; (exit ${PIPESTATUS[0]})", dir),
            3);
  EXPECT_NE(Slurp(dir / "closed.err").find("the frame stream (standard output) was closed after 1 frames"),
            std::string::npos) << Slurp(dir / "closed.err");
  const std::string summary = Slurp(dir / "out" / "demo" / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"interrupted\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"valid_frames\": 1,"), std::string::npos) << summary;
}

TEST(Cli, RealtimePacesSimulatedTimeToTheWallClock) {
  const fs::path dir = Scratch("realtime");
  // a lower bound only: a loaded machine may be slower, never faster
  for (const auto& [speed, duration] : {std::pair{"", 2.0}, std::pair{"=400", 600.0}}) {
    const auto start = std::chrono::steady_clock::now();
    const Result r = Aeroform("run '" + kDemo + "' -q --no-render --realtime" + speed + " --set time.duration_s=" +
                              std::to_string(static_cast<int>(duration)), dir);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_GE(wall_s, duration / (std::string(speed).empty() ? 1.0 : 400.0) - 0.01) << speed;
  }
  const Result bad = Aeroform("run '" + kDemo + "' -q --realtime=0", dir);
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.err, "aeroform: --realtime=0: expected a speed > 0 (simulated seconds per second), e.g. --realtime=60\n");
}

TEST(Cli, VideoEncodesTheFramesOrSaysWhyNot) {
  const fs::path dir = Scratch("video");
  // without ffmpeg: the frames are still written, the video is an output that could not be made
  const Result made = Aeroform("run '" + kDemo + "' -q -o v --video v/run.mp4" + kShort, dir);
  EXPECT_EQ(Shell("PATH=/nonexistent '" AEROFORM_BINARY "' run '" + kDemo + "' -q -o nf --video nf/run.mp4" + kShort +
                      " 2> nf.err", dir),
            3);
  EXPECT_EQ(Slurp(dir / "nf.err"),
            "aeroform: --video: ffmpeg is not installed (Debian: apt-get install ffmpeg); the frames are in nf/frames/\n");
  EXPECT_TRUE(fs::exists(dir / "nf" / "frames" / "frame_000060.png"));
  EXPECT_FALSE(fs::exists(dir / "nf" / "run.mp4"));
  EXPECT_EQ(Aeroform("run '" + kDemo + "' -q --no-render --video x.mp4", dir).code, 2);
  if (std::system("command -v ffmpeg > /dev/null && command -v ffprobe > /dev/null") != 0) {
    GTEST_SKIP() << "ffmpeg is not installed";
  }
  ASSERT_EQ(made.code, 0) << made.err;
  ASSERT_TRUE(fs::exists(dir / "v" / "run.mp4"));
  const std::string probe = "ffprobe -v error -count_frames -show_entries stream=width,height,nb_read_frames -of csv=p=0 '" +
                            (dir / "v" / "run.mp4").string() + "' > '" + (dir / "probe.txt").string() + "'";
  ASSERT_EQ(std::system(probe.c_str()), 0);
  EXPECT_EQ(Slurp(dir / "probe.txt"), "320,180,61\n");
}

// Starts `aeroform ARGS` in `cwd`, waits for `wait_for` to appear, sends `signal`, and returns the
// exit code.
int InterruptedRun(const std::string& args, const fs::path& cwd, const fs::path& wait_for, const char* signal) {
  return Shell("'" AEROFORM_BINARY "' " + args + " 2> interrupt.err &\np=$!\nfor i in $(seq 3000); do [ -e '" +
                   wait_for.string() + "' ] && break; sleep 0.01; done\nkill -" + signal + " $p\nwait $p",
               cwd);
}

// A killed process's temporaries go when a run (or --resume) prepares the folder; a live process's
// stay, since it may be filling the same folder with --frames.
TEST(Cli, ARunRemovesTheTemporariesOfDeadProcessesOnly) {
  const fs::path dir = Scratch("temporaries");
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  ASSERT_GT(dead, 0);
  waitpid(dead, nullptr, 0);  // reaped: no process has this id now
  const std::string live = std::to_string(getpid()), gone = std::to_string(dead);
  fs::create_directories(dir / "out" / "frames");
  for (const fs::path& p : {dir / "out" / ("telemetry.csv." + gone + ".tmp"),
                            dir / "out" / ("frames/frame_000003.png." + gone + ".tmp"),
                            dir / "out" / (".aeroform-write-probe." + gone),
                            dir / "out" / ("summary.json." + live + ".tmp"),
                            dir / "out" / ("frames/frame_000004.png." + live + ".tmp"),
                            dir / "out" / "notes.1234.txt"}) {
    std::ofstream(p) << "x";
  }
  const Result r = Aeroform("run '" + kDemo + "' -q -o out --set time.duration_s=20 --set view.width_px=160 "
                            "--set view.height_px=90", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / ("telemetry.csv." + gone + ".tmp")));
  EXPECT_FALSE(fs::exists(dir / "out" / ("frames/frame_000003.png." + gone + ".tmp")));
  EXPECT_FALSE(fs::exists(dir / "out" / (".aeroform-write-probe." + gone)));
  EXPECT_TRUE(fs::exists(dir / "out" / ("summary.json." + live + ".tmp")));
  EXPECT_TRUE(fs::exists(dir / "out" / ("frames/frame_000004.png." + live + ".tmp")));
  EXPECT_TRUE(fs::exists(dir / "out" / "notes.1234.txt"));
  // --resume into the folder does the same
  std::ofstream(dir / "out" / ("telemetry.csv." + gone + ".tmp")) << "x";
  const Result again = Aeroform("run '" + kDemo + "' -q -o out --resume --set time.duration_s=20 "
                                "--set view.width_px=160 --set view.height_px=90", dir);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_FALSE(fs::exists(dir / "out" / ("telemetry.csv." + gone + ".tmp")));
  EXPECT_TRUE(fs::exists(dir / "out" / ("frames/frame_000004.png." + live + ".tmp")));
}

// Frame files whose index has more digits than any run's count are stale frames like any other
// (std::stoll threw on 19 digits).
TEST(Cli, AFrameNameOfManyDigitsIsAStaleFrame) {
  const fs::path dir = Scratch("many_digits");
  fs::create_directories(dir / "out" / "frames");
  std::ofstream(dir / "out" / "frames" / "frame_0000000000000000000000001.png") << "x";   // frame 1, kept
  std::ofstream(dir / "out" / "frames" / "frame_99999999999999999999999.png") << "x";     // far beyond
  const Result r = Aeroform("run '" + kDemo + "' -q -o out --set time.duration_s=20 --set view.width_px=160 "
                            "--set view.height_px=90", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "frames" / "frame_99999999999999999999999.png"));
  EXPECT_TRUE(fs::exists(dir / "out" / "frames" / "frame_0000000000000000000000001.png"));
}

TEST(Cli, ASignalStopsAfterTheCurrentFrameAndResumeFinishesTheSameRun) {
  const fs::path dir = Scratch("signal");
  const std::string run = "run '" + kDemo + "' -q --jobs 1 --set time.duration_s=3000 --set view.width_px=320 "
                          "--set view.height_px=180";
  ASSERT_EQ(Aeroform(run + " -o full", dir).code, 0);
  // paced (3000 s at 1000×: 3 s), so that the signal comes mid-run
  EXPECT_EQ(InterruptedRun(run + " -o part --realtime=1000", dir, dir / "part" / "frames" / "frame_000005.png", "INT"),
            130);
  const std::string summary = Slurp(dir / "part" / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"interrupted\""), std::string::npos) << summary;
  EXPECT_NE(Slurp(dir / "interrupt.err").find("interrupted by SIGINT after "), std::string::npos);
  // what is there is complete: contiguous frames equal to the full run's, telemetry a prefix of it
  int frames = 0;
  for (const auto& e : fs::directory_iterator(dir / "part" / "frames")) {
    ASSERT_EQ(e.path().extension(), ".png") << e.path();
    EXPECT_EQ(Bytes(e.path()), Bytes(dir / "full" / "frames" / e.path().filename()));
    ++frames;
  }
  EXPECT_GE(frames, 6);
  EXPECT_LT(frames, 301);
  EXPECT_NE(summary.find("\"valid_frames\": " + std::to_string(frames) + ","), std::string::npos) << summary;
  const std::string part_telemetry = Bytes(dir / "part" / "telemetry.csv");
  EXPECT_EQ(Bytes(dir / "full" / "telemetry.csv").compare(0, part_telemetry.size(), part_telemetry), 0);
  EXPECT_FALSE(fs::exists(dir / "part" / "contact_sheet.png"));

  // --resume draws the rest: the same folder a single run gives
  const Result resumed = Aeroform(run + " -o part --resume", dir);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  for (const auto& e : fs::directory_iterator(dir / "full" / "frames")) {
    EXPECT_EQ(Bytes(dir / "part" / "frames" / e.path().filename()), Bytes(e.path())) << e.path().filename();
  }
  for (const char* f : {"telemetry.csv", "contact_sheet.png", "scene.resolved.toml"}) {
    EXPECT_EQ(Bytes(dir / "part" / f), Bytes(dir / "full" / f)) << f;
  }
  EXPECT_NE(Slurp(dir / "part" / "summary.json").find("\"valid_frames\": 301,"), std::string::npos);

  // SIGTERM (a scheduler's time limit) likewise; an unrendered run stops after its step
  EXPECT_EQ(InterruptedRun(run + " -o term --realtime=1000 --no-render", dir, dir / "term" / "scene.resolved.toml",
                           "TERM"), 143);
  EXPECT_NE(Slurp(dir / "term" / "summary.json").find("\"status\": \"interrupted\""), std::string::npos);
  // --resume of another scene's folder is refused
  const Result other = Aeroform(run + " -o part --resume --set physics.altitude_km=350", dir);
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.err.find("holds a run of a different scene or settings"), std::string::npos) << other.err;
}

// What a run that hit a fault left: every file complete, frames contiguous and equal to a good
// run's, and a summary saying how far they are valid.
void ExpectOnlyCompleteOutputs(const fs::path& out, const fs::path& good, const std::string& status) {
  const std::string summary = Slurp(out / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"" + status + "\""), std::string::npos) << summary;
  int frames = 0;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    EXPECT_NE(e.path().extension(), ".tmp") << "left a temporary: " << e.path();
    if (e.path().parent_path().filename() == "frames") {
      EXPECT_EQ(Bytes(e.path()), Bytes(good / "frames" / e.path().filename())) << e.path();
      ++frames;
    }
  }
  EXPECT_NE(summary.find("\"valid_frames\": " + std::to_string(frames) + ","), std::string::npos) << summary;
  if (fs::exists(out / "telemetry.csv")) {  // the rows up to where the run stopped
    const std::string part = Bytes(out / "telemetry.csv");
    EXPECT_TRUE(Bytes(good / "telemetry.csv").compare(0, part.size(), part) == 0) << "telemetry is not a prefix";
  }
}

TEST(Cli, AFullDiskStopsTheRunWithExitThreeAndOnlyCompleteFiles) {
  const fs::path dir = Scratch("disk_full");
  const std::string run = "'" AEROFORM_BINARY "' run '" + kDemo + "' -q --jobs 1 --set time.duration_s=600";
  ASSERT_EQ(Shell(run + " -o good", dir), 0);
  // a file-size limit (200 kB) is hit by the telemetry; the frames before it stay
  EXPECT_EQ(Shell("ulimit -f 400; " + run + " -o limited 2> limited.err", dir), 3);
  EXPECT_EQ(Slurp(dir / "limited.err"), "aeroform: cannot write 'limited/telemetry.csv': File too large\n");
  ExpectOnlyCompleteOutputs(dir / "limited", dir / "good", "failed");
  EXPECT_FALSE(fs::exists(dir / "limited" / "telemetry.csv"));
  // a full file system (a 1 MB tmpfs, where mounting is allowed): frames stop at the first that does not fit
  fs::create_directories(dir / "small");
  if (Shell("mount -t tmpfs -o size=1m tmpfs small 2> /dev/null", dir) != 0) {
    GTEST_SKIP() << "cannot mount a tmpfs here; the file-size limit above covered the write errors";
  }
  const int code = Shell(run + " -o small/out 2> small.err", dir);
  const std::string err = Slurp(dir / "small.err");
  EXPECT_EQ(code, 3);
  EXPECT_NE(err.find("No space left on device"), std::string::npos) << err;
  ExpectOnlyCompleteOutputs(dir / "small" / "out", dir / "good", "failed");
  Shell("umount small", dir);
}

TEST(Cli, ASolverThatDoesNotConvergeAndANonFiniteStateFailWithExitOne) {
  const fs::path dir = Scratch("solver");
  // a lateral start on the switching curve: the minimum-time verification refuses it
  const Result solver = Aeroform("run '" AEROFORM_SOURCE_DIR "/scenes/c_variant2_joint.toml' -q --no-render -o s "
                                 "--set 'controller.thrust.boundary=[0.0, 0.0, 0.0, 1.0]' --set controller.thrust.phase_z_deg=90",
                                 dir);
  EXPECT_EQ(solver.code, 1) << solver.err;
  EXPECT_NE(solver.err.find("controller.type: the joint minimum-time problem: verification failed"), std::string::npos)
      << solver.err;
  const std::string summary = Slurp(dir / "s" / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"failed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"valid_frames\": 0,"), std::string::npos) << summary;
  // a state that overflows: the rows written are valid up to the last finite state
  const Result nan = Aeroform("run '" + kDemo + "' -q -o n --set 'initial.relative_state=[1e308, 0, 0, 1e308, 0, 0]'" +
                              kShort, dir);
  EXPECT_EQ(nan.code, 1);
  EXPECT_EQ(nan.err, "aeroform: the state stopped being finite at t = 1 s\n");
  const std::string n = Slurp(dir / "n" / "summary.json");
  EXPECT_NE(n.find("\"valid_until_s\": 0.0,"), std::string::npos) << n;
  EXPECT_NE(n.find("\"valid_frames\": 1,"), std::string::npos) << n;
}

TEST(Cli, DensityAnswersAsJsonAndRejectsBadInput) {
  const Result r = Aeroform("density --altitude-km 340 --lat-deg 51.7 --lon-deg 37.6 --epoch 2012-01-01T12:00:00Z");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* key : {"\"rho_kg_m3\"", "\"rho_night_kg_m3\"", "\"K0\"", "\"K1\"", "\"K2\"", "\"K3\"",
                          "\"K4\"", "\"F0\": 125.0", "\"geodetic_height_km\": 340", "\"sun_ra_deg\"",
                          "\"sun_dec_deg\""}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key << "\n" << r.out;
  }
  // the same point given as Earth-fixed coordinates: the same answer
  const Result e = Aeroform("density --ecef-m 6718137,0,0 --epoch 2012-01-01T12:00:00Z");
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_NE(e.out.find("\"geodetic_height_km\": 340.0"), std::string::npos) << e.out;
  const Result high = Aeroform("density --altitude-km 2000");
  EXPECT_EQ(high.code, 2);
  EXPECT_EQ(high.err, "aeroform density: the GOST model is defined up to 1500 km; the point is at 2000.000 km\n");
  EXPECT_EQ(Aeroform("density --altitude-km 2000 --model exponential").code, 0);
  const Result date = Aeroform("density --altitude-km 300 --epoch 2012-13-01");
  EXPECT_EQ(date.code, 2);
  EXPECT_NE(date.err.find("--epoch 2012-13-01"), std::string::npos) << date.err;
  EXPECT_EQ(Aeroform("density").code, 2);
  EXPECT_EQ(Aeroform("density --altitude-km 300 --kp 12").code, 2);
  EXPECT_EQ(Aeroform("density --altitude-km 300 --kp 2 --kpp 3").code, 2);
  EXPECT_EQ(Aeroform("density --altitude-km 300 --ecef-m 1,2,3").code, 2);
}

TEST(Cli, CompareReportsAndWritesDiffs) {
  const fs::path dir = Scratch("compare");
  ASSERT_EQ(Aeroform("run '" + kDemo + "' -q -o a" + kShort, dir).code, 0);
  ASSERT_EQ(Aeroform("run '" + kDemo + "' -q -o b --set satellites.sat2.theta0_deg=30" + kShort, dir).code, 0);
  ASSERT_EQ(Aeroform("run '" + kDemo + "' -q -o a2" + kShort, dir).code, 0);
  // two renders of one scene agree (it compared a folder with itself)
  const Result same = Aeroform("compare a/frames a2/frames", dir);
  EXPECT_EQ(same.code, 0) << same.out;
  EXPECT_NE(same.out.find("61 agree, 0 differ"), std::string::npos) << same.out;
  // the other plate angle shows in every frame: all 61 differ, each with a diff image
  const Result folders = Aeroform("compare a/frames b/frames --diff dd", dir);
  EXPECT_EQ(folders.code, 1) << folders.out;
  EXPECT_NE(folders.out.find("0 agree, 61 differ"), std::string::npos) << folders.out;
  EXPECT_TRUE(fs::exists(dir / "dd" / "diff_frame_000060.png"));
  const Result one = Aeroform("compare a/frames/frame_000000.png b/frames/frame_000000.png --diff d.png", dir);
  EXPECT_EQ(one.code, 1) << one.out;
  EXPECT_NE(one.out.find("MISMATCH"), std::string::npos);
  // the diff marks the counted pixels red over a dimmed copy of A: some red, and A's size
  const aeroform::image::Rgb8 diff = aeroform::image::ReadPng((dir / "d.png").string());
  const aeroform::image::Rgb8 frame = aeroform::image::ReadPng((dir / "a" / "frames" / "frame_000000.png").string());
  EXPECT_EQ(diff.width, frame.width);
  EXPECT_EQ(diff.height, frame.height);
  int red = 0;
  for (size_t i = 0; i + 2 < diff.pixels.size(); i += 3) {
    red += diff.pixels[i] == 255 && diff.pixels[i + 1] == 40 && diff.pixels[i + 2] == 40;
  }
  EXPECT_GT(red, 10);
  const Result loose = Aeroform(
      "compare a/frames/frame_000000.png b/frames/frame_000000.png --tolerance 255", dir);
  EXPECT_EQ(loose.code, 0) << loose.out;
  EXPECT_EQ(Aeroform("compare a/frames nothing", dir).code, 2);
  // --exact: the two renders of one scene are the same bytes
  const Result exact = Aeroform("compare a/frames a2/frames --exact", dir);
  EXPECT_EQ(exact.code, 0) << exact.out;
  EXPECT_NE(exact.out.find("frame_000060.png: counted 0 px, largest cluster 0 px, edges 0 px, max 0, mean 0.0000 ok"),
            std::string::npos)
      << exact.out;
}

}  // namespace

namespace {

TEST(Cli, AvoidanceSceneReportsItsNamedResults) {
  const fs::path dir = Scratch("avoid");
  const Result r = Aeroform("run '" AEROFORM_SOURCE_DIR "/scenes/k1_avoid_linear.toml' --no-render -q -o '" +
                            (dir / "out").string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string summary = Slurp(dir / "out" / "summary.json");
  for (const char* key : {"zone_radius_m", "entered", "entry_time_s", "closest_approach_m", "closest_approach_time_s",
                          "lead_orbits", "start_time_s", "realisable", "u0", "required_abs_u0", "delta_alpha_deg",
                          "turning_satellite", "tangency_time_s", "maneuver_duration_s", "maneuver_duration_orbits",
                          "tangency_after_entry_s", "tangency_after_entry_orbits", "tangency_state", "Q_linear",
                          "Q_optimal_free_T", "Q_optimal_fixed_T", "optimal_T_s", "min_distance_m", "zone_violated"}) {
    EXPECT_NE(summary.find("\"" + std::string(key) + "\":"), std::string::npos) << key;
  }
  // and they hold together: Δα = arcsin|u0|, the durations are differences of the times, the
  // start is the lead before the entry, and the tangency state touches the zone tangentially
  const nlohmann::json j = nlohmann::json::parse(summary);
  const nlohmann::json& res = j["results"];
  const double period_s = res["maneuver_duration_s"].get<double>() / res["maneuver_duration_orbits"].get<double>();
  EXPECT_NEAR(res["delta_alpha_deg"].get<double>(), std::asin(std::fabs(res["u0"].get<double>())) * 180.0 / M_PI, 1e-9);
  EXPECT_NEAR(res["maneuver_duration_s"].get<double>(),
              res["tangency_time_s"].get<double>() - res["start_time_s"].get<double>(), 1e-6);
  EXPECT_NEAR(res["tangency_after_entry_s"].get<double>(),
              res["tangency_time_s"].get<double>() - res["entry_time_s"].get<double>(), 1e-6);
  EXPECT_NEAR(res["start_time_s"].get<double>(),
              res["entry_time_s"].get<double>() - res["lead_orbits"].get<double>() * period_s, 1e-6);
  const std::vector<double> x = res["tangency_state"].get<std::vector<double>>();
  ASSERT_EQ(x.size(), 6u);
  const double radius = res["zone_radius_m"].get<double>();
  EXPECT_NEAR(std::hypot(x[0], x[2]), radius, 1e-6 * radius);
  EXPECT_NEAR(x[0] * x[3] + x[2] * x[5], 0.0, 1e-9 * radius);
  EXPECT_LT(res["closest_approach_m"].get<double>(), radius);  // the free motion entered
  // the slew-limited plate misses part of the first push: the deputy dips into the zone, and a
  // scene that requires no violation fails with exit code 1
  const Result strict = Aeroform("run '" AEROFORM_SOURCE_DIR "/scenes/k1_avoid_linear.toml' --no-render -q -o '" +
                                 (dir / "strict").string() + "' --set run.require_no_zone_violation=true");
  EXPECT_EQ(strict.code, 1);
  EXPECT_NE(strict.err.find("the zone was violated"), std::string::npos) << strict.err;
  EXPECT_TRUE(fs::exists(dir / "strict" / "summary.json"));
}

TEST(Cli, AStudysPointFliesAloneWithTheStudysResultsAndItsFrames) {
  // sample 3 of the Monte Carlo avoidance, alone: the same results as the study's row 3
  const fs::path dir = Scratch("point");
  const std::string study = "run '" AEROFORM_SOURCE_DIR "/scenes/k1_avoid_monte_carlo.toml' -q --set study.samples=5 ";
  ASSERT_EQ(Aeroform(study + "--no-render -o '" + (dir / "study").string() + "'").code, 0);
  // (--set applies to the study, as without --point; the base's view draws the frames)
  const Result r = Aeroform(study + "--point 3 --frames 0:2 -o '" + (dir / "p3").string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<std::string> lines, names, cells;
  std::istringstream csv(Slurp(dir / "study" / "study.csv"));
  for (std::string line; std::getline(csv, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 6u);
  std::string cell;
  for (std::istringstream h(lines[0]); std::getline(h, cell, ',');) names.push_back(cell);
  for (std::istringstream c(lines[4]); std::getline(c, cell, ',');) cells.push_back(cell);
  ASSERT_EQ(cells.size(), names.size());
  EXPECT_EQ(cells[0], "3");
  const nlohmann::json summary = nlohmann::json::parse(Slurp(dir / "p3" / "summary.json"));
  const nlohmann::json& results = summary["results"];
  int compared = 0;
  for (size_t i = 0; i < names.size(); ++i) {
    if (!results.contains(names[i])) continue;
    const nlohmann::json& v = results[names[i]];
    if (v.is_boolean()) {
      EXPECT_EQ(cells[i], v.get<bool>() ? "true" : "false") << names[i];
    } else if (v.is_number()) {
      EXPECT_EQ(std::stod(cells[i]), v.get<double>()) << names[i];
    }
    ++compared;
  }
  EXPECT_EQ(compared, 6);  // the study's collected keys
  EXPECT_EQ(summary["scene"]["name"], "k1_avoid_monte_carlo_point_3");
  EXPECT_TRUE(fs::exists(dir / "p3" / "frames" / "frame_000001.png"));
  EXPECT_EQ(Aeroform("review -q '" + (dir / "p3").string() + "'").code, 0);
  EXPECT_TRUE(fs::exists(dir / "p3" / "review.html"));
}

TEST(Cli, StudyWritesItsTableAndChart) {
  const fs::path dir = Scratch("study");
  const Result r = Aeroform("run '" AEROFORM_SOURCE_DIR "/scenes/k1_start_time_study.toml' -q --jobs 2 -o '" +
                            (dir / "out").string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string csv = Slurp(dir / "out" / "study.csv");
  EXPECT_EQ(csv.rfind("controller.avoid.lead_orbits,realisable,delta_alpha_deg,Q_linear,", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 51);
  // the point of no return lies between leads of 0.26 and 0.27 orbits (the linear law's closed
  // form; docs/reproduction.md): not realisable before it, realisable after, within 90°
  std::istringstream rows(csv);
  std::string row;
  std::getline(rows, row);
  int checked = 0;
  while (std::getline(rows, row)) {
    std::istringstream cells(row);
    std::string lead, realisable, delta;
    std::getline(cells, lead, ',');
    std::getline(cells, realisable, ',');
    std::getline(cells, delta, ',');
    EXPECT_EQ(realisable, std::stod(lead) < 0.265 ? "false" : "true") << row;
    if (realisable == "true") {
      EXPECT_LE(std::fabs(std::stod(delta)), 90.0) << row;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 50);
  // the chart is the view's size and not blank
  const aeroform::image::Rgb8 chart = aeroform::image::ReadPng((dir / "out" / "chart.png").string());
  EXPECT_EQ(chart.width, 1280);
  EXPECT_EQ(chart.height, 720);
  std::set<uint32_t> colours;
  for (size_t i = 0; i + 2 < chart.pixels.size(); i += 3) {
    colours.insert(static_cast<uint32_t>(chart.pixels[i] << 16 | chart.pixels[i + 1] << 8 | chart.pixels[i + 2]));
  }
  EXPECT_GT(colours.size(), 20u);
  EXPECT_NE(Slurp(dir / "out" / "summary.json").find("feasibility_transitions"), std::string::npos);
  // one job gives the same table
  ASSERT_EQ(Aeroform("run '" AEROFORM_SOURCE_DIR "/scenes/k1_start_time_study.toml' -q --jobs 1 --no-render -o '" +
                     (dir / "one").string() + "'").code, 0);
  EXPECT_EQ(Slurp(dir / "one" / "study.csv"), csv);

  // a result key the base scene does not have: exit 2, nothing written
  const Result bad = Aeroform("run '" AEROFORM_SOURCE_DIR "/scenes/k1_start_time_study.toml' -q -o '" +
                              (dir / "bad").string() + "' --set 'study.collect=[\"Qlin\"]' --set 'study.chart=[]'" +
                              " --set 'study.feasible=\"\"' --set 'study.limits=[]'");
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_NE(bad.err.find("\"Qlin\" is not a result of the base scene"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "bad"));
}

}  // namespace

namespace {

TEST(Cli, SelectedSceneCarriesTheWeightsTheSelectionStudyFinds) {
  const fs::path dir = Scratch("selection");
  const Result r = Aeroform("run '" AEROFORM_SOURCE_DIR "/scenes/k2_lqr_selection.toml' -q --no-render -o '" +
                            (dir / "out").string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string summary = Slurp(dir / "out" / "summary.json");
  auto number_after = [](const std::string& text, const std::string& key) {
    const size_t at = text.find("\"" + key + "\":");
    return at == std::string::npos ? std::nan("") : std::stod(text.substr(at + key.size() + 3));
  };
  const std::string scene = Slurp(AEROFORM_SOURCE_DIR "/scenes/k2_lqr_reconfiguration_selected.toml");
  auto scene_value = [&](const std::string& key) {
    const size_t at = scene.find("\n" + key + " = ");
    return at == std::string::npos ? std::nan("") : std::stod(scene.substr(at + key.size() + 4));
  };
  EXPECT_EQ(number_after(summary, "best_r_x"), scene_value("r_x"));
  EXPECT_EQ(number_after(summary, "best_r_yz"), scene_value("r_yz"));
  // the thesis' own weights saturate the along-track control at 1σ (models.md §5.3)
  const Result thesis = Aeroform("run '" AEROFORM_SOURCE_DIR "/scenes/k2_lqr_selection_base.toml' -q --no-render -o '" +
                                 (dir / "thesis").string() + "'");
  ASSERT_EQ(thesis.code, 0) << thesis.err;
  EXPECT_NE(Slurp(dir / "thesis" / "summary.json").find("\"saturates\": true"), std::string::npos);
  // with its frame: it takes no steps, so it has no review page (which reads the telemetry)
  const Result drawn = Aeroform("run '" AEROFORM_SOURCE_DIR "/scenes/k2_lqr_selection_base.toml' -q -o '" +
                                (dir / "drawn").string() + "'");
  ASSERT_EQ(drawn.code, 0) << drawn.err;
  EXPECT_TRUE(drawn.err.empty()) << drawn.err;
  EXPECT_TRUE(fs::is_regular_file(dir / "drawn" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir / "drawn" / "review.html"));
}

}  // namespace

namespace {

TEST(Cli, PerturbedSceneReportsBothSatellitesInertialStates) {
  const fs::path dir = Scratch("j2");
  const Result r = Aeroform("run '" AEROFORM_SOURCE_DIR "/scenes/j2_free_flight.toml' --no-render -q -o '" +
                            (dir / "out").string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string summary = Slurp(dir / "out" / "summary.json");
  for (const char* key : {"sat1_initial_eci", "sat1_final_eci", "sat2_initial_eci", "sat2_final_eci",
                          "sat1_height_min_m", "linear_difference_max_m"}) {
    EXPECT_NE(summary.find("\"" + std::string(key) + "\":"), std::string::npos) << key;
  }
  EXPECT_NE(summary.find("\"model\": \"perturbed\""), std::string::npos);
  // the truth's columns are filled: density and height of both satellites
  std::istringstream lines(Slurp(dir / "out" / "telemetry.csv"));
  std::string header, row;
  std::getline(lines, header);
  std::getline(lines, row);
  EXPECT_NE(header.find("rho1_kg_m3,rho2_kg_m3,height1_m,height2_m"), std::string::npos);
  EXPECT_EQ(row.find(",,,,,,,"), std::string::npos) << row;  // no run of empty truth cells
}

TEST(Cli, ATruthModelThatCannotGoOnFailsWithExitOneAndSaysWhy) {
  // above the GOST model's 1500 km, the density cannot be evaluated
  const fs::path dir = Scratch("truth_fail");
  const Result r = Aeroform("run '" AEROFORM_SOURCE_DIR "/scenes/k2_perturbed_reconfiguration.toml' --no-render -q -o '" +
                            (dir / "out").string() + "' --set physics.altitude_km=1600");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("the truth model failed at t = 0"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1500 km"), std::string::npos) << r.err;
  const std::string summary = Slurp(dir / "out" / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"failed\""), std::string::npos) << summary;
}

}  // namespace

namespace {

TEST(Cli, ThrustSceneReportsBothSchemesAndFliesTheManoeuvre) {
  const fs::path dir = Scratch("thrust");
  const Result r = Aeroform("run '" AEROFORM_SOURCE_DIR "/scenes/c_dimensional.toml' --no-render -q -o '" +
                            (dir / "out").string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string summary = Slurp(dir / "out" / "summary.json");
  for (const char* key : {"t_joint", "t_long", "t_lat", "t_sequential", "t_joint_s", "t_sequential_s",
                          "initial_costates", "initial_costates_long", "max_thrust_turn_rate_deg_per_unit",
                          "max_thrust_turn_rate_deg_s", "final_miss_m"}) {
    EXPECT_NE(summary.find("\"" + std::string(key) + "\":"), std::string::npos) << key;
  }
  // the loop flies the solved programme from 20 km to the passive spacecraft
  const size_t at = summary.find("\"final_miss_m\": ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_LT(std::stod(summary.substr(at + 16)), 0.1);
}

}  // namespace
