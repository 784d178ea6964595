// grove report's 3-D view (app/report_viewer.cc) without a browser: each run's layers from its
// files, in the world frame, coloured by what the LADAR hit; a missing or unreadable file is a
// layer absent, and the page says so; no view without a layer; without the viewer built, the
// report is still made and says what the view needs. The grove binary runs from a copy, with or
// without a stand-in viewer beside it, so that the test does not depend on the build's three.js.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include "core/file_io.h"
#include "support/test_support.h"

namespace grove {
namespace {

namespace fs = std::filesystem;

// `grove report ARGS` in `dir` by a copy of the binary in dir/bin, a stand-in viewer in its data
// (dir/share/virtual-grove, as installed: core/data_dir.h) or not.
int Report(const fs::path& dir, bool with_viewer, const std::string& args) {
  fs::remove_all(dir / "bin");
  fs::remove_all(dir / "share");
  fs::create_directories(dir / "bin");
  fs::copy_file(GROVE_BINARY, dir / "bin/grove");
  if (with_viewer) testing::WriteText(dir / "share/virtual-grove/viewer/grove-viewer.js", "/* the viewer */\n");
  const int status = std::system(("cd '" + dir.string() + "' && bin/grove report " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void MakeRun(const fs::path& run) {
  testing::WriteText(run / "metrics.json", R"({"volumetry": {"trees": 1}})");
  // a beam that returned nothing, one on tree 2's leaf 5 (class 3), one on the ground (class 1)
  testing::WriteText(run / "truth/ladar_clean.csv",
                     "t_s,scan,beam,range_m,id,ox_m,oy_m,oz_m,dx,dy,dz\n"
                     "0,0,0,81,0,1,-3,0.8,0,1,0\n"
                     "0.1,0,1,2.5,805437445,1,-3,0.8,0,1,0\n"
                     "0.2,0,2,1.6,268435456,1,-3,0.8,0,0.6,-0.5\n");
  testing::WriteText(run / "recon/vertices.csv",
                     "method,frame,id,x_m,y_m,z_m,true_x_m,true_y_m,true_z_m,error_m,views\n"
                     "dlt,0,1,0.12,0.2,0.3,0.1,0.2,0.25,0.07,2\n"  // first, but the larger error: not shown at first
                     "plucker,0,1,0.1,0.2,0.3,0.1,0.2,0.25,0.05,2\n");
  testing::WriteText(run / "truth/vehicle_path.tum", "# world_from_vehicle\n0 -1 -3 0.5 0 0 0 1\n1 0 -3 0.5 0 0 0 1\n");
  testing::WriteText(run / "truth/camera_poses.tum", "0 1 2\n");  // not a pose
}

TEST(ReportViewerTest, LayersOfARunInTheWorldFrame) {
  testing::ScratchDir dir;
  MakeRun(dir.path() / "run");
  testing::WriteText(dir.path() / "bare/metrics.json", "{}");
  ASSERT_EQ(Report(dir.path(), true, "run bare --out rep"), 0);
  EXPECT_EQ(core::ReadFile(dir.path() / "rep/viewer/grove-viewer.js"), "/* the viewer */\n");
  const std::string js = core::ReadFile(dir.path() / "rep/viewer/run-1.data.js");
  EXPECT_NE(js.find("(window.groveViewerData = window.groveViewerData || {})[\"run-1\"] = {\ntitle:\"run\",\nlayers:["),
            std::string::npos)
      << js;
  // o + range · d, grouped ground first, then by tree
  EXPECT_NE(js.find("{id:\"ladar_clean\",label:\"LADAR returns, by what they hit (2 returns)\",kind:\"points\","
                    "visible:true,size:0.05,\ngroups:[{label:\"ground\",colour:\"#8a8a8a\"},{label:\"tree 2\","
                    "colour:\"#4363d8\"}],\ngroup:[1,0],\npositions:[1,-0.5,0.8,1,-2.04,0]}"),
            std::string::npos)
      << js;
  EXPECT_NE(js.find("{id:\"recon_plucker\",label:\"reconstructed: plucker (1 points)\",kind:\"points\",visible:true,"
                    "size:0.02,colour:\"#f032e6\",\npositions:[0.1,0.2,0.3]}"),
            std::string::npos)
      << js;
  EXPECT_NE(js.find("{id:\"recon_dlt\",label:\"reconstructed: dlt (1 points)\",kind:\"points\",visible:false,"),
            std::string::npos);
  // the true positions once, however many methods found the point
  EXPECT_NE(js.find("label:\"true positions of the reconstructed points (1 points)\",kind:\"points\",visible:false,"
                    "size:0.02,colour:\"#ffffff\",\npositions:[0.1,0.2,0.25]}"),
            std::string::npos)
      << js;
  EXPECT_NE(js.find("{id:\"vehicle_path\",label:\"vehicle path (2 poses)\",kind:\"path\",visible:true,size:0.05,"
                    "colour:\"#202020\",\npositions:[-1,-3,0.5,0,-3,0.5]}"),
            std::string::npos)
      << js;
  EXPECT_EQ(js.find("camera_path"), std::string::npos);
  EXPECT_EQ(js.substr(js.size() - 14), "],\nglb:null};\n");
  EXPECT_FALSE(fs::exists(dir.path() / "rep/viewer/run-2.data.js"));  // the bare run: nothing to show

  const std::string html = core::ReadFile(dir.path() / "rep/report.html");
  EXPECT_NE(html.find("<div class=\"grove-viewer\" data-key=\"run-1\" data-src=\"viewer/run-1.data.js\">"), std::string::npos);
  EXPECT_NE(html.find("Not in this folder: the grove (<code>truth/grove.glb</code>);"), std::string::npos) << html;
  EXPECT_NE(html.find("the camera path (<code>truth/camera_poses.tum</code>: run/truth/camera_poses.tum:1:"), std::string::npos)
      << html;
  EXPECT_NE(html.find("<p>No 3-D view: this folder holds none of its layers: the grove"), std::string::npos);
  // the viewer once, after the last view
  EXPECT_EQ(html.find("<script src=\"viewer/grove-viewer.js\"></script>"),
            html.rfind("<script src=\"viewer/grove-viewer.js\"></script>"));
  EXPECT_GT(html.find("<script src=\"viewer/grove-viewer.js\"></script>"), html.find("data-key=\"run-1\""));

  // From the folders alone: the same bytes again.
  ASSERT_EQ(Report(dir.path(), true, "run bare --out rep2"), 0);
  EXPECT_EQ(core::ReadFile(dir.path() / "rep2/viewer/run-1.data.js"), js);
}

TEST(ReportViewerTest, WithoutTheViewerTheReportSaysWhatItNeeds) {
  testing::ScratchDir dir;
  MakeRun(dir.path() / "run");
  ASSERT_EQ(Report(dir.path(), false, "run --out rep"), 0);
  const std::string html = core::ReadFile(dir.path() / "rep/report.html");
  EXPECT_NE(html.find("The 3-D view needs three.js: run <code>scripts/install-deps.sh</code>"), std::string::npos) << html;
  EXPECT_EQ(html.find("grove-viewer.js"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir.path() / "rep/viewer"));
}

}  // namespace
}  // namespace grove
