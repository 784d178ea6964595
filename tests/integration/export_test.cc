// `grove export`: every format read back by a reader that is not ours — the independent checker
// tests/outside/check_export.py (numpy, OpenCV) and COLMAP itself — on a small rendered run with
// occluders and a spinning LADAR; and every refusal, with nothing written.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/file_io.h"
#include "core/ids.h"
#include "core/recording.h"
#include "support/metrics.h"
#include "support/test_support.h"

namespace grove {
namespace {

namespace fs = std::filesystem;

constexpr const char* kScenario = R"(name: export
seed: 11
grove:
  rows: 1
  trees_per_row: 2
  tree_spacing_m: 4.0
  row_spacing_m: 6.0
  leaves: {area_density_m2_per_m3: 1.0}
  fruit: {per_tree: 40}
  occluders: {spacing_m: 2.0}
platform:
  type: vehicle
  vehicle: {path: alley, first_alley: 0, speed_mps: 0.8, start_margin_m: 1.0, duration_s: 2.0,
            camera_mount: {z_m: 0.8, yaw_deg: 90}}
sensors:
  camera: {preset: dissertation_table_8_1, fps: 4}
  ladar: {pattern: spinning_3d, channels: 4, azimuth_steps: 90, rate_hz: 5}
)";

// A run folder "run" under `dir`: 9 frames of 2 trees with occluders, 10 spinning scans.
void MakeRun(const fs::path& dir) {
  testing::WriteText(dir / "export.yaml", kScenario);
  const auto r = testing::RunGrove("run export.yaml --out run --quiet", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

testing::CommandResult Check(const std::string& format, const fs::path& dir, const std::string& out,
                             const std::string& flags = "") {
  return testing::RunCommand(
      "/usr/bin/python3 -I '" GROVE_SOURCE_DIR "/tests/outside/check_export.py' " + format + " run " + out + " " + flags, dir);
}

bool HaveColmap() {
  return std::system("command -v colmap >/dev/null 2>&1") == 0;
}

TEST(ExportTest, EveryFormatReadsBackInAnOutsideReader) {
  testing::ScratchDir dir;
  MakeRun(dir.path());
  struct Case {
    std::string format, flags;
  };
  const std::vector<Case> cases = {{"coco", ""},   {"coco", "--leaves"},       {"yolo", ""},       {"yolo-seg", ""},
                                   {"colmap", ""}, {"colmap", "--poses true"}, {"nerfstudio", ""}, {"nerfstudio", "--poses true"},
                                   {"kitti", ""}};
  int k = 0;
  for (const Case& c : cases) {
    const std::string out = "out" + std::to_string(k++);
    const auto e = testing::RunGrove("export run --format " + c.format + " " + c.flags + " --out " + out, dir.path());
    ASSERT_EQ(e.exit_code, 0) << c.format << " " << c.flags << ": " << e.err;
    EXPECT_EQ(e.out, out + "\n");
    EXPECT_NE(e.err.find("grove export: " + c.format + (c.format == "kitti" ? ": 10 scans" : ": 9 frames")), std::string::npos)
        << e.err;
    EXPECT_TRUE(fs::exists(dir.path() / out / "README.txt"));
    const auto r = Check(c.format, dir.path(), out, c.flags);
    EXPECT_EQ(r.exit_code, 0) << c.format << " " << c.flags << ":\n" << r.out << r.err;
    EXPECT_NE(r.out.find("check_export " + c.format + ": ok"), std::string::npos) << r.out << r.err;
  }
  // The default folder is RUN/export/FORMAT.
  const auto d = testing::RunGrove("export run --format kitti", dir.path());
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_TRUE(fs::exists(dir.path() / "run/export/kitti/velodyne/000009.bin"));
}

// truth/ids and truth/depth are the delivered (distorted) frame's pixels, as core/recording.h
// says: a fruit's centre projected through the lens lands on its own id, at its depth, where the
// pinhole without the lens (k1 −0.67) mostly misses.
TEST(ExportTest, TheIdsAndDepthAreThoseOfTheDeliveredPixels) {
  testing::ScratchDir dir;
  MakeRun(dir.path());
  const fs::path run = dir.path() / "run";
  const core::CameraModel camera = core::ReadIntrinsics(run);
  const std::vector<core::StampedPose> poses = core::ReadPoses(run, core::files::kTrueCameraPoses);
  const std::vector<core::TrueFruit> fruits = core::ReadTrueFruits(run);
  int lens_hits = 0, pinhole_hits = 0, depth_right = 0;
  for (size_t f = 0; f < poses.size(); ++f) {
    const core::Image ids = core::ReadFrameImage(run, core::files::kTrueIdImage, static_cast<int>(f));
    const core::Image depth = core::ReadFrameImage(run, core::files::kTrueDepth, static_cast<int>(f));
    const auto id_at = [&](const Eigen::Vector2d& p, int* mm) -> std::uint32_t {
      const int x = static_cast<int>(std::lround(p.x())), y = static_cast<int>(std::lround(p.y()));
      if (x < 0 || y < 0 || x >= ids.width || y >= ids.height) return 0;
      *mm = *depth.Pixel16(x, y);
      return core::IdFromRgba(ids.Pixel8(x, y));
    };
    for (const core::TrueFruit& fruit : fruits) {
      const Eigen::Vector3d c = poses[f].pose.Inverse() * fruit.center;
      const auto lens = camera.Project(c), pinhole = camera.ProjectUndistorted(c);
      int mm = 0, unused = 0;
      if (lens && id_at(*lens, &mm) == fruit.id) {
        ++lens_hits;
        depth_right += std::abs(mm / 1000.0 - c.z()) <= fruit.radius_m + 0.002;
      }
      if (pinhole && id_at(*pinhole, &unused) == fruit.id) ++pinhole_hits;
    }
  }
  EXPECT_GT(lens_hits, 30);
  EXPECT_EQ(depth_right, lens_hits);
  EXPECT_LT(pinhole_hits * 2, lens_hits) << pinhole_hits << " of " << lens_hits;
}

// The checker is no rubber stamp: one mask run, one pose digit or one point changed fails it.
TEST(ExportTest, TheOutsideCheckFailsOnAWrongExport) {
  testing::ScratchDir dir;
  MakeRun(dir.path());
  for (const char* f : {"coco", "colmap", "kitti"}) {
    ASSERT_EQ(testing::RunGrove(std::string("export run --format ") + f + " --out " + f, dir.path()).exit_code, 0);
  }
  // COCO: the first annotation's bbox one pixel wider.
  std::string coco = core::ReadFile(dir.path() / "coco/annotations.json");
  const size_t at = coco.find("\"bbox\":[");
  ASSERT_NE(at, std::string::npos);
  const size_t comma = coco.find(',', coco.find(',', at) + 1);  // after x and y: the width
  const size_t end = coco.find(',', comma + 1);
  coco.replace(comma + 1, end - comma - 1, std::to_string(std::stoi(coco.substr(comma + 1, end - comma - 1)) + 1));
  testing::WriteText(dir.path() / "coco/annotations.json", coco);
  EXPECT_EQ(Check("coco", dir.path(), "coco").exit_code, 1);
  // COLMAP: cx half a pixel off (the Recording's convention written as COLMAP's).
  std::string cameras = core::ReadFile(dir.path() / "colmap/model/cameras.txt");
  std::istringstream in(cameras.substr(cameras.rfind("\n1 ") + 1));
  std::string id, model, w, h, fx, fy, cx;
  in >> id >> model >> w >> h >> fx >> fy >> cx;
  const size_t cx_at = cameras.rfind(" " + cx + " ");
  cameras.replace(cx_at + 1, cx.size(), std::to_string(std::stod(cx) - 0.5));
  testing::WriteText(dir.path() / "colmap/model/cameras.txt", cameras);
  EXPECT_EQ(Check("colmap", dir.path(), "colmap").exit_code, 1);
  // KITTI: the last point of scan 0 dropped.
  const fs::path bin = dir.path() / "kitti/velodyne/000000.bin";
  const std::string points = core::ReadFile(bin);
  ASSERT_GE(points.size(), 16u);
  core::WriteFileAtomic(bin, points.substr(0, points.size() - 16));
  EXPECT_EQ(Check("kitti", dir.path(), "kitti").exit_code, 1);
}

// Reads a COLMAP images.txt: image id → its line's fields.
std::map<int, std::vector<std::string>> ColmapImages(const fs::path& file) {
  std::map<int, std::vector<std::string>> images;
  std::istringstream in(core::ReadFile(file));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream f(line);
    std::vector<std::string> fields;
    for (std::string v; f >> v;) fields.push_back(v);
    if (fields.size() == 10) images[std::stoi(fields[0])] = fields;
  }
  return images;
}

std::string Analyze(const fs::path& dir, const std::string& model) {
  const auto r = testing::RunCommand("QT_QPA_PLATFORM=offscreen colmap model_analyzer --path " + model + " 2>&1", dir);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  return r.out;
}

// COLMAP reads the model, and projects each true fruit centre through it where the Recording's
// camera model does: point_filtering keeps every observation at 0.01 px (COLMAP recomputes each
// reprojection error from cameras.txt and images.txt), and keeps none with cx half a pixel off.
TEST(ExportTest, ColmapReadsTheModelAndProjectsTheFruitWhereWeDo) {
  if (!HaveColmap()) GTEST_SKIP() << "no colmap; run scripts/install-deps.sh --test";
  testing::ScratchDir dir;
  MakeRun(dir.path());
  ASSERT_EQ(testing::RunGrove("export run --format colmap --out colmap", dir.path()).exit_code, 0);
  const std::string analysis = Analyze(dir.path(), "colmap/model");
  EXPECT_NE(analysis.find("Cameras: 1"), std::string::npos) << analysis;
  EXPECT_NE(analysis.find("Images: 9"), std::string::npos) << analysis;

  const core::CameraModel camera = core::ReadIntrinsics(dir.path() / "run");
  const std::vector<core::StampedPose> poses = core::ReadPoses(dir.path() / "run", core::files::kCameraPoses);
  const std::vector<core::TrueFruit> fruits = core::ReadTrueFruits(dir.path() / "run");
  // Per image the fruit centres it sees inside the frame, as COLMAP's pixels (ours + 0.5).
  std::map<int, std::vector<std::pair<int, Eigen::Vector2d>>> seen;  // frame → (fruit, pixel)
  std::map<int, std::vector<std::pair<int, int>>> tracks;            // fruit → (image id, index)
  for (size_t f = 0; f < poses.size(); ++f) {
    const core::Rigid3d cw = poses[f].pose.Inverse();
    for (size_t k = 0; k < fruits.size(); ++k) {
      const std::optional<Eigen::Vector2d> p = camera.Project(cw * fruits[k].center);
      if (!p || p->x() < 0 || p->y() < 0 || p->x() > camera.width - 1 || p->y() > camera.height - 1) continue;
      tracks[static_cast<int>(k)].push_back({static_cast<int>(f) + 1, static_cast<int>(seen[static_cast<int>(f)].size())});
      seen[static_cast<int>(f)].push_back({static_cast<int>(k), *p + Eigen::Vector2d(0.5, 0.5)});
    }
  }
  std::string points3d = "# fruit centres\n";
  int written = 0;
  std::map<int, int> point_of;  // fruit → POINT3D_ID (tracks of two views or more)
  for (const auto& [k, track] : tracks) {
    if (track.size() < 2) continue;
    point_of[k] = ++written;
    const Eigen::Vector3d& c = fruits[static_cast<size_t>(k)].center;
    std::ostringstream line;
    line.precision(17);
    line << written << " " << c.x() << " " << c.y() << " " << c.z() << " 255 128 0 0";
    for (const auto& [image, index] : track) line << " " << image << " " << index;
    points3d += line.str() + "\n";
  }
  ASSERT_GT(written, 20);
  const std::map<int, std::vector<std::string>> images = ColmapImages(dir.path() / "colmap/model/images.txt");
  ASSERT_EQ(images.size(), poses.size());
  std::string images_txt;
  for (const auto& [id, fields] : images) {
    for (const std::string& v : fields) images_txt += v + " ";
    images_txt += "\n";
    std::ostringstream obs;
    obs.precision(17);
    for (const auto& [k, pixel] : seen[id - 1]) {
      obs << pixel.x() << " " << pixel.y() << " " << (point_of.count(k) ? point_of[k] : -1) << " ";
    }
    images_txt += obs.str() + "\n";
  }
  const std::string cameras = core::ReadFile(dir.path() / "colmap/model/cameras.txt");
  for (const bool shifted : {false, true}) {
    const fs::path model = dir.path() / (shifted ? "shifted" : "fruit");
    fs::create_directories(model);
    std::string c = cameras;
    if (shifted) {  // cx as the Recording states it, without COLMAP's half pixel
      std::istringstream in(c.substr(c.rfind("\n1 ") + 1));
      std::string id, name, w, h, fx, fy, cx;
      in >> id >> name >> w >> h >> fx >> fy >> cx;
      c.replace(c.rfind(" " + cx + " ") + 1, cx.size(), std::to_string(std::stod(cx) - 0.5));
    }
    testing::WriteText(model / "cameras.txt", c);
    testing::WriteText(model / "images.txt", images_txt);
    testing::WriteText(model / "points3D.txt", points3d);
    const fs::path filtered = model.string() + "_filtered";
    fs::create_directories(filtered);
    const auto r = testing::RunCommand("QT_QPA_PLATFORM=offscreen colmap point_filtering --input_path " + model.string() +
                                           " --output_path " + filtered.string() +
                                           " --max_reproj_error 0.01 --min_tri_angle 0 --min_track_len 2 2>&1",
                                       dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const std::string after = Analyze(dir.path(), filtered.string());
    const std::string expect = "Points: " + std::to_string(shifted ? 0 : written) + "\n";
    EXPECT_NE(after.find(expect), std::string::npos) << (shifted ? "shifted: " : "") << after;
  }
}

// What the export adds to cx and cy is COLMAP's own convention: its feature extractor finds blobs
// drawn at known centres half a pixel on (tests/outside/colmap_pixel_convention.py).
TEST(ExportTest, ColmapPutsThePixelCentresHalfAPixelOn) {
  if (!HaveColmap()) GTEST_SKIP() << "no colmap; run scripts/install-deps.sh --test";
  testing::ScratchDir dir;
  const auto r = testing::RunCommand(
      "/usr/bin/python3 -I '" GROVE_SOURCE_DIR "/tests/outside/colmap_pixel_convention.py' " + dir.path().string(), dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("colmap_pixel_convention: ok"), std::string::npos) << r.out << r.err;
}

// Each refusal names what is wrong, exits 2 and writes nothing.
TEST(ExportTest, RefusalsNameWhatIsWrongAndWriteNothing) {
  testing::ScratchDir dir;
  MakeRun(dir.path());
  struct Refusal {
    std::string args, says;
  };
  fs::copy(dir.path() / "run", dir.path() / "no_ids", fs::copy_options::recursive);
  fs::remove(dir.path() / "no_ids/truth/ids/000000.png");
  fs::copy(dir.path() / "run", dir.path() / "no_later_ids", fs::copy_options::recursive);
  fs::remove(dir.path() / "no_later_ids/truth/ids/000004.png");
  fs::copy(dir.path() / "run", dir.path() / "skew", fs::copy_options::recursive);
  std::string intrinsics = core::ReadFile(dir.path() / "skew/camera/intrinsics.yaml");
  intrinsics.replace(intrinsics.find("skew: 0"), 7, "skew: 0.5");
  testing::WriteText(dir.path() / "skew/camera/intrinsics.yaml", intrinsics);
  fs::copy(dir.path() / "run", dir.path() / "short_poses", fs::copy_options::recursive);
  for (const char* file : {"camera/poses.tum", "truth/camera_poses.tum"}) {
    std::string tum = core::ReadFile(dir.path() / "short_poses" / file);
    tum.erase(tum.rfind('\n', tum.size() - 2) + 1);  // the last frame's pose
    testing::WriteText(dir.path() / "short_poses" / file, tum);
  }
  fs::copy(dir.path() / "run", dir.path() / "short_truth", fs::copy_options::recursive);
  fs::copy_file(dir.path() / "short_poses/truth/camera_poses.tum", dir.path() / "short_truth/truth/camera_poses.tum",
                fs::copy_options::overwrite_existing);
  fs::create_directories(dir.path() / "taken");
  const std::vector<Refusal> refusals = {
      {"export run", "export needs --format: one of coco, yolo, yolo-seg, colmap, nerfstudio, kitti"},
      {"export run --format pascal", "--format 'pascal' is none of coco, yolo"},
      {"export --format coco", "export takes one run folder"},
      {"export run other --format coco", "export takes one run folder"},
      {"export run --format coco --poses true --out x", "--poses is for colmap and nerfstudio, not coco"},
      {"export run --format colmap --poses estimated --out x", "--poses needs reported or true, got 'estimated'"},
      {"export run --format kitti --leaves --out x", "--leaves is for coco, yolo and yolo-seg, not kitti"},
      {"export nowhere --format coco --out x", "nowhere: is no run folder"},
      {"export no_ids --format coco --out x", "no_ids: a coco export needs truth/ids/NNNNNN.png, which the run lacks"},
      {"export no_later_ids --format yolo --out x", "no_later_ids/truth/ids/000004.png"},
      {"export skew --format colmap --out x", "skew/camera/intrinsics.yaml: skew: is 0.5"},
      {"export skew --format nerfstudio --out x", "nerfstudio's camera models have no skew"},
      {"export short_poses --format colmap --out x", "short_poses/camera/000008.png: has no pose: camera/poses.tum lists 8"},
      {"export short_truth --format nerfstudio --poses true --out x",
       "short_truth/truth/camera_poses.tum: 8 poses for 9 camera frames: one per frame"},
      {"export short_truth --format coco --out x", "short_truth/truth/camera_poses.tum: 8 poses for 9 camera frames"},
      {"export run --format coco --out taken", "taken"},
  };
  for (const Refusal& r : refusals) {
    const auto e = testing::RunGrove(r.args, dir.path());
    EXPECT_EQ(e.exit_code, 2) << r.args << ": " << e.err;
    EXPECT_NE(e.err.find(r.says), std::string::npos) << r.args << ":\n" << e.err;
    EXPECT_FALSE(fs::exists(dir.path() / "x")) << r.args;
    EXPECT_TRUE(fs::is_empty(dir.path() / "taken")) << r.args;
  }
  EXPECT_FALSE(fs::exists(dir.path() / "run/export"));
}

// Results written by Python (not by us) from the COCO export's own fruit boxes: `how` is
// "perfect" (each box, score 1), "shifted" (each moved right by half its width: IoU 1/3) or
// "points" (each box's centre as a point).
void WriteResults(const fs::path& dir, const std::string& how) {
  const std::string script = R"(import json, sys
a = json.load(open('coco/annotations.json'))
how = sys.argv[1]
out = []
for x in a['annotations']:
    if x['category_id'] not in (1, 2):
        continue
    b = x['bbox']
    d = {'image_id': x['image_id'], 'category_id': x['category_id'], 'score': 1.0}
    if how == 'points':
        d['point'] = [b[0] + b[2] / 2, b[1] + b[3] / 2]
    else:
        d['bbox'] = [b[0] + (b[2] / 2 if how == 'shifted' else 0), b[1], b[2], b[3]]
    out.append(d)
json.dump(out, open(how + '.json', 'w'))
)";
  testing::WriteText(dir / "results.py", script);
  const auto r = testing::RunCommand("/usr/bin/python3 -I results.py " + how, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

// The COCO export's own fruit boxes score perfectly, by the one-to-one score and by COCO's AP;
// moved by half their width (IoU 1/3) AP is 0 at every threshold; as points AP is not measured.
TEST(ScoreTest, TheExportsOwnBoxesScorePerfectlyAndShiftedOnesHaveNoAp) {
  testing::ScratchDir dir;
  MakeRun(dir.path());
  ASSERT_EQ(testing::RunGrove("export run --format coco --out coco", dir.path()).exit_code, 0);
  for (const char* how : {"perfect", "shifted", "points"}) WriteResults(dir.path(), how);
  const auto perfect = testing::RunGrove("score run --kind detections perfect.json", dir.path());
  ASSERT_EQ(perfect.exit_code, 0) << perfect.err;
  EXPECT_EQ(perfect.out, "run/scores/detections-perfect\n");
  EXPECT_NE(perfect.err.find("grove score: detections: F1 1.000 (chance 0.0"), std::string::npos) << perfect.err;
  EXPECT_NE(perfect.err.find("precision 1.000, recall 1.000, AP 1.000, AP50 1.000; 9 frames"), std::string::npos) << perfect.err;
  const std::string json = core::ReadFile(dir.path() / "run/scores/detections-perfect/score.json");
  EXPECT_NE(json.find("\"kind\": \"detections\""), std::string::npos);
  EXPECT_NE(json.find("\"ap\": 1.0,"), std::string::npos) << json;
  const auto shifted = testing::RunGrove("score run --kind detections shifted.json --out s", dir.path());
  ASSERT_EQ(shifted.exit_code, 0) << shifted.err;
  EXPECT_NE(shifted.err.find("AP 0.000, AP50 0.000"), std::string::npos) << shifted.err;
  const auto points = testing::RunGrove("score run --kind detections points.json --out p", dir.path());
  ASSERT_EQ(points.exit_code, 0) << points.err;
  EXPECT_NE(points.err.find("F1 1.000"), std::string::npos) << points.err;
  EXPECT_EQ(points.err.find("AP "), std::string::npos) << points.err;
  EXPECT_NE(core::ReadFile(dir.path() / "p/score.json").find("\"coco\": null"), std::string::npos);
  // Same run, same results: the same bytes.
  ASSERT_EQ(testing::RunGrove("score run --kind detections perfect.json --out again", dir.path()).exit_code, 0);
  EXPECT_EQ(core::ReadFile(dir.path() / "again/score.json"), json);
}

// A result file that is not a detection list, or names what the run has not, is refused at its
// JSON path; a run without truth, before anything is read; nothing is written.
TEST(ScoreTest, RefusalsNameTheLineOrPathAndWriteNothing) {
  testing::ScratchDir dir;
  MakeRun(dir.path());
  const std::vector<std::pair<std::string, std::string>> files = {
      {"not_json.json", "[{\"image_id\": 1,"},
      {"object.json", "{\"image_id\": 1}"},
      {"image0.json", "[{\"image_id\": 0, \"category_id\": 1, \"bbox\": [1, 2, 3, 4], \"score\": 0.9}]"},
      {"image10.json", "[{\"image_id\": 10, \"category_id\": 1, \"bbox\": [1, 2, 3, 4], \"score\": 0.9}]"},
      {"category.json", "[{\"image_id\": 1, \"category_id\": 9, \"bbox\": [1, 2, 3, 4], \"score\": 0.9}]"},
      {"bbox3.json", "[{\"image_id\": 1, \"category_id\": 1, \"bbox\": [1, 2, 3], \"score\": 0.9}]"},
      {"flat.json", "[{\"image_id\": 1, \"category_id\": 1, \"bbox\": [1, 2, 0, 4], \"score\": 0.9}]"},
      {"nan.json", "[{\"image_id\": 1, \"category_id\": 1, \"bbox\": [1, 2, \"3\", 4], \"score\": 0.9}]"},
      {"both.json", "[{\"image_id\": 1, \"category_id\": 1, \"bbox\": [1, 2, 3, 4], \"point\": [1, 2], \"score\": 1}]"},
      {"neither.json", "[{\"image_id\": 1, \"category_id\": 1, \"score\": 1}]"},
      {"noscore.json", "[{\"image_id\": 1, \"category_id\": 1, \"point\": [1, 2]}]"},
      {"bad.tum", "# t tx ty tz qx qy qz qw\n0 1 2 3 0 0 0\n"},
      {"huge.json", "[{\"image_id\": 1, \"category_id\": 1, \"bbox\": [1e308, 2, 1.7e308, 4], \"score\": 1}]"},
      {"tracks.csv", "track,frame,u,v\n1,8,1,2\n1,9,1,2\n"},
      {"utm.csv", "x,y,volume_m3\n370000.5,3280000.2,6\n"},
  };
  for (const auto& [name, text] : files) testing::WriteText(dir.path() / name, text);
  fs::copy(dir.path() / "run", dir.path() / "no_truth", fs::copy_options::recursive);
  fs::remove_all(dir.path() / "no_truth/truth");
  const std::vector<std::pair<std::string, std::string>> refusals = {
      {"score run --kind detections not_json.json --out x", "not_json.json:1:"},
      {"score run --kind detections object.json --out x", "object.json: not a JSON array of detections"},
      {"score run --kind detections image0.json --out x",
       "image0.json: [0].image_id: needs an image id (frame + 1) from 1 to 9, got 0"},
      {"score run --kind detections image10.json --out x", "from 1 to 9, got 10"},
      {"score run --kind detections category.json --out x", "[0].category_id: needs a category of the export from 1 to 5"},
      {"score run --kind detections bbox3.json --out x", "[0].bbox: needs 4 numbers, got [1,2,3]"},
      {"score run --kind detections flat.json --out x", "[0].bbox: needs a width and height over 0"},
      {"score run --kind detections huge.json --out x", "[0].bbox: its centre is past a number's range"},
      {"score run --kind detections nan.json --out x", "[0].bbox[2]: needs a finite number, got \"3\""},
      {"score run --kind detections both.json --out x", "[0]: has both bbox and point: give one"},
      {"score run --kind detections neither.json --out x", "[0]: has neither bbox nor point"},
      {"score run --kind detections noscore.json --out x", "[0]: has no score"},
      {"score run --kind detections missing.json --out x", "missing.json: "},
      {"score no_truth --kind detections both.json --out x", "no_truth: scoring detections needs truth/ids/NNNNNN.png"},
      {"score run both.json --out x", "score needs --kind: detections, points, volumes, tracks or trajectory"},
      {"score run --kind canopies both.json --out x",
       "--kind 'canopies' is not one grove scores: detections, points, volumes, tracks or trajectory"},
      {"score run --kind volumes both.json --out x", "both.json: not a GeoJSON FeatureCollection"},
      {"score run --kind volumes bad.tum --out x", "bad.tum: tree volumes are read from .csv or .geojson, not '.tum'"},
      {"score run --kind tracks both.json --against hull --out x", "--against is for --kind volumes"},
      {"score run --kind volumes bad.tum --against convex --out x", "--against needs hull or envelope, got 'convex'"},
      {"score run --kind tracks tracks.csv --out x", "tracks.csv:3: frame: needs a frame of the run from 0 to 8, got '9'"},
      {"score run --kind volumes utm.csv --out x",
       "utm.csv: no estimate falls on a tree of the run (within its crown's radius of its trunk, or by its number)"},
      {"score no_truth --kind volumes bad.tum --out x",
       "no_truth: scoring volumes needs truth/canopies.csv, which the run lacks"},
      {"score no_truth --kind tracks tracks.csv --out x", "no_truth: scoring tracks needs truth/ids/NNNNNN.png"},
      {"score run --kind detections --out x", "score takes a run folder and a result file"},
      {"score run --kind detections both.json --min-score high --out x", "--min-score needs a number, got 'high'"},
      {"score run --kind points both.json --min-score 0.5 --out x", "--min-score is for --kind detections"},
      {"score run --kind detections both.json --max-depth 2 --out x", "--max-depth is for --kind points"},
      {"score run --kind points both.json --out x", "both.json: a cloud is read from .ply"},
      {"score run --kind detections both.json --reference camera --out x", "--reference is for --kind trajectory"},
      {"score run --kind trajectory bad.tum --reference arm --out x", "--reference needs camera, ladar or vehicle, got 'arm'"},
      {"score run --kind trajectory bad.tum --out x", "bad.tum:2:"},
      {"score no_truth --kind trajectory bad.tum --reference ladar --out x",
       "no_truth: scoring trajectory needs truth/ladar_poses.tum, which the run lacks"},
      {"score no_truth --kind points both.json --out x", "no_truth: scoring points needs truth/ids/NNNNNN.png"},
  };
  for (const auto& [args, says] : refusals) {
    const auto e = testing::RunGrove(args, dir.path());
    EXPECT_EQ(e.exit_code, 2) << args << ": " << e.err;
    EXPECT_NE(e.err.find(says), std::string::npos) << args << ":\n" << e.err;
    EXPECT_FALSE(fs::exists(dir.path() / "x")) << args;
  }
  EXPECT_FALSE(fs::exists(dir.path() / "run/scores"));
}

// docs/tasks.md's "Score your own algorithm" examples, each run exactly as it is written there
// (testing::RunDocBlock). The detector and trajectory example:
TEST(ScoreTest, TheDocsDetectorExampleRunsAsWritten) {
  testing::ScratchDir dir;
  std::string readme;
  size_t close = 0;
  const auto r = testing::RunDocBlock("docs/tasks.md", "detections", dir.path(), &readme, &close);
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("detect_oranges: "), std::string::npos) << r.out;
  // What the page says it prints, and the row it says the report has.
  const size_t said = readme.find("It prints `", close);
  ASSERT_NE(said, std::string::npos);
  std::string line = readme.substr(said + 11, readme.find('`', said + 11) - said - 11);
  for (size_t at; (at = line.find('\n')) != std::string::npos;) line.replace(at, 1, " ");
  EXPECT_NE(r.err.find(line), std::string::npos) << "docs/tasks.md says: " << line << "\nthe run says:\n" << r.err;
  EXPECT_NE(core::ReadFile(dir.path() / "results/mine-report/report.md").find("| oranges (yours) |"), std::string::npos);
  const size_t traj = readme.find("prints `grove score: trajectory: ", close);
  ASSERT_NE(traj, std::string::npos);
  std::string traj_line = readme.substr(traj + 8, readme.find('`', traj + 8) - traj - 8);
  for (size_t at; (at = traj_line.find('\n')) != std::string::npos;) traj_line.replace(at, 1, " ");
  EXPECT_NE(r.err.find(traj_line), std::string::npos) << "docs/tasks.md says: " << traj_line << "\nthe run says:\n" << r.err;
  // The built-in detectors' detections (detection/detections.csv), scored again by a scorer written
  // from docs/concepts.md's "Scoring fruit detections" alone, give the built-in counts.
  const auto again = testing::RunCommand(
      "/usr/bin/python3 -I '" GROVE_SOURCE_DIR "/tests/outside/score_detections.py' results/mine", dir.path());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  testing::WriteText(dir.path() / "again.json", again.out);
  const std::map<std::string, double> theirs = testing::ReadMetrics(dir.path() / "again.json");
  const std::map<std::string, double> ours = testing::ReadMetrics(dir.path() / "results/mine/metrics.json");
  for (const char* detector : {"leaf_points", "shape", "colour"}) {
    const std::string d = detector, at = "detection." + d + ".all.";
    for (const auto& [key, mine] : std::vector<std::pair<std::string, std::string>>{{"detections", "detections"},
                                                                                    {"matched", "matched"},
                                                                                    {"ignored", "ignored"},
                                                                                    {"false_positives", "false_positives"},
                                                                                    {"ripe_visible", "ripe.visible"},
                                                                                    {"unripe_visible", "unripe.visible"},
                                                                                    {"ripe_matched", "ripe.matched"},
                                                                                    {"unripe_matched", "unripe.matched"}}) {
      EXPECT_EQ(theirs.at(d + "." + key), ours.at(at + mine)) << d << " " << key;
    }
  }
  EXPECT_GT(ours.at("detection.colour.all.matched"), 50);  // a case with matches, ignored and false positives
}

// A cloud written outside (tests/outside/true_cloud.py, numpy and OpenCV: frame 0's true depth back-projected through
// cv2.undistortPoints and its true pose, as binary PLY) lies on the true surface: accuracy under
// a millimetre, every point within 5 mm. COLMAP's own points3D.bin and PLY read back whole.
TEST(ScoreTest, ACloudOnTheTrueSurfaceScoresAsOneAndColmapsFilesRead) {
  testing::ScratchDir dir;
  MakeRun(dir.path());
  const auto py =
      testing::RunCommand("/usr/bin/python3 -I '" GROVE_SOURCE_DIR "/tests/outside/true_cloud.py' run depth0.ply", dir.path());
  ASSERT_EQ(py.exit_code, 0) << py.err;
  const auto r = testing::RunGrove("score run --kind points depth0.ply --max-depth 30", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "run/scores/points-depth0\n");
  const std::string json = core::ReadFile(dir.path() / "run/scores/points-depth0/score.json");
  const auto value = [&](const std::string& key) {
    const size_t at = json.find("\"" + key + "\": ");
    EXPECT_NE(at, std::string::npos) << key;
    return std::stod(json.substr(at + key.size() + 4));
  };
  EXPECT_LT(value("accuracy_median_m"), 0.001) << json;
  EXPECT_GT(value("precision_5mm"), 0.99) << json;
  EXPECT_GT(value("completeness_1in"), 0.05) << json;  // one frame of nine: part of what two cameras saw
  EXPECT_LT(value("completeness_1in"), 0.9) << json;
  EXPECT_EQ(value("outside"), 0) << json;

  if (!HaveColmap()) GTEST_SKIP() << "no colmap for its own files; run scripts/install-deps.sh --test";
  testing::WriteText(dir.path() / "m/cameras.txt", "1 PINHOLE 640 480 500 500 320 240\n");
  testing::WriteText(dir.path() / "m/images.txt", "1 1 0 0 0 0 0 0 1 a.png\n\n");
  testing::WriteText(dir.path() / "m/points3D.txt", "1 0.5 -0.25 1.75 10 20 30 0.1\n2 1 2 3 0 0 0 0\n3 -1 0 2.5 0 0 0 0\n");
  fs::create_directories(dir.path() / "bin");
  for (const char* type : {"BIN", "PLY"}) {
    const std::string out = std::string(type) == "BIN" ? "bin" : "m.ply";
    const auto c = testing::RunCommand("QT_QPA_PLATFORM=offscreen colmap model_converter --input_path m --output_path " + out +
                                           " --output_type " + type + " 2>&1",
                                       dir.path());
    ASSERT_EQ(c.exit_code, 0) << c.out;
  }
  for (const char* cloud : {"bin/points3D.bin", "m.ply"}) {
    const auto s = testing::RunGrove(
        std::string("score run --kind points ") + cloud + " --max-depth 30 --out s_" + fs::path(cloud).stem().string(),
        dir.path());
    ASSERT_EQ(s.exit_code, 0) << s.err;
    EXPECT_NE(s.err.find("; 3 points (0 beyond"), std::string::npos) << cloud << ": " << s.err;
  }
}

// scripts/colmap_peer.sh, the COLMAP peer, on the nine frames with the sequential matcher: its
// known-poses cloud lies within a few millimetres of the true surface, and the SfM row says that
// camera centres on a line leave its alignment's turn about the line free.
// The COLMAP example: COLMAP's clouds with the known poses and from its own SfM scored beside
// the run's built-in methods.
TEST(ScoreTest, TheColmapPeerScriptScoresColmapsClouds) {
  if (!HaveColmap()) GTEST_SKIP() << "no colmap; run scripts/install-deps.sh --test";
  testing::ScratchDir dir;
  std::string doc;
  size_t close = 0;
  const auto r = testing::RunDocBlock("docs/tasks.md", "colmap", dir.path(), &doc, &close);
  ASSERT_EQ(r.exit_code, 0);
  const fs::path peer = dir.path() / "results/short-colmap";
  const std::string table = core::ReadFile(peer / "table.md");
  const size_t row = table.find("| COLMAP, known poses | ");
  ASSERT_NE(row, std::string::npos) << table;
  EXPECT_LT(std::stod(table.substr(row + 23)), 5.0) << table;  // accuracy median, mm
  EXPECT_NE(table.find("| plucker | "), std::string::npos) << table;
  EXPECT_EQ(table.find("in the run"), std::string::npos) << table;  // every built-in method timed (recon/timing.csv)
  EXPECT_NE(table.find("| COLMAP SfM, aligned Sim(3) | "), std::string::npos) << table;
  for (const char* step : {"features", "matching", "triangulation", "sfm"}) {
    EXPECT_NE(core::ReadFile(peer / "timings.csv").find(std::string(step) + ","), std::string::npos) << step;
  }
  // A second peer folder of the same name is refused.
  EXPECT_EQ(testing::RunCommand("bash scripts/colmap_peer.sh results/short results/short-colmap", dir.path()).exit_code, 2);
}

// Tracks written outside (numpy and OpenCV: still world points under frame 0's pixels projected
// into every frame by cv2.projectPoints through the true poses and the lens) score 0 px, and
// 1 px when shifted by 1 px; OpenCV's own Lucas–Kanade (examples/track_features.py, as the
// docs/tasks.md runs it) scores within a few pixels, far below the stationary baseline.
TEST(ScoreTest, TracksOfStillPointsScoreZeroAndOpenCvsLucasKanadeTracks) {
  testing::ScratchDir dir;
  MakeRun(dir.path());
  const auto value = [&](const std::string& json, const std::string& row, const std::string& key) {
    const size_t at = json.find("\"" + key + "\": ", json.find("\"" + row + "\""));
    EXPECT_NE(at, std::string::npos) << row << " " << key << "\n" << json;
    return at == std::string::npos ? -1.0 : std::stod(json.substr(at + key.size() + 4));
  };
  for (const auto& [shift, want] : {std::pair<const char*, double>{"0", 0.0}, {"1", 1.0}}) {
    const std::string csv = std::string("still") + shift + ".csv";
    const auto py = testing::RunCommand(
        "/usr/bin/python3 -I '" GROVE_SOURCE_DIR "/tests/outside/true_tracks.py' run " + csv + " " + shift, dir.path());
    ASSERT_EQ(py.exit_code, 0) << py.err;
    const auto r = testing::RunGrove("score run --kind tracks " + csv, dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string json = core::ReadFile(dir.path() / "run/scores" / ("tracks-still" + std::string(shift)) / "score.json");
    const std::string row = std::string("still") + shift + " (yours)";
    EXPECT_NEAR(value(json, row, "median_error_px"), want, 1e-3) << json;
    EXPECT_NEAR(value(json, row, "p95_error_px"), want, 1e-3) << json;
    EXPECT_GE(value(json, row, "features"), 20) << json;
    EXPECT_GT(value(json, "stationary_" + row, "median_error_px"), 50) << json;  // the vehicle moves 0.2 m a frame
  }
  const auto lk =
      testing::RunCommand("/usr/bin/python3 -I '" GROVE_SOURCE_DIR "/examples/track_features.py' run lk.csv", dir.path());
  ASSERT_EQ(lk.exit_code, 0) << lk.err;
  EXPECT_NE(lk.out.find("track_features: "), std::string::npos) << lk.out;
  const auto r = testing::RunGrove("score run --kind tracks lk.csv", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string json = core::ReadFile(dir.path() / "run/scores/tracks-lk/score.json");
  EXPECT_LT(value(json, "lk (yours)", "median_error_px"), 2.0) << json;
  EXPECT_GT(value(json, "lk (yours)", "features"), 100) << json;
  EXPECT_GT(value(json, "stationary_lk (yours)", "median_error_px"), 50) << json;
  const auto report = testing::RunGrove("report run --out rep", dir.path());
  ASSERT_EQ(report.exit_code, 0) << report.err;
  const std::string md = core::ReadFile(dir.path() / "rep/report.md");
  EXPECT_NE(md.find("| lk (yours) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| stationary_lk (yours) |"), std::string::npos) << md;
}

// Tree volumes written by GDAL (ogr2ogr: a CSV in the grove's frame turned into WGS 84 GeoJSON)
// score their known errors; the built-in volumetry's own GeoJSON layer, scored as if made
// elsewhere, gives back the built-in rows on the same trees.
TEST(ScoreTest, TreeVolumesFromGdalScoreTheirKnownErrors) {
  testing::ScratchDir dir;
  testing::WriteText(dir.path() / "v.yaml", R"(name: volumes
seed: 11
grove:
  rows: 1
  trees_per_row: 3
  tree_spacing_m: 4.0
  row_spacing_m: 6.0
  missing_fraction: 0
  origin: {lat_deg: 29.64, lon_deg: -82.35, alt_m: 30}
  canopy: {height_m: [2.0, 2.6], radius_m: [1.1, 1.4]}
platform:
  type: vehicle
  vehicle: {path: serpentine, first_alley: 0, alleys: 2, alley_step: 1, speed_mps: 0.6,
            start_margin_m: 1.0, ladar_mount: {z_m: -0.25}}
sensors:
  camera: {preset: dissertation_table_7_1, fps: 0.05}
  ladar: {rate_hz: 5}
  gps: {preset: rtk}
pipeline:
  volumetry: {enabled: true}
)");
  const auto run = testing::RunGrove("run v.yaml --out run --quiet", dir.path());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // +10 %, −25 % and +40 % of each true hull, 0.3 m off the trunk; heights 0.1 m over.
  const std::vector<core::TrueCanopy> truth = core::ReadTrueCanopies(dir.path() / "run");
  ASSERT_EQ(truth.size(), 3u);
  const double off[] = {0.10, -0.25, 0.40};
  std::string csv = "name,x,y,volume_m3,height_m\n";
  for (size_t i = 0; i < truth.size(); ++i) {
    char line[200];
    std::snprintf(line, sizeof line, "t%d,%.4f,%.4f,%.6f,%.4f\n", truth[i].tree, truth[i].base.x() + 0.3, truth[i].base.y() - 0.2,
                  truth[i].hull_volume_m3 * (1 + off[i]), truth[i].height_m + 0.1);
    csv += line;
  }
  testing::WriteText(dir.path() / "est.csv", csv);
  const auto ogr = testing::RunCommand(
      "ogr2ogr -f GeoJSON est.geojson est.csv -oo X_POSSIBLE_NAMES=x -oo Y_POSSIBLE_NAMES=y -oo AUTODETECT_TYPE=YES "
      "-s_srs '+proj=ortho +lat_0=29.64 +lon_0=-82.35 +ellps=WGS84 +units=m' -t_srs EPSG:4326",
      dir.path());
  ASSERT_EQ(ogr.exit_code, 0) << ogr.err;
  const auto r = testing::RunGrove("score run --kind volumes est.geojson", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("volume_m3 median error +10.0 %, |p95| 40.0 %, within ±10 % 0.333 (n 3)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("height |error| median 0.100 m; 3 of 3 estimates one to one"), std::string::npos) << r.err;
  // The built-in's layer: its convex hull beside the built-in convex hull, on the same trees.
  const auto own = testing::RunGrove("score run --kind volumes run/volumetry/canopies.geojson --out own", dir.path());
  ASSERT_EQ(own.exit_code, 0) << own.err;
  const std::string json = core::ReadFile(dir.path() / "own/score.json");
  const auto median = [&](const std::string& row) {
    const size_t at = json.find("\"median_pct\": ", json.find("\"" + row + "\"", json.find("\"beside_built_in\"")));
    EXPECT_NE(at, std::string::npos) << row << "\n" << json;
    return at == std::string::npos ? 1e9 : std::stod(json.substr(at + 14));
  };
  EXPECT_NEAR(median("own convex_hull (yours)"), median("convex_hull (beside own)"), 0.01) << json;
  EXPECT_NEAR(median("own delaunay (yours)"), median("delaunay (beside own)"), 0.01) << json;
  const auto report = testing::RunGrove("report run --out rep", dir.path());
  ASSERT_EQ(report.exit_code, 0) << report.err;
  const std::string md = core::ReadFile(dir.path() / "rep/report.md");
  EXPECT_NE(md.find("| est (yours) | 10 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| mean_tree_est (yours) |"), std::string::npos) << md;
}

}  // namespace
}  // namespace grove
