// PNG with libpng, in-process: the atlas of almost every style, and most image maps. libpng
// reports errors by longjmp: each function that calls setjmp (probe_core, read_core, write_core)
// has only trivial locals of its own; the containers and libpng's state belong to its caller.
#include "image/png_io.h"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>

namespace stylc::image {
namespace {

struct ErrorText {
  char text[256] = {0};
};

void on_error(png_structp png, png_const_charp message) {
  auto* e = static_cast<ErrorText*>(png_get_error_ptr(png));
  // libpng's stdio reader says only "Read Error" when the file ends early.
  if (std::strcmp(message, "Read Error") == 0) message = "the file ends early (truncated)";
  std::snprintf(e->text, sizeof e->text, "%s", message);
  // "Read Error" -> "read Error", but a chunk name ("IDAT: CRC error") stays as it is.
  if (e->text[0] >= 'A' && e->text[0] <= 'Z' && e->text[1] >= 'a' && e->text[1] <= 'z')
    e->text[0] = static_cast<char>(e->text[0] - 'A' + 'a');
  std::longjmp(png_jmpbuf(png), 1);
}

void on_warning(png_structp, png_const_charp) {}

// Transforms that give 8- or 16-bit grey, grey+alpha, RGB or RGBA samples as stored.
void expand(png_structp png, png_infop info) {
  const int type = png_get_color_type(png, info);
  const int depth = png_get_bit_depth(png, info);
  if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (type == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (depth == 16) png_set_swap(png);  // to native (little-endian) 16-bit words
}

struct Reader {
  FILE* file = nullptr;
  double file_bytes = 0;
  png_structp png = nullptr;
  png_infop info = nullptr;
  ErrorText error;
  ~Reader() {
    if (png) png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    if (file) std::fclose(file);
  }
};

// libpng (1.6.39) allocates and clears an ancillary chunk (text, ICC profile) at the length it
// declares before reading it: a 641-byte file with a tEXt chunk claiming 2 GB took 2 GB and 9 s
// (found by the image fuzzer). Every chunk must fit in the file; checked before libpng reads any.
// The file is left just after the signature.
std::string chunk_problem(FILE* file, double file_bytes) {
  long at = 8;
  for (;;) {
    unsigned char head[8];
    if (std::fseek(file, at, SEEK_SET) != 0 || std::fread(head, 1, 8, file) != 8) break;  // libpng reports it
    const double length = static_cast<double>(static_cast<uint32_t>(head[0]) << 24 | head[1] << 16 | head[2] << 8 | head[3]);
    if (static_cast<double>(at) + 12 + length > file_bytes) {
      std::fseek(file, 8, SEEK_SET);
      return "truncated or corrupt: chunk '" + std::string(reinterpret_cast<const char*>(head + 4), 4) + "' claims " +
             std::to_string(static_cast<long long>(length)) + " bytes, more than the file has";
    }
    if (std::memcmp(head + 4, "IEND", 4) == 0) break;
    at += 12 + static_cast<long>(length);
  }
  std::fseek(file, 8, SEEK_SET);
  return {};
}

bool open_reader(Reader& r, const std::string& path, std::string& error) {
  r.file = std::fopen(path.c_str(), "rb");
  if (!r.file) {
    error = "cannot open the file";
    return false;
  }
  if (std::fseek(r.file, 0, SEEK_END) == 0) r.file_bytes = static_cast<double>(std::ftell(r.file));
  std::rewind(r.file);
  png_byte sig[8];
  if (std::fread(sig, 1, 8, r.file) != 8 || png_sig_cmp(sig, 0, 8) != 0) {
    error = "not a PNG file";
    return false;
  }
  r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &r.error, on_error, on_warning);
  r.info = r.png ? png_create_info_struct(r.png) : nullptr;
  if (!r.info) {
    error = "out of memory";
    return false;
  }
  png_init_io(r.png, r.file);
  png_set_sig_bytes(r.png, 8);
  if (std::string problem = chunk_problem(r.file, r.file_bytes); !problem.empty()) {
    error = problem;
    return false;
  }
  return true;
}

}  // namespace

bool is_png_path(const std::string& path) {
  const size_t dot = path.rfind('.');
  if (dot == std::string::npos) return false;
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return ext == "png";
}

namespace {

// The functions that call setjmp keep no automatic objects of their own that change after it:
// the caller owns every container and the Reader (whose error text libpng's handler fills).
bool probe_core(Reader& r, Info* out) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_read_info(r.png, r.info);
  expand(r.png, r.info);
  png_read_update_info(r.png, r.info);
  out->width = static_cast<int>(png_get_image_width(r.png, r.info));
  out->height = static_cast<int>(png_get_image_height(r.png, r.info));
  out->channels = png_get_channels(r.png, r.info);
  return true;
}

}  // namespace

bool png_probe(const std::string& path, Info& out, std::string& error) {
  Reader r;
  if (!open_reader(r, path, error)) return false;
  if (!probe_core(r, &out)) {
    error = r.error.text;
    return false;
  }
  return true;
}

namespace {

struct ReadBuffers {
  std::vector<unsigned char> row;    // one decoded row
  std::vector<unsigned char> whole;  // interlaced images only: every row is needed at once
  std::vector<png_bytep> pointers;
  std::string too_large;             // set instead of reading when the header asks too much
};

bool read_core(Reader& r, int only_row, size_t max_bytes, Info* out, std::vector<float>* pixels, ReadBuffers* b) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_read_info(r.png, r.info);
  const size_t stored_rowbytes = png_get_rowbytes(r.png, r.info);  // as the file holds them, before expand()
  expand(r.png, r.info);
  const int passes = png_set_interlace_handling(r.png);
  png_read_update_info(r.png, r.info);
  const png_uint_32 width = png_get_image_width(r.png, r.info), height = png_get_image_height(r.png, r.info);
  const int channels = png_get_channels(r.png, r.info);
  const int depth = png_get_bit_depth(r.png, r.info);
  const size_t rowbytes = png_get_rowbytes(r.png, r.info);
  const size_t rows_kept = only_row >= 0 ? 1 : height;
  // Checked from the header, before anything the size of the image is allocated.
  if (static_cast<double>(width) * rows_kept * channels * sizeof(float) > static_cast<double>(max_bytes) ||
      (passes > 1 && static_cast<double>(rowbytes) * height > static_cast<double>(max_bytes))) {
    b->too_large = "image too large: " + std::to_string(width) + "x" + std::to_string(height) +
                   (passes > 1 ? " interlaced" : "") + " (at most " + std::to_string(max_bytes >> 20) + " MiB decoded)";
    return false;
  }
  // Deflate expands at most 1032:1, so a file holds at most 1032 times its size in rows: a header
  // claiming more is a truncated or hostile file, refused before its size is allocated or decoded
  // (found by the image fuzzer: 1 KB claiming an interlaced 16384 x 65536 image took 2 GB).
  if (static_cast<double>(stored_rowbytes) * height > 1032.0 * r.file_bytes + 65536.0) {
    b->too_large = "truncated or corrupt: " + std::to_string(static_cast<long long>(r.file_bytes)) + " bytes cannot hold a " +
                   std::to_string(width) + "x" + std::to_string(height) + " image";
    return false;
  }
  if (only_row >= static_cast<int>(height)) {
    b->too_large = "row " + std::to_string(only_row) + " is outside the image (height " + std::to_string(height) + ")";
    return false;
  }
  *out = Info{static_cast<int>(width), static_cast<int>(height), channels};
  pixels->assign(static_cast<size_t>(width) * rows_kept * channels, 0.0f);
  const float scale = depth == 16 ? 1.0f / 65535.0f : 1.0f / 255.0f;
  auto convert = [&](const unsigned char* src, float* dst) {
    for (size_t i = 0; i < static_cast<size_t>(width) * channels; ++i) {
      uint16_t v = src[i];
      if (depth == 16) std::memcpy(&v, src + i * 2, 2);
      dst[i] = static_cast<float>(v) * scale;
    }
  };
  if (passes > 1) {
    b->whole.resize(rowbytes * height);
    b->pointers.resize(height);
    for (png_uint_32 y = 0; y < height; ++y) b->pointers[y] = b->whole.data() + y * rowbytes;
    png_read_image(r.png, b->pointers.data());
    for (size_t y = 0; y < rows_kept; ++y)
      convert(b->whole.data() + (only_row >= 0 ? only_row : y) * rowbytes, pixels->data() + y * width * channels);
    return true;
  }
  b->row.resize(rowbytes);
  const png_uint_32 last = only_row >= 0 ? static_cast<png_uint_32>(only_row) : height - 1;
  for (png_uint_32 y = 0; y <= last; ++y) {
    png_read_row(r.png, b->row.data(), nullptr);
    if (only_row < 0) convert(b->row.data(), pixels->data() + static_cast<size_t>(y) * width * channels);
    else if (y == last) convert(b->row.data(), pixels->data());
  }
  return true;
}

}  // namespace

bool png_read(const std::string& path, int only_row, size_t max_bytes, Info& out, std::vector<float>& pixels,
              std::string& error) {
  if (only_row < -1) {
    error = "row " + std::to_string(only_row) + " is outside the image";
    return false;
  }
  Reader r;
  ReadBuffers buffers;
  if (!open_reader(r, path, error)) return false;
  if (!read_core(r, only_row, max_bytes, &out, &pixels, &buffers)) {
    error = buffers.too_large.empty() ? std::string(r.error.text) : buffers.too_large;
    return false;
  }
  return true;
}

namespace {

struct Writer {
  FILE* file = nullptr;
  png_structp png = nullptr;
  png_infop info = nullptr;
  ErrorText error;
  ~Writer() {
    if (png) png_destroy_write_struct(&png, info ? &info : nullptr);
    if (file) std::fclose(file);
  }
};

bool write_core(Writer& w, int width, int height, int channels, int bit_depth, const void* data) {
  if (setjmp(png_jmpbuf(w.png))) return false;
  static const int kTypes[] = {0, PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA, PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGBA};
  png_init_io(w.png, w.file);
  png_set_IHDR(w.png, w.info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), bit_depth,
               kTypes[channels], PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(w.png, w.info);
  if (bit_depth == 16) png_set_swap(w.png);  // little-endian words (x86, ARM) to PNG's big-endian
  const size_t stride = static_cast<size_t>(width) * channels * (bit_depth / 8);
  for (int y = 0; y < height; ++y)
    png_write_row(w.png, static_cast<png_const_bytep>(data) + static_cast<size_t>(y) * stride);
  png_write_end(w.png, nullptr);
  return true;
}

}  // namespace

bool png_write(const std::string& path, int width, int height, int channels, int bit_depth, const void* data,
               std::string& error) {
  Writer w;
  w.file = std::fopen(path.c_str(), "wb");
  if (!w.file) {
    error = std::string("cannot create the file: ") + std::strerror(errno);
    return false;
  }
  w.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &w.error, on_error, on_warning);
  w.info = w.png ? png_create_info_struct(w.png) : nullptr;
  if (!w.info) {
    error = "out of memory";
    return false;
  }
  if (!write_core(w, width, height, channels, bit_depth, data)) {
    error = w.error.text;
    return false;
  }
  png_destroy_write_struct(&w.png, &w.info);
  w.png = nullptr;
  const int closed = std::fclose(w.file);
  w.file = nullptr;
  if (closed != 0) {
    error = std::string("cannot write the file: ") + std::strerror(errno);
    return false;
  }
  return true;
}

}  // namespace stylc::image
