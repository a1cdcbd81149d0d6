// The scenario file's `terrain` section -> TerrainSpec: the ground, then pieces in order
// (slope, steps, box, heightfield from a PNG or CSV file, rough). Format: scenarios/README.md.

#include "sim/scenario/terrain_yaml.hpp"

#include <png.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;
constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kMaxSlope_deg = 60.0;
constexpr int kMaxCount = 1000;            // steps
constexpr int kMaxSide = 4096;             // grid samples along x or y
constexpr size_t kMaxSamples = 4'000'000;  // grid samples in all (32 MB of heights)
constexpr double kMaxSize_m = 1000.0;      // lengths, widths, heights of a piece
constexpr double kMaxCell_m = 10.0;        // grid spacing

const Range kPosition{-kMaxPosition_m, kMaxPosition_m, "m"};
const Range kAngle{-kMaxAngle_deg, kMaxAngle_deg, "deg"};

// A required number in (0, max].
double positive(YamlMap& m, const std::string& key, double max = kMaxSize_m) {
  const double v = m.required_number(key);
  if (!(v > 0.0)) m.fail(key, "must be positive");
  m.check(key, v, {0.0, max, "m", true});
  return v;
}

double positive_or(YamlMap& m, const std::string& key, double fallback, double max) {
  return m.has(key) ? positive(m, key, max) : fallback;
}

// In [0, max].
double non_negative(YamlMap& m, const std::string& key, double fallback, double max, const char* unit) {
  const double v = m.number(key, fallback);
  if (v < 0.0) m.fail(key, "must be >= 0");
  m.check(key, v, {0.0, max, unit});
  return v;
}

Eigen::Vector3d vector3(YamlMap& m, const std::string& key, const Eigen::Vector3d& fallback, const Range& range) {
  if (!m.has(key)) return fallback;
  const std::vector<double> v = m.numbers(key, 3, range);
  return {v[0], v[1], v[2]};
}

// A piece's surface name (default: its kind) and friction (default: the ground's).
void surface_keys(YamlMap& m, const std::string& kind, const TerrainSpec& t, std::string& name, double& friction) {
  name = m.string("name", kind);
  if (name.empty() || name == "*") m.fail("name", "must be a name other than '*'");
  friction = non_negative(m, "friction", t.ground_friction, kMaxFriction, "");
}

// slope: {angle_deg, length_m, start_x_m, center_y_m, width_m, plateau_m, down, friction, name}
void read_slope(YamlMap& m, TerrainSpec& t) {
  m.allow({"angle_deg", "length_m", "start_x_m", "center_y_m", "width_m", "plateau_m", "down", "friction", "name"});
  SlopeSpec s;
  const double angle_deg = m.required_number("angle_deg");
  if (!(angle_deg > 0.0 && angle_deg < kMaxSlope_deg)) m.fail("angle_deg", "must be in (0, 60) degrees");
  s.angle_rad = angle_deg * kDegToRad;
  s.length_m = positive(m, "length_m");
  s.start_x_m = m.number("start_x_m", 0.0, kPosition);
  s.center_y_m = m.number("center_y_m", 0.0, kPosition);
  s.width_m = positive_or(m, "width_m", 1.0, kMaxSize_m);
  s.plateau_m = non_negative(m, "plateau_m", 0.0, kMaxSize_m, "m");
  s.down = m.boolean("down", false);
  surface_keys(m, "slope", t, s.surface, s.friction);
  m.finish();
  for (TerrainBox& b : slope_boxes(s)) t.boxes.push_back(std::move(b));
}

// steps: {rise_m, run_m, count, start_x_m, center_y_m, width_m, top_m, down, friction, name}
void read_steps(YamlMap& m, TerrainSpec& t) {
  m.allow({"rise_m", "run_m", "count", "start_x_m", "center_y_m", "width_m", "top_m", "down", "friction", "name"});
  StepsSpec s;
  s.rise_m = positive(m, "rise_m");
  const double count = m.number("count", 1.0);
  if (!(count >= 1.0 && count <= kMaxCount && count == std::floor(count)))
    m.fail("count", "must be a whole number in [1, 1000]");
  s.count = static_cast<int>(count);
  if (s.count > 1 && !m.has("run_m")) m.fail("run_m", "stairs (count > 1) need run_m, the tread depth");
  s.run_m = positive_or(m, "run_m", s.run_m, kMaxSize_m);
  s.start_x_m = m.number("start_x_m", 0.0, kPosition);
  s.center_y_m = m.number("center_y_m", 0.0, kPosition);
  s.width_m = positive_or(m, "width_m", 1.0, kMaxSize_m);
  s.top_m = positive_or(m, "top_m", 1.0, kMaxSize_m);
  s.down = m.boolean("down", false);
  surface_keys(m, "steps", t, s.surface, s.friction);
  m.finish();
  for (TerrainBox& b : steps_boxes(s)) t.boxes.push_back(std::move(b));
}

// box: {size_m, position_m, rpy_deg, friction, name}
void read_box(YamlMap& m, TerrainSpec& t) {
  m.allow({"size_m", "position_m", "rpy_deg", "friction", "name"});
  TerrainBox b;
  if (!m.has("size_m")) m.fail("size_m", "a box needs size_m [x, y, z]");
  const std::vector<double> size = m.numbers("size_m", 3);
  b.size_m = Eigen::Vector3d(size[0], size[1], size[2]);
  if ((b.size_m.array() <= 0.0).any()) m.fail("size_m", "must be positive");
  for (double v : size) m.check("size_m", v, {0.0, kMaxSize_m, "m", true});
  if (!m.has("position_m")) m.fail("position_m", "a box needs position_m [x, y, z] (its centre)");
  b.pose.translation() = vector3(m, "position_m", Eigen::Vector3d::Zero(), kPosition);
  const Eigen::Vector3d rpy = vector3(m, "rpy_deg", Eigen::Vector3d::Zero(), kAngle) * kDegToRad;
  b.pose.linear() =
      (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  surface_keys(m, "box", t, b.surface, b.friction);
  m.finish();
  t.boxes.push_back(std::move(b));
}

// ---------------------------------------------------------------------------------------------
// Height files. Both read like a map seen from above: the first image row or CSV line is the
// +y edge (grid row rows - 1), the first column the -x edge (grid column 0).

class HeightFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Heights {
  int rows = 0, cols = 0;
  std::vector<double> values;  // grid order: values[r * cols + c], r = 0 at the -y edge
};

// `image`: sizes read "W x H px", else "R rows x C columns".
void check_size(uint64_t rows, uint64_t cols, bool image) {
  const std::string size = image ? std::to_string(cols) + " x " + std::to_string(rows) + " px"
                                 : std::to_string(rows) + " rows x " + std::to_string(cols) + " columns";
  if (rows > kMaxSide || cols > kMaxSide || rows * cols > kMaxSamples)
    throw HeightFileError("wrong size: " + size + ", at most 4096 on a side and 4 million in all");
  if (rows < 2 || cols < 2) throw HeightFileError("wrong size: " + size + ", a heightfield needs at least 2 x 2");
}

// libpng reports errors by longjmp. Each function that calls it sets its own jump point and
// holds only trivial locals; the caller owns the structs and the file.
struct PngErrorText {
  char text[200] = "";
};

void png_on_error(png_structp png, png_const_charp message) {
  auto* e = static_cast<PngErrorText*>(png_get_error_ptr(png));
  std::snprintf(e->text, sizeof e->text, "%s", message);
  png_longjmp(png, 1);
}

void png_on_warning(png_structp, png_const_charp) {}

struct PngHeader {
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, color_type = 0;
};

bool png_read_header(png_structp png, png_infop info, FILE* file, PngHeader* h) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  int interlace = 0;
  png_get_IHDR(png, info, &h->width, &h->height, &h->bit_depth, &h->color_type, &interlace, nullptr, nullptr);
  if (h->color_type == PNG_COLOR_TYPE_GRAY && h->bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  return true;
}

bool png_read_pixels(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

// A grayscale PNG, 0 -> 0 and full scale -> height_m.
Heights read_png(const std::string& path, double height_m) {
  struct Owner {
    FILE* file = nullptr;
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~Owner() {
      if (png) png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
      if (file) std::fclose(file);
    }
  } o;
  o.file = std::fopen(path.c_str(), "rb");
  if (!o.file) throw HeightFileError("cannot open the file");
  png_byte signature[8] = {};
  if (std::fread(signature, 1, 8, o.file) != 8 || png_sig_cmp(signature, 0, 8) != 0)
    throw HeightFileError("not a PNG file");
  PngErrorText error;
  o.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, png_on_error, png_on_warning);
  if (o.png) o.info = png_create_info_struct(o.png);
  if (!o.png || !o.info) throw HeightFileError("libpng could not start");
  PngHeader h;
  if (!png_read_header(o.png, o.info, o.file, &h)) throw HeightFileError(std::string("unreadable PNG: ") + error.text);
  if (h.color_type != PNG_COLOR_TYPE_GRAY)
    throw HeightFileError("must be a grayscale PNG (8 or 16 bit, no alpha, no palette)");
  check_size(h.height, h.width, true);
  const int cols = static_cast<int>(h.width), rows = static_cast<int>(h.height);
  const size_t row_bytes = png_get_rowbytes(o.png, o.info);
  std::vector<png_byte> pixels(row_bytes * rows);
  std::vector<png_bytep> row_ptrs(rows);
  for (int r = 0; r < rows; ++r) row_ptrs[r] = pixels.data() + row_bytes * r;
  if (!png_read_pixels(o.png, row_ptrs.data())) throw HeightFileError(std::string("unreadable PNG: ") + error.text);
  // Image row 0 (top) is the +y edge.
  const bool wide = h.bit_depth == 16;
  const double full_scale = wide ? 65535.0 : 255.0;
  Heights out;
  out.rows = rows;
  out.cols = cols;
  out.values.resize(static_cast<size_t>(rows) * cols);
  for (int i = 0; i < rows; ++i) {
    const png_byte* p = row_ptrs[i];
    double* dst = out.values.data() + static_cast<size_t>(rows - 1 - i) * cols;
    for (int c = 0; c < cols; ++c) {
      const unsigned v = wide ? (unsigned{p[2 * c]} << 8) | p[2 * c + 1] : p[c];
      dst[c] = v / full_scale * height_m;
    }
  }
  return out;
}

// Heights in metres, comma-separated, one row per line; blank lines and `#` lines skipped.
// Errors name the CSV file's line.
Heights read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw HeightFileError("cannot open the file");
  std::vector<std::vector<double>> lines;
  int first_line = 0;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::string at = path + ":" + std::to_string(number) + ": ";
    std::vector<double> row;
    size_t start = 0;
    while (true) {
      const size_t comma = line.find(',', start);
      std::string token = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      const size_t b = token.find_first_not_of(" \t"), e = token.find_last_not_of(" \t");
      token = b == std::string::npos ? "" : token.substr(b, e - b + 1);
      const std::string which = "value " + std::to_string(row.size() + 1);
      if (token.empty()) throw HeightFileError(at + which + " is empty");
      const char* begin = token.data() + (token[0] == '+' ? 1 : 0);
      double v = 0.0;
      const auto [end, ec] = std::from_chars(begin, token.data() + token.size(), v);
      if (ec != std::errc() || end != token.data() + token.size())
        throw HeightFileError(at + which + " '" + token + "' is not a number");
      if (!std::isfinite(v)) throw HeightFileError(at + which + " '" + token + "' is not finite");
      row.push_back(v);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (lines.empty()) first_line = number;
    if (!lines.empty() && row.size() != lines.front().size())
      throw HeightFileError(at + std::to_string(row.size()) + " values, but the first row (line " +
                            std::to_string(first_line) + ") has " + std::to_string(lines.front().size()));
    lines.push_back(std::move(row));
    if (lines.size() > static_cast<size_t>(kMaxSide) || lines.front().size() > static_cast<size_t>(kMaxSide))
      check_size(lines.size(), lines.front().size(), false);
  }
  check_size(lines.size(), lines.empty() ? 0 : lines.front().size(), false);
  const int rows = static_cast<int>(lines.size()), cols = static_cast<int>(lines.front().size());
  Heights out;
  out.rows = rows;
  out.cols = cols;
  out.values.resize(static_cast<size_t>(rows) * cols);
  for (int i = 0; i < rows; ++i)
    std::copy(lines[i].begin(), lines[i].end(), out.values.begin() + static_cast<size_t>(rows - 1 - i) * cols);
  return out;
}

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// heightfield: {file, cell_m, height_m (PNG only), origin_m, friction, name}
void read_heightfield(YamlMap& m, TerrainSpec& t, const fs::path& dir) {
  m.allow({"file", "cell_m", "height_m", "origin_m", "friction", "name"});
  if (!m.has("file")) m.fail("file", "a heightfield needs a file (.png or .csv), relative to the scenario");
  const YAML::Node file_node = m.take("file");
  if (!file_node.IsScalar() || file_node.Scalar().empty()) m.fail(file_node, "file", "must be a file name");
  const std::string file = file_node.Scalar();
  const std::string path = (fs::path(file).is_absolute() ? fs::path(file) : dir / file).lexically_normal().string();
  const std::string ext = lower_extension(path);
  if (ext != ".png" && ext != ".csv") m.fail("file", "must be a .png image or a .csv file, got '" + file + "'");
  const bool image = ext == ".png";
  TerrainGrid g;
  g.cell_m = positive(m, "cell_m", kMaxCell_m);
  double height_m = 0.0;
  if (image) {
    height_m = positive(m, "height_m");
  } else if (m.has("height_m")) {
    m.fail("height_m", "only for images: a CSV file holds heights in metres");
  }
  g.origin_m = vector3(m, "origin_m", Eigen::Vector3d::Zero(), kPosition);
  surface_keys(m, "heightfield", t, g.surface, g.friction);
  m.finish();
  std::error_code ec;  // a file-system error (a name too long) is bad input, like a missing file
  if (!fs::is_regular_file(path, ec))
    m.fail(file_node, "file",
           (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory
                ? "cannot read the file (" + ec.message() + "): "
                : "file not found: ") +
               path);
  Heights h;
  try {
    h = image ? read_png(path, height_m) : read_csv(path);
  } catch (const HeightFileError& e) {
    // CSV messages carry their own FILE:LINE; image messages name the file.
    const std::string what = e.what();
    const std::string head = what.rfind(path + ":", 0) == 0 ? what : path + ": " + what;
    std::string at = where(m.file(), file_node);
    at.resize(at.size() - 2);  // without its ": "
    throw ScenarioError(head + " (key '" + m.full("file") + "' at " + at + ")");
  }
  g.rows = h.rows;
  g.cols = h.cols;
  g.heights_m = std::move(h.values);
  t.grids.push_back(std::move(g));
}

// rough: {amplitude_m, size_m, cell_m, origin_m, wavelength_m, edge_m, seed, friction, name}
void read_rough(YamlMap& m, TerrainSpec& t, uint64_t scenario_seed) {
  m.allow({"amplitude_m", "size_m", "cell_m", "origin_m", "wavelength_m", "edge_m", "seed", "friction", "name"});
  RoughSpec r;
  r.amplitude_m = positive(m, "amplitude_m");
  if (!m.has("size_m")) m.fail("size_m", "a rough patch needs size_m [x, y]");
  const std::vector<double> size = m.numbers("size_m", 2);
  if (!(size[0] > 0.0 && size[1] > 0.0)) m.fail("size_m", "must be positive");
  for (double v : size) m.check("size_m", v, {0.0, kMaxSize_m, "m", true});
  r.size_x_m = size[0];
  r.size_y_m = size[1];
  r.cell_m = positive_or(m, "cell_m", r.cell_m, kMaxCell_m);
  if (r.cell_m > std::min(r.size_x_m, r.size_y_m)) m.fail("cell_m", "must not exceed the patch's size");
  const double cols = std::floor(r.size_x_m / r.cell_m) + 1, rows = std::floor(r.size_y_m / r.cell_m) + 1;
  if (cols > kMaxSide || rows > kMaxSide || cols * rows > static_cast<double>(kMaxSamples))
    m.fail("cell_m", "too fine for the patch: at most 4096 samples on a side and 4 million in all");
  r.origin_m = vector3(m, "origin_m", Eigen::Vector3d::Zero(), kPosition);
  r.wavelength_m = positive_or(m, "wavelength_m", r.wavelength_m, kMaxSize_m);
  r.edge_m = non_negative(m, "edge_m", 0.0, kMaxSize_m, "m");
  r.seed = m.unsigned_integer("seed", scenario_seed);
  surface_keys(m, "rough", t, r.surface, r.friction);
  m.finish();
  t.grids.push_back(rough_grid(r));
}

}  // namespace

void read_terrain(YamlMap& top, Scenario& s) {
  if (!top.has("terrain")) return;
  YamlMap t = top.map("terrain");
  t.allow({"ground", "pieces"});
  TerrainSpec& spec = s.terrain;
  // The ground: true / false, or a map with its friction and surface name.
  if (t.has("ground")) {
    const YAML::Node g = t.take("ground");
    if (g.IsMap()) {
      YamlMap gm(g, t.file(), t.full("ground"));
      gm.allow({"friction", "name"});
      spec.ground_plane = true;
      spec.ground_friction = non_negative(gm, "friction", spec.ground_friction, kMaxFriction, "");
      spec.ground_surface = gm.string("name", spec.ground_surface);
      if (spec.ground_surface.empty() || spec.ground_surface == "*") gm.fail("name", "must be a name other than '*'");
      gm.finish();
    } else {
      bool on = true;
      if (!g.IsScalar() || !YAML::convert<bool>::decode(g, on))
        t.fail(g, "ground", "must be true, false or a map {friction, name}");
      spec.ground_plane = on;
    }
  }
  // The pieces, in order; each a one-key map naming its kind.
  if (t.has("pieces")) {
    const YAML::Node list = t.take("pieces");
    if (!list.IsSequence()) t.fail(list, "pieces", "must be a list of pieces");
    const fs::path dir = fs::path(s.path).parent_path();
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string prefix = t.full("pieces") + "[" + std::to_string(i) + "]";
      YamlMap piece(list[i], t.file(), prefix);
      const std::string kind =
          piece.only_key({"slope", "steps", "box", "heightfield", "rough"},
                         "must be one of slope, steps, box, heightfield or rough (exactly one key)");
      YamlMap m = piece.map(kind);
      if (kind == "slope")
        read_slope(m, spec);
      else if (kind == "steps")
        read_steps(m, spec);
      else if (kind == "box")
        read_box(m, spec);
      else if (kind == "heightfield")
        read_heightfield(m, spec, dir);
      else
        read_rough(m, spec, s.seed);
      piece.finish();
    }
  }
  t.finish();
}

}  // namespace hyperdog::sim
