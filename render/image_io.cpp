#include "render/image_io.hpp"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

namespace hyperdog::render {

namespace {

// zlib level 6 with libpng's adaptive filters: small files (the README pictures) at a modest cost.
constexpr int kPngCompression = 6;

// A FILE* closed when it goes out of scope.
struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

void write_png(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<size_t>(image.width) * image.height * 3) {
    throw RenderError("writing " + path + ": image has no pixels or the wrong buffer size");
  }
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "wb"));
  if (!file) throw RenderError("cannot write PNG file " + path + ": " + std::strerror(errno));

  // libpng reports errors through longjmp; everything with a destructor lives outside it.
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw RenderError("writing " + path + ": out of memory in libpng");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw RenderError("writing PNG file " + path + " failed (disk full or I/O error)");
  }
  png_init_io(png, file.get());
  png_set_compression_level(png, kPngCompression);
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) png_write_row(png, image.pixel(0, y));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(file.get()) != 0) throw RenderError("writing PNG file " + path + ": " + std::strerror(errno));
}

PngSequenceWriter::PngSequenceWriter(std::string dir) : dir_(std::move(dir)) {
  // Create the directory, then write and remove a probe file.
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec || !std::filesystem::is_directory(dir_)) {
    throw RenderError("cannot create frame directory " + dir_ + (ec ? ": " + ec.message() : ": not a directory"));
  }
  const std::string probe = dir_ + "/.hyperdog_write_probe";
  std::FILE* f = std::fopen(probe.c_str(), "wb");
  if (!f) throw RenderError("frame directory " + dir_ + " is not writable: " + std::strerror(errno));
  std::fclose(f);
  std::filesystem::remove(probe, ec);
}

std::string PngSequenceWriter::frame_path(int64_t k) const {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06lld.png", static_cast<long long>(k));
  return dir_ + "/" + name;
}

std::string PngSequenceWriter::write(const Image& image) {
  std::string path = frame_path(next_);
  write_png(path, image);
  ++next_;
  return path;
}

}  // namespace hyperdog::render
