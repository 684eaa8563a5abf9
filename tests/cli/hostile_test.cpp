// Inputs from anywhere, run through the built executable as a hostile user would: the corpus of bad files
// (tests/corpus/), values that pass a parameter's type but not its sense, outputs that are folders, devices or
// FIFOs, recordings and models that name files outside their folder. The standard each is held to: exit 1 (2 for
// a usage error) with an "arsurf: error:" that names the input and the fault, nothing written, in a few seconds
// and under 2 GB — or, for a legitimate input, read and written as asked. (The fixture and the standard are in
// hostile_fixture.h; the one test whose runs draw, outputs written all or nothing, is in hostile_gl_test.cpp.)
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "arsurf/io/sequence.h"
#include "arsurf_test/corpus.h"
#include "hostile_fixture.h"

using namespace arsurf::test::hostile;  // Hostile, kRoom, planePcd, depthPgm, colourPpm, ... (hostile_fixture.h)

namespace {

// ---- The corpus (tests/corpus/, written by make_corpus.py) ----------------------------------------------------

// Every refused file: exit 1, an error naming the file and saying what is wrong (the word after "--" in its
// name), nothing written, bounded in time and memory. Every accepted file (corpus/accepted/): read, and written.
TEST_F(Hostile, EveryInputOfTheCorpusIsRefusedOrReadAsItShouldBe) {
  std::map<std::string, int> refused, accepted;
  for (const auto& c : arsurf::test::corpusCases(ARSURF_CORPUS_DIR)) {
    SCOPED_TRACE(c.input.string());
    const fs::path outDir = out_ / (c.kind + "-" + c.input.parent_path().filename().string() + "-" +
                                    c.input.filename().string());
    fs::create_directories(outDir);
    const CliRun r =
        c.kind == "gltf"
            ? run({"place", kRoom, c.input.string(), "--out", (outDir / "scene.glb").string()})
            : run({"detect", c.input.string(), "-o", (outDir / "out.ply").string(), "--json", (outDir / "out.json").string()});
    if (c.accepted) {
      EXPECT_EQ(r.exitCode, 0) << r.err;
      EXPECT_FALSE(listFolder(outDir).empty()) << "the outputs were written";
      expectBounded(r);
      ++accepted[c.kind];
      continue;
    }
    expectRefused(r, 1, {});
    EXPECT_TRUE(contains(r.err, c.input.string())) << "the message names the file: " << r.err;
    EXPECT_TRUE(arsurf::test::saysWord(r.err, c)) << "the message says \"" << c.word << "\": " << r.err;
    EXPECT_TRUE(listFolder(outDir).empty()) << "nothing written, no temporary file left";
    ++refused[c.kind];
  }
  for (const auto& [kind, n] : refused) std::printf("corpus: %d %s inputs refused\n", n, kind.c_str());
  for (const auto& [kind, n] : accepted) std::printf("corpus: %d legitimate %s inputs read\n", n, kind.c_str());
  // As many as make_corpus.py wrote before this suite grew: none lost on the way.
  EXPECT_GE(refused["pcd"], 20);
  EXPECT_GE(refused["ply"], 16);
  EXPECT_GE(refused["depth"], 10);
  EXPECT_GE(refused["gltf"], 15);
}

// ---- Values that pass a parameter's type but not its sense ------------------------------------------------------

// PCL's octree asserts (aborts) on clouds whose extent over the voxel size does not fit its keys: one point
// 9·10^7 m away from a table-top patch, or a voxel of 10^-9 m. Refused before the octree is built.
TEST_F(Hostile, ExtentsAnOctreeCannotHoldAreRefused) {
  const fs::path far = in_ / "far_point.pcd";
  writeFile(far, planePcd({"9e7 0 1.5"}));
  for (const std::string builder : {"vccs", "fast"}) {
    SCOPED_TRACE(builder);
    const CliRun r = run({"detect", far.string(), "--supervoxels", builder, "-o", (out_ / "x.ply").string()});
    expectRefused(r, 1, {far.string(), "spans"});
  }
  expectRefused(run({"detect", kRoom, "--voxel", "1e-9"}), 2, {"--voxel", "voxel resolution must be in"});
  EXPECT_TRUE(listFolder(out_).empty());
}

// Intrinsics and depth scales of no camera (focal lengths of 10^-30 px, a depth unit of 10^30 m) made coordinates
// of 10^30 m that reached PCL's octree: refused as usage errors naming the option.
TEST_F(Hostile, CameraValuesOfNoCameraAreRefused) {
  const fs::path depth = in_ / "frame_depth.pgm";
  writeFile(depth, depthPgm(16, 12, 1200));
  expectRefused(run({"detect", depth.string(), "--intrinsics", "1e-30,1e-30,8,6"}), 2, {"--intrinsics", "focal"});
  expectRefused(run({"detect", depth.string(), "--depth-scale", "1e30"}), 2, {"--depth-scale", "depth scale"});
  const CliRun fine = run({"detect", depth.string(), "--intrinsics", "20,20,8,6", "--depth-scale", "0.001"});
  EXPECT_NE(fine.exitCode, 2) << "real values are taken: " << fine.err;
}

// Numbers an option's type would take silently: strtoull reads "-1" as 2^64 - 1, and a NaN yaw made a model
// matrix of 16 nulls. Each is a usage error naming the option.
TEST_F(Hostile, NumbersAnOptionWouldTakeSilentlyAreRefused) {
  expectRefused(run({"detect", kRoom, "--seed", "-1"}), 2, {"--seed", "negative"});
  expectRefused(run({"place", kRoom, "--yaw", "nan"}), 2, {"--yaw", "finite"});
  expectRefused(run({"detect", kRoom, "--mu", "inf"}), 2, {"--mu", "finite"});
  expectRefused(run({"place", kRoom, "--at", "nan,0,1"}), 1, {"--at"});
  expectRefused(run({"eval", "--gt", kRoom, kRoom, "--min-region-points", "-5"}), 2, {"--min-region-points"});
}

// Sizes that ask for more than a picture, a frame or a placed model may hold: refused before anything is
// allocated — or, for the placed model, sampled more coarsely, said so, and written within the bounds.
TEST_F(Hostile, SizesPastTheirLimitsAreRefusedOrBounded) {
  expectRefused(run({"render", kRoom, "--width", "16384", "--height", "16384", "--out", (out_ / "r.png").string()}),
                2, {"pixels"});
  expectRefused(run({"--screenshot", (out_ / "a.png").string(), "--width", "16384", "--height", "16384"}), 2,
                {"pixels"});
  expectRefused(run({"detect", "builtin:room?width=4096&height=4096"}), 1, {"pixels"});
  expectRefused(run({"--screenshot", (out_ / "a.png").string(), "--frames", "1000000000"}), 2, {"--frames"});
  EXPECT_TRUE(listFolder(out_).empty());
  // A 100 m tower sampled every 4 mm would be about 10^9 points (its faces' area over 16 mm^2).
  const fs::path aug = out_ / "aug.ply";
  const CliRun big = run({"place", kRoom, "--scale", "100", "--mode", "combine", "--cloud-out", aug.string()});
  EXPECT_EQ(big.exitCode, 0) << big.err;
  EXPECT_TRUE(contains(big.out, "sampled every")) << big.out;
  EXPECT_TRUE(fs::exists(aug));
  expectBounded(big);
}

// An agent as wide as the room (the largest radius allowed, 100 m) made the walkable test visit 10^7 columns
// per voxel. It now passes over what cannot be supported, and answers at once: no ground is walkable.
TEST_F(Hostile, AHugeAgentEndsQuickly) {
  const CliRun r = run({"path", "builtin:room", "--from", "0.88,0.578,2.03", "--to", "-0.89,-0.015,3.10",
                        "--agent-radius", "100"});
  expectRefused(r, 1, {"walkable"});
}

// ---- Outputs: all or nothing, never renamed over what is not a regular file ------------------------------------

// Ctrl-C (or SIGTERM, or a closing terminal) while a run works: its outputs were claimed, so their temporary files
// exist, and they go with the run; no output appears and no ".arsurf-XXXXXX" is left in the user's folder.
TEST_F(Hostile, ARunStoppedByASignalLeavesNoTemporaryFile) {
  for (const int sig : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(sig);
    const auto s = arsurf::test::spawnArsurf({"detect", "builtin:room", "--supervoxels", "vccs", "-o",
                                              (out_ / "out.ply").string(), "--json", (out_ / "out.json").string()},
                                             log_);
    const auto t0 = std::chrono::steady_clock::now();
    while (listFolder(out_).size() < 2 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30))
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    ASSERT_EQ(listFolder(out_).size(), 2u) << "both outputs claimed (their temporaries made) at the start";
    ASSERT_EQ(::kill(s.pid, sig), 0);
    const CliRun r = arsurf::test::waitArsurf(s);
    EXPECT_EQ(r.signal, sig) << "the run ends as the signal ends it: " << r.err;
    std::string left;
    for (const auto& name : listFolder(out_)) left += " " + name;
    EXPECT_TRUE(left.empty()) << "no output and no temporary left, but:" << left;
  }
}

// A read-only folder for the JSON: refused before detection, and the PLY not written. Root writes anywhere, so as
// root arsurf runs as the user nobody (setpriv), as the test of an unreadable input does.
TEST_F(Hostile, AnOutputInAReadOnlyFolderWritesNothing) {
  arsurf::test::RunOptions o;
  if (::geteuid() == 0) {
    o.asUser = {"setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"};
    for (fs::path d = root_; !d.empty() && d != d.root_path(); d = d.parent_path())
      if ((fs::status(d).permissions() & fs::perms::others_exec) == fs::perms::none)
        GTEST_SKIP() << d << " is closed to other users, so nobody could not even reach the folder";
    fs::permissions(out_, fs::perms::all);  // nobody may write the PLY's folder...
  }
  fs::create_directory(out_ / "ro");
  fs::permissions(out_ / "ro", fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                   fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  const CliRun r = run({"detect", kRoom, "-o", (out_ / "out.ply").string(), "--json", (out_ / "ro" / "x.json").string()}, o);
  expectRefused(r, 1, {"x.json", "permission denied"});  // ...but not the JSON's
  EXPECT_EQ(listFolder(out_), std::set<std::string>{"ro"});
  EXPECT_TRUE(listFolder(out_ / "ro").empty());
  fs::permissions(out_ / "ro", fs::perms::owner_all);
}

// Targets that exist and are not regular files are written through: a link to /dev/null stays a link to a device
// (as root, renaming over it would have replaced the system's /dev/null), "-" is standard output (and the report
// moves to standard error), a FIFO that nothing reads is refused at once. A file name of 250 characters is
// written (the temporary's name fits NAME_MAX too).
TEST_F(Hostile, OutputsThatAreNotRegularFilesAreWrittenThroughOrRefused) {
  fs::create_symlink("/dev/null", out_ / "null.json");
  const CliRun null = run({"detect", kRoom, "--json", (out_ / "null.json").string()});
  EXPECT_EQ(null.exitCode, 0) << null.err;
  EXPECT_TRUE(fs::is_symlink(out_ / "null.json"));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));

  const CliRun dash = run({"detect", kRoom, "--json", "-"});
  ASSERT_EQ(dash.exitCode, 0) << dash.err;
  const auto j = nlohmann::json::parse(dash.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << "standard output holds the JSON alone: " << dash.out.substr(0, 200);
  EXPECT_EQ(j["input"], kRoom);
  EXPECT_TRUE(contains(dash.err, "surfaces")) << "the report went to standard error: " << dash.err;
  EXPECT_FALSE(fs::exists("-"));

  const fs::path fifo = out_ / "pipe.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expectRefused(run({"detect", kRoom, "-o", (out_ / "x.ply").string(), "--json", fifo.string()}), 1,
                {"pipe.json", "FIFO"});
  EXPECT_FALSE(fs::exists(out_ / "x.ply"));

  const std::string longName = std::string(246, 'n') + ".ply";
  const CliRun named = run({"detect", kRoom, "-o", (out_ / longName).string()});
  EXPECT_EQ(named.exitCode, 0) << named.err;
  EXPECT_EQ(listFolder(out_), (std::set<std::string>{"null.json", "pipe.json", longName}));
}

// ---- Recordings from anywhere -----------------------------------------------------------------------------------

// A frame list naming a file outside the recording's folder: by "..", by an absolute path (an error naming the
// list's line, before anything is read or recorded), or by a link out of the folder (that frame cannot be read,
// and none is recorded).
TEST_F(Hostile, AFrameListNeverReadsOutsideItsFolder) {
  writeFile(in_ / "secret_depth.pgm", depthPgm(16, 12, 4242));
  writeFile(in_ / "secret_rgb.ppm", colourPpm(16, 12));
  const fs::path seq = in_ / "seq";
  fs::create_directory(seq);
  writeFile(seq / "rgb.ppm", colourPpm(16, 12));
  fs::create_symlink("../secret_depth.pgm", seq / "link_depth.pgm");
  const std::vector<std::pair<std::string, std::string>> lists = {
      {"0 rgb.ppm 0 ../secret_depth.pgm\n", "climbs out"},
      {"0 rgb.ppm 0 " + (in_ / "secret_depth.pgm").string() + "\n", "absolute"},
      {"0 rgb.ppm 0 link_depth.pgm\n", "symbolic link"},
  };
  for (const auto& [list, says] : lists) {
    SCOPED_TRACE(list);
    writeFile(seq / "associations.txt", list);
    const fs::path rec = out_ / "rec";
    const CliRun r = run({"live", seq.string(), "--headless", "--rate", "max", "--record", rec.string()});
    expectRefused(r, 1, {says});
    EXPECT_FALSE(fs::exists(rec)) << "nothing recorded, no empty recording left";
  }
  // A frame list that is a FIFO is not a list to read (reading one waits for a writer for ever): passed over, and
  // the folder, with no frames besides, is refused at once.
  const fs::path piped = in_ / "piped";
  fs::create_directory(piped);
  ASSERT_EQ(::mkfifo((piped / "rgbd.match").c_str(), 0600), 0);
  expectRefused(run({"live", piped.string(), "--headless"}), 1, {"no frames"});
}

// A recording paused for 1,000 s between two frames, played in real time: the pause is shortened (and said so),
// so the run ends in a moment. 5,000 frames that cannot be read: the error comes at once, not after their 167 s.
TEST_F(Hostile, PausesAndUnreadableFramesDoNotStallAStream) {
  const fs::path paused = in_ / "paused";
  fs::create_directory(paused);
  writeFile(paused / "frame_20240101T000000.000000.pcd", planePcd());
  writeFile(paused / "frame_20240101T001640.000000.pcd", planePcd());  // 16 min 40 s = 1,000 s later
  const CliRun p = run({"live", paused.string(), "--headless", "--rate", "realtime", "--supervoxels", "vccs"});
  EXPECT_EQ(p.exitCode, 0) << p.err;
  EXPECT_TRUE(contains(p.out, "1 pause longer than 1 s played as 1 s")) << p.out;
  expectBounded(p);

  const fs::path empty = in_ / "empty";
  fs::create_directory(empty);
  for (int k = 0; k < 5000; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "f%05d.pcd", k);
    writeFile(empty / name, "");
  }
  expectRefused(run({"live", empty.string(), "--headless", "--rate", "realtime"}), 1, {"no frame could be processed"});
  // A looping recording none of whose frames can be read ends too, instead of reporting them for ever.
  expectRefused(run({"live", empty.string(), "--headless", "--loop"}), 1, {"could be read"});
}

// ---- Models from anywhere: nothing outside the model's folder reaches the export ---------------------------------

// The model's buffer named five ways that all reach a file outside its folder: "..", its URL-encoded form, an
// absolute path, a link in the folder pointing out, and a name found only in the working directory (tinygltf
// looked there when the file was missing beside the model). Each is refused and no scene is written. The same
// model with its buffer beside it is placed, and its export holds the buffer's bytes: the search for the secret's
// bytes is one that finds what is there.
TEST_F(Hostile, AModelNeverCarriesAFileFromOutsideItsFolderIntoTheExport) {
  // One triangle, its positions in the buffer; the secret's hold a value no model here has (4242.5).
  auto buffer = [](float x) {
    const float pos[9] = {0, 0, 0, x, 0, 0, 0, x, 0};
    return std::string(reinterpret_cast<const char*>(pos), sizeof pos);
  };
  const std::string secret = buffer(4242.5f), inside = buffer(0.25f);
  writeFile(root_ / "secret.bin", secret);
  writeFile(root_ / "cwd_only.bin", secret);  // the run's working directory is root_
  const fs::path model = in_ / "model";
  fs::create_directory(model);
  writeFile(model / "inside.bin", inside);
  fs::create_symlink("../../secret.bin", model / "link.bin");
  auto gltf = [](const std::string& uri) {
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
           R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
           R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],)"
           R"("bufferViews":[{"buffer":0,"byteLength":36}],"buffers":[{"byteLength":36,"uri":")" +
           uri + R"("}]})";
  };
  arsurf::test::RunOptions inRoot;
  inRoot.cwd = root_;
  for (const std::string& uri : {std::string("../../secret.bin"), std::string("%2e%2e/%2e%2e/secret.bin"),
                                (root_ / "secret.bin").string(), std::string("link.bin"), std::string("cwd_only.bin")}) {
    SCOPED_TRACE(uri);
    writeFile(model / "hostile.gltf", gltf(uri));
    const fs::path glb = out_ / "scene.glb";
    const CliRun r = run({"place", kRoom, (model / "hostile.gltf").string(), "--out", glb.string()}, inRoot);
    expectRefused(r, 1, {"hostile.gltf"});
    EXPECT_FALSE(fs::exists(glb));
    for (const auto& f : fs::directory_iterator(out_))  // nothing at all, let alone the secret
      EXPECT_EQ(arsurf::test::readAll(f.path()).find(secret), std::string::npos) << f.path();
  }
  writeFile(model / "fine.gltf", gltf("inside.bin"));
  const fs::path glb = out_ / "fine.glb";
  const CliRun ok = run({"place", kRoom, (model / "fine.gltf").string(), "--out", glb.string()}, inRoot);
  ASSERT_EQ(ok.exitCode, 0) << ok.err;
  const std::string exported = arsurf::test::readAll(glb);
  EXPECT_NE(exported.find(inside), std::string::npos) << "the search finds a buffer that is in the export";
  EXPECT_EQ(exported.find(secret), std::string::npos);
}

}  // namespace
