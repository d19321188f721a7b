// Pictures: the PNG exists, has the asked size and shows the paper's four colours in plausible proportions; no way
// to render is a clear error, never a crash.
#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <algorithm>

#include <array>
#include <filesystem>

#include "cli_runner.hpp"
#include "fixtures.hpp"
#include "hexdom/error.hpp"
#include "hexdom/picture.hpp"

namespace fs = std::filesystem;

namespace {

struct Image {
  int width = 0, height = 0;
  std::array<std::size_t, hexdom::cell_type_count> by_type{};  // pixels of each cell type's colour (any shade)
  std::size_t background = 0, other = 0;
};

// Classifies every pixel by hue: the shading changes brightness, not which of the four colours a face has.
Image read_png(const fs::path& path) {
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* img = reader->GetOutput();
  Image r;
  int dims[3];
  img->GetDimensions(dims);
  r.width = dims[0];
  r.height = dims[1];
  const int channels = img->GetNumberOfScalarComponents();
  const auto* px = static_cast<const unsigned char*>(img->GetScalarPointer());
  for (int i = 0; i < dims[0] * dims[1]; ++i) {
    const int R = px[i * channels], G = px[i * channels + 1], B = px[i * channels + 2];
    const int hi = std::max({R, G, B}), lo = std::min({R, G, B});
    using hexdom::CellType;
    if (R == 255 && G == 255 && B == 255)
      ++r.background;
    else if (hi - lo < 16 && lo > 50)
      ++r.by_type[static_cast<int>(CellType::hex)];
    else if (R > 100 && G > 0.6 * R && B < 0.35 * R)
      ++r.by_type[static_cast<int>(CellType::tet)];
    else if (R > 80 && G < 0.35 * R && B < 0.35 * R)
      ++r.by_type[static_cast<int>(CellType::prism)];
    else if (G > 60 && R < 0.5 * G && B < 0.5 * G)
      ++r.by_type[static_cast<int>(CellType::pyramid)];
    else
      ++r.other;
  }
  return r;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("hexdom_picture_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

}  // namespace

TEST(Picture, ParseCut) {
  EXPECT_EQ(hexdom::parse_cut("y").normal, (hexdom::Vec3{0, 1, 0}));
  const hexdom::Vec3 n = hexdom::parse_cut("0,0,-2").normal;
  EXPECT_DOUBLE_EQ(n[2], -1.0);
  for (const char* bad : {"w", "1,2", "0,0,0", "1,2,3,4", "a,b,c"}) {
    try {
      hexdom::parse_cut(bad);
      ADD_FAILURE() << bad;
    } catch (const hexdom::Error& e) {
      EXPECT_EQ(e.code(), hexdom::ExitCode::usage) << bad;
    }
  }
}

// The paper's Fig. 6 at a coarse size: every cell type shows, hexahedra the most, at the asked size.
TEST(Picture, MeshCutShowsTheFourColours) {
  const fs::path png = scratch("cut.png"), mesh = scratch("cut.vtu");
  const CommandResult r =
      run_hexdom("-q mesh " + fixtures::data("paper/cube_hemisphere_h0.05.stl") + " --size 0.12 -o " + mesh.string() +
                 " --picture " + png.string() + " --picture-size 640x480 --cut y");
  ASSERT_EQ(r.code, 0) << r.err;
  const Image img = read_png(png);
  EXPECT_EQ(img.width, 640);
  EXPECT_EQ(img.height, 480);
  std::size_t painted = 0;
  for (std::size_t n : img.by_type) painted += n;
  ASSERT_GT(painted, 640u * 480u / 10) << "the mesh fills a tenth of the picture at least";
  for (int t = 0; t < hexdom::cell_type_count; ++t)
    EXPECT_GT(img.by_type[t], painted / 500) << hexdom::cell_type_name(static_cast<hexdom::CellType>(t));
  const std::size_t hexes = img.by_type[static_cast<int>(hexdom::CellType::hex)];
  for (int t = 0; t < hexdom::cell_type_count - 1; ++t) EXPECT_GT(hexes, img.by_type[t]);
  EXPECT_GT(hexes, painted / 3) << "hexahedra fill most of the cut at about 74 % by volume";
}

// The pixels of the rows [from, to) of a PNG (counted from the bottom, as VTK does) that are coloured: far from grey.
std::size_t coloured_pixels(const fs::path& path, int from, int to) {
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* img = reader->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  const int channels = img->GetNumberOfScalarComponents();
  const auto* px = static_cast<const unsigned char*>(img->GetScalarPointer());
  std::size_t n = 0;
  for (int y = from; y < to; ++y)
    for (int x = 0; x < dims[0]; ++x) {
      const unsigned char* c = px + (y * dims[0] + x) * channels;
      n += std::max({c[0], c[1], c[2]}) - std::min({c[0], c[1], c[2]}) > 40;
    }
  return n;
}

// --picture-color quality: viridis from dark blue to yellow (the hexahedra near 1, yellow), with a colour bar; the
// caption and the title in strips of their own, where no cell is drawn.
TEST(Picture, QualityColoursAndTextsBesideTheModel) {
  const fs::path png = scratch("quality.png"), typed = scratch("typed.png"), mesh = scratch("quality.vtu");
  const std::string args = "-q mesh " + fixtures::data("paper/cube_hemisphere_h0.05.stl") + " --size 0.1 -o " +
                           mesh.string() + " --picture-size 640x480 --picture ";
  CommandResult r = run_hexdom(args + png.string() + " --picture-color quality");
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_hexdom(args + typed.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const Image q = read_png(png), t = read_png(typed);
  // Viridis has no grey, red or green of the type colours' kind: the hexahedra's grey is gone, yellow (high) is there.
  EXPECT_LT(q.by_type[static_cast<int>(hexdom::CellType::hex)],
            t.by_type[static_cast<int>(hexdom::CellType::hex)] / 10);
  EXPECT_GT(q.by_type[static_cast<int>(hexdom::CellType::tet)], 640u * 480u / 20) << "yellow: scaled Jacobian 1";
  EXPECT_GT(q.other, 640u * 480u / 200) << "the blues and greens of the poorer cells and the bar";
  // The strips (a font of 480 / 32 = 15 px, 1.8 of it: 27 rows at the bottom and at the top) hold text only.
  for (const fs::path& p : {png, typed}) {
    EXPECT_EQ(coloured_pixels(p, 0, 26), 0u) << p;
    EXPECT_EQ(coloured_pixels(p, 480 - 26, 480), 0u) << p;
  }
  EXPECT_GT(coloured_pixels(png, 26, 480 - 26), 640u * 480u / 10);
  r = run_hexdom(args + png.string() + " --picture-color rainbow");
  EXPECT_EQ(r.code, 2) << r.err;
}

// compare: frontal and smooth side by side, each panel the given width.
TEST(Picture, CompareSideBySide) {
  const fs::path png = scratch("compare.png");
  const CommandResult r = run_hexdom("-q compare " + fixtures::data("paper/cube_h0.1.stl") + " --size 0.25 --picture " +
                                     png.string() + " --picture-size 400x300");
  ASSERT_EQ(r.code, 0) << r.err;
  const Image img = read_png(png);
  EXPECT_EQ(img.width, 400);
  EXPECT_EQ(img.height, 300);
  EXPECT_GT(img.by_type[static_cast<int>(hexdom::CellType::hex)], 400u * 300u / 10);
}

TEST(Picture, FieldSmoothness) {
  const fs::path png = scratch("field.png");
  const CommandResult r =
      run_hexdom("-q field " + fixtures::data("paper/cube_hemisphere_h0.05.stl") + " --size 0.15 -o " +
                 scratch("field.vtu").string() + " --picture " + png.string() + " --picture-size 320x240");
  ASSERT_EQ(r.code, 0) << r.err;
  const Image img = read_png(png);
  EXPECT_EQ(img.width, 320);
  EXPECT_GT(img.other + img.by_type[static_cast<int>(hexdom::CellType::prism)], 320u * 240u / 20)
      << "the colour map's red and blues, not the cell colours";
}

// No display and no Xvfb: exit 6 with one line that says why, and neither the picture nor the mesh written (a
// command's outputs are all written or none).
TEST(Picture, NoWayToRenderIsAClearError) {
  const fs::path png = scratch("none.png");
  fs::remove(png);
  fs::remove(scratch("none.vtu"));
  const CommandResult r = run_hexdom("-q mesh " + fixtures::data("paper/cube_h0.1.stl") + " --size 0.25 -o " +
                                         scratch("none.vtu").string() + " --picture " + png.string(),
                                     "env -u DISPLAY PATH=/nonexistent");
  EXPECT_EQ(r.code, static_cast<int>(hexdom::ExitCode::write_failed)) << r.err;
  EXPECT_NE(r.err.find("cannot render"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(png.string()), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(png));
  EXPECT_FALSE(fs::exists(scratch("none.vtu")));
  EXPECT_EQ(run_hexdom("mesh x.stl -o y.vtu --picture y.jpg").code, 2);
  EXPECT_EQ(run_hexdom("mesh x.stl -o y.vtu --picture y.png --picture-size 12by4").code, 2);
}
