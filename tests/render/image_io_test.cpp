// PNG output read back with libpng; frame sequences; unwritable paths.
#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <filesystem>

#include "render/image_io.hpp"

namespace hyperdog::render {
namespace {

// Reads an 8-bit RGB PNG with libpng's simplified API.
Image read_png(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  Image img;
  if (!png_image_begin_read_from_file(&png, path.c_str())) return img;
  png.format = PNG_FORMAT_RGB;
  img.width = static_cast<int>(png.width);
  img.height = static_cast<int>(png.height);
  img.rgb.resize(PNG_IMAGE_SIZE(png));
  png_image_finish_read(&png, nullptr, img.rgb.data(), 0, nullptr);
  return img;
}

Image gradient(int w, int h) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgb.resize(static_cast<size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t* p = img.pixel(x, y);
      p[0] = static_cast<uint8_t>(x * 4);
      p[1] = static_cast<uint8_t>(y * 4);
      p[2] = static_cast<uint8_t>(x ^ y);
    }
  }
  return img;
}

TEST(ImageIo, PngRoundTripsTopRowFirst) {
  const std::string path = (std::filesystem::temp_directory_path() / "hyperdog_render_test.png").string();
  const Image img = gradient(40, 30);
  write_png(path, img);
  const Image back = read_png(path);
  EXPECT_EQ(back.width, 40);
  EXPECT_EQ(back.height, 30);
  EXPECT_EQ(back.rgb, img.rgb);
  std::filesystem::remove(path);
}

TEST(ImageIo, UnwritablePngPathIsAnErrorNamingIt) {
  const std::string path = "/nonexistent_hyperdog_dir/x.png";
  try {
    write_png(path, gradient(8, 8));
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(ImageIo, FrameSequenceIsNumberedAndChecksItsDirectory) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hyperdog_render_test_frames";
  std::filesystem::remove_all(dir);
  PngSequenceWriter frames((dir / "sub").string());  // created, nested
  EXPECT_EQ(frames.write(gradient(8, 8)), (dir / "sub" / "frame_000000.png").string());
  EXPECT_EQ(frames.write(gradient(8, 8)), (dir / "sub" / "frame_000001.png").string());
  EXPECT_TRUE(std::filesystem::exists(dir / "sub" / "frame_000001.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "sub" / ".hyperdog_write_probe"));
  std::filesystem::remove_all(dir);
  // A directory under a regular file cannot exist.
  const std::string file = (std::filesystem::temp_directory_path() / "hyperdog_render_test_file").string();
  std::fclose(std::fopen(file.c_str(), "w"));
  try {
    PngSequenceWriter bad(file + "/frames");
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find(file + "/frames"), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace hyperdog::render
