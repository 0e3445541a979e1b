// PNG and PFM files (EXR in exr_io.cpp), and the dispatch by extension and signature.
//
// Reading treats the file as untrusted: it is read into memory under a size limit, dimensions are
// checked against fixed limits before any pixel buffer is allocated, and libpng's errors are
// caught with setjmp so a corrupt file yields an Error naming the file instead of a crash.
// Malformed or unsupported content is ErrorKind::input; failures of the OS (open, read, write,
// rename) are ErrorKind::runtime, except that a file to read that does not exist is the user's
// input (a bad path).

#include "io/image_io.h"

#include "io/exr_io.h"
#include "io/file_extension.h"
#include "io/output_file.h"

#include <png.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <new>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace glint {

namespace {

// Limits for untrusted input, checked from the header before any decoding. 32768 per side covers
// any render target we make; 2^27 pixels bound the decoded float RGBA image (16 bytes a pixel) at
// 2 GiB, the same budget the fuzzers enforce (-malloc_limit_mb=2048), so no header can make a
// reader allocate more. 16384 x 8192 is the largest square-ish image that passes. Files over
// 1 GiB are refused before reading.
constexpr uint64_t max_dimension = 32768;
constexpr uint64_t max_pixels = uint64_t(1) << 27;
constexpr uint64_t max_file_bytes = uint64_t(1) << 30;
// The most libpng may allocate for one ancillary chunk (text, ICC profile); libpng's default is
// unlimited in Debian's build.
constexpr uint64_t max_chunk_bytes = uint64_t(16) << 20;

// How much of a file read_image_header reads: a PNG signature and IHDR, or a PFM header. An EXR
// header lists every attribute before the pixels (a preview image among them), so for EXR it
// reads up to max_exr_header_bytes.
constexpr size_t max_header_bytes = 4096;
constexpr size_t max_exr_header_bytes = size_t(1) << 20;

std::string errno_text(int err) { return std::strerror(err); }

// Checks width/height from a header before anything is allocated for them.
Status check_dimensions(const std::filesystem::path& path, uint64_t width, uint64_t height) {
    if (width == 0 || height == 0)
        return input_error(path.string() + ": image has zero width or height (" + std::to_string(width) + "x" +
                           std::to_string(height) + ")");
    if (width > max_dimension || height > max_dimension || width * height > max_pixels)
        return input_error(path.string() + ": image is too large (" + std::to_string(width) + "x" +
                           std::to_string(height) + "; at most " + std::to_string(max_dimension) + " per side and " +
                           std::to_string(max_pixels) + " pixels)");
    return Ok{};
}

// Reads a file: the whole of it, refusing files over max_file_bytes, or with `prefix` only its
// first `prefix` bytes (fewer when the file is shorter). Reads until EOF instead of trusting the
// size from fstat, so a file that grows while read still cannot exceed the limit.
Result<std::vector<uint8_t>> read_file_limited(const std::filesystem::path& path, size_t prefix = 0) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        const int err = errno;
        std::string message = "cannot read " + path.string() + ": " + errno_text(err);
        if (err == ENOENT || err == ENOTDIR) return input_error(std::move(message));
        return runtime_error(std::move(message));
    }
    struct stat st {};
    if (!prefix && ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && uint64_t(st.st_size) > max_file_bytes) {
        ::close(fd);
        return input_error(path.string() + ": file is too large (" + std::to_string(st.st_size) + " bytes; at most " +
                           std::to_string(max_file_bytes) + ")");
    }
    std::vector<uint8_t> bytes;
    if (!prefix && S_ISREG(st.st_mode) && st.st_size > 0) bytes.reserve(size_t(st.st_size));
    uint8_t chunk[1 << 16];
    for (;;) {
        const size_t want = prefix ? std::min(sizeof chunk, prefix - bytes.size()) : sizeof chunk;
        if (want == 0) break;
        const ssize_t n = ::read(fd, chunk, want);
        if (n < 0) {
            if (errno == EINTR) continue;
            const int err = errno;
            ::close(fd);
            std::string message = "cannot read " + path.string() + ": " + errno_text(err);
            if (err == EISDIR) return input_error(std::move(message));
            return runtime_error(std::move(message));
        }
        if (n == 0) break;
        if (!prefix && bytes.size() + size_t(n) > max_file_bytes) {
            ::close(fd);
            return input_error(path.string() + ": file is too large (more than " + std::to_string(max_file_bytes) +
                               " bytes)");
        }
        bytes.insert(bytes.end(), chunk, chunk + n);
    }
    ::close(fd);
    return bytes;
}

// ---- PNG -------------------------------------------------------------------------------------
//
// libpng reports errors by calling our error function, which must not return; it longjmps back to
// the setjmp in the decode/encode function. Everything that must survive the jump lives in the
// context struct owned by the caller (not in locals of the setjmp frame, whose values are
// indeterminate after longjmp), and the callbacks hold no objects with destructors at the point
// where they jump.

struct PngContext {
    // Owned; destroyed by the caller of decode_png/encode_png on every path (including a
    // bad_alloc thrown out of them), so no path leaks them.
    png_structp png = nullptr;
    png_infop info = nullptr;
    // Reading: the input bytes and the read position.
    const uint8_t* data = nullptr;
    size_t size = 0;
    size_t pos = 0;
    // Writing: the encoded bytes.
    std::vector<uint8_t> encoded;
    bool out_of_memory = false;
    // Decoding: dimensions and the result, RGBA float top row first.
    uint32_t width = 0;
    uint32_t height = 0;
    int bit_depth = 0;
    bool too_large = false;      // header rejected by check_dimensions; message in `message`
    std::vector<uint8_t> row;    // one row (or, interlaced, the whole image) as decoded
    std::vector<png_bytep> rows; // row pointers into `row`, interlaced only
    std::vector<float> pixels;
    char message[512] = {};
};

[[noreturn]] void png_error_fn(png_structp png, png_const_charp text) {
    auto* ctx = static_cast<PngContext*>(png_get_error_ptr(png));
    std::snprintf(ctx->message, sizeof ctx->message, "%s", text ? text : "unknown libpng error");
    png_longjmp(png, 1);
}

void png_warning_fn(png_structp, png_const_charp) {
    // Warnings (e.g. a bad CRC in an ancillary chunk, which libpng then skips) do not affect the
    // pixels we read; stay quiet rather than print from a library.
}

void png_read_fn(png_structp png, png_bytep out, png_size_t n) {
    auto* ctx = static_cast<PngContext*>(png_get_io_ptr(png));
    if (n > ctx->size - ctx->pos) png_error(png, "unexpected end of file");
    std::memcpy(out, ctx->data + ctx->pos, n);
    ctx->pos += n;
}

void png_write_fn(png_structp png, png_bytep in, png_size_t n) {
    auto* ctx = static_cast<PngContext*>(png_get_io_ptr(png));
    try {
        ctx->encoded.insert(ctx->encoded.end(), in, in + n);
    } catch (const std::bad_alloc&) {
        ctx->out_of_memory = true;
    }
    // Jump only after the handler has finished, so no exception object is abandoned.
    if (ctx->out_of_memory) png_error(png, "out of memory");
}

void png_flush_fn(png_structp) {}

// Appends one decoded RGBA row (8- or 16-bit, 16-bit big-endian as libpng gives it) as floats.
void append_row(PngContext& ctx, const uint8_t* row) {
    const size_t n = size_t(ctx.width) * 4;
    const size_t at = ctx.pixels.size();
    ctx.pixels.resize(at + n);
    float* out = ctx.pixels.data() + at;
    if (ctx.bit_depth == 16) {
        for (size_t i = 0; i < n; ++i) {
            const unsigned v = (unsigned(row[2 * i]) << 8) | row[2 * i + 1];
            out[i] = float(v) / 65535.0f;
        }
    } else {
        for (size_t i = 0; i < n; ++i) out[i] = float(row[i]) / 255.0f;
    }
}

// Decodes ctx.data into ctx.pixels. Returns false with ctx.message set (or ctx.too_large) on
// failure. Kept free of locals that change after setjmp.
bool decode_png(const std::filesystem::path& path, PngContext& ctx) {
    ctx.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &ctx, png_error_fn, png_warning_fn);
    if (ctx.png) ctx.info = png_create_info_struct(ctx.png);
    if (!ctx.png || !ctx.info) {
        std::snprintf(ctx.message, sizeof ctx.message, "cannot create PNG reader");
        return false;
    }
    png_structp png = ctx.png;
    png_infop info = ctx.info;
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_read_fn(png, &ctx, png_read_fn);
    // libpng's own limits as a second line: the image size, and what it allocates for one
    // ancillary chunk (text, ICC profile).
    png_set_user_limits(png, png_uint_32(max_dimension), png_uint_32(max_dimension));
    png_set_chunk_malloc_max(png, png_alloc_size_t(max_chunk_bytes));
    png_read_info(png, info);

    ctx.width = png_get_image_width(png, info);
    ctx.height = png_get_image_height(png, info);
    if (Status s = check_dimensions(path, ctx.width, ctx.height); !s) {
        ctx.too_large = true;
        std::snprintf(ctx.message, sizeof ctx.message, "%s", s.error().message.c_str());
        return false;
    }

    // Normalise every layout to RGBA with 8 or 16 bits per channel: palette -> RGB, gray below
    // 8 bits -> 8 bits, tRNS -> alpha (png_set_expand); gray -> RGB; opaque alpha added where
    // there is none. No gamma handling: values come back as stored.
    const int color_type = png_get_color_type(png, info);
    png_set_expand(png);
    if (color_type == PNG_COLOR_TYPE_GRAY || color_type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
    if (!(color_type & PNG_COLOR_MASK_ALPHA) && !png_get_valid(png, info, PNG_INFO_tRNS))
        png_set_add_alpha(png, 0xffff, PNG_FILLER_AFTER);
    const int passes = png_set_interlace_handling(png);
    png_read_update_info(png, info);

    ctx.bit_depth = png_get_bit_depth(png, info);
    const size_t rowbytes = png_get_rowbytes(png, info);
    if (png_get_channels(png, info) != 4 || (ctx.bit_depth != 8 && ctx.bit_depth != 16) ||
        rowbytes != size_t(ctx.width) * 4 * size_t(ctx.bit_depth / 8))
        png_error(png, "unexpected pixel layout after conversion to RGBA");

    if (passes == 1) {
        // Row by row, growing the result as rows arrive, so a truncated or corrupt file fails
        // before the whole image has been allocated.
        ctx.row.resize(rowbytes);
        // Reserve the whole result up front only when the file could hold it: deflate expands
        // at most ~1032:1, so a claim beyond that is a lie that rows will expose.
        if (double(rowbytes) * ctx.height <= 1032.0 * double(ctx.size))
            ctx.pixels.reserve(size_t(ctx.width) * ctx.height * 4);
        for (uint32_t y = 0; y < ctx.height; ++y) {
            png_read_row(png, ctx.row.data(), nullptr);
            append_row(ctx, ctx.row.data());
        }
    } else {
        // Adam7 fills the whole image over several passes, so it needs the full buffer.
        ctx.row.resize(rowbytes * ctx.height);
        ctx.rows.resize(ctx.height);
        for (uint32_t y = 0; y < ctx.height; ++y) ctx.rows[y] = ctx.row.data() + size_t(y) * rowbytes;
        png_read_image(png, ctx.rows.data());
        ctx.pixels.reserve(size_t(ctx.width) * ctx.height * 4);
        for (uint32_t y = 0; y < ctx.height; ++y) append_row(ctx, ctx.rows[y]);
    }
    // Reads the chunks after the image data through IEND: a file cut short after IDAT is
    // rejected rather than accepted silently.
    png_read_end(png, nullptr);
    return true;
}

// Walks the chunk list before libpng does: a chunk whose declared length runs past the end of the
// file is refused here, where libpng would first allocate (and clear) a buffer of that length,
// up to 2 GiB for a 100-byte file (found by fuzzing).
Status check_png_chunks(const std::filesystem::path& path, const std::vector<uint8_t>& b) {
    for (size_t pos = 8; pos + 8 <= b.size();) {
        const uint64_t length =
            uint64_t(b[pos]) << 24 | uint64_t(b[pos + 1]) << 16 | uint64_t(b[pos + 2]) << 8 | b[pos + 3];
        std::string type(reinterpret_cast<const char*>(&b[pos + 4]), 4);
        for (char& c : type)
            if (!std::isalpha(static_cast<unsigned char>(c))) c = '?';
        if (length > 0x7FFFFFFFu || pos + 12 + length > b.size())
            return input_error(path.string() + ": invalid PNG file (chunk " + type + " at byte " + std::to_string(pos) +
                               " declares " + std::to_string(length) + " bytes, past the end of the file)");
        if (type == "IEND") break;
        pos += 12 + size_t(length);
    }
    return Ok{};
}

Result<ImageF> read_png(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
    if (Status s = check_png_chunks(path, bytes); !s) return s.error();
    PngContext ctx;
    ctx.data = bytes.data();
    ctx.size = bytes.size();
    bool ok = false;
    try {
        ok = decode_png(path, ctx);
    } catch (const std::bad_alloc&) {
        png_destroy_read_struct(&ctx.png, &ctx.info, nullptr);
        return runtime_error(path.string() + ": out of memory while decoding PNG");
    }
    png_destroy_read_struct(&ctx.png, &ctx.info, nullptr);
    if (!ok) {
        if (ctx.too_large) return input_error(ctx.message);
        return input_error(path.string() + ": invalid PNG file (" + ctx.message + ")");
    }
    ImageF image;
    image.width = int(ctx.width);
    image.height = int(ctx.height);
    image.rgba = std::move(ctx.pixels);
    return image;
}

// Whether a PNG text value can go in a tEXt chunk (Latin-1; glint keeps it to printable ASCII)
// or needs iTXt (UTF-8).
bool plain_ascii(const std::string& s) {
    return std::all_of(s.begin(), s.end(), [](char c) { return c == '\n' || (c >= 0x20 && c < 0x7f); });
}

// PNG's keyword rule: 1-79 printable Latin-1 characters, no leading, trailing or double spaces
// (glint keeps keys to ASCII).
bool valid_png_keyword(const std::string& k) {
    if (k.empty() || k.size() > 79 || k.front() == ' ' || k.back() == ' ' || k.find("  ") != std::string::npos)
        return false;
    return std::all_of(k.begin(), k.end(), [](char c) { return c >= 0x20 && c < 0x7f; });
}

// Encodes into ctx.encoded. RGBA at 8 or 16 bits (`rows`: big-endian for 16, as PNG stores it),
// no interlace, no tIME chunk; `text` as tEXt/iTXt chunks (uncompressed) before the image data.
// The same pixels, text and level give the same bytes on every run.
bool encode_png_into(PngContext& ctx, int width, int height, int depth, const uint8_t* rows,
                     const std::vector<ImageText>& text, int level) {
    ctx.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &ctx, png_error_fn, png_warning_fn);
    if (ctx.png) ctx.info = png_create_info_struct(ctx.png);
    if (!ctx.png || !ctx.info) {
        std::snprintf(ctx.message, sizeof ctx.message, "cannot create PNG writer");
        return false;
    }
    // png_text points into `text`, which outlives the write; built before setjmp.
    std::vector<png_text> chunks(text.size());
    for (size_t i = 0; i < text.size(); ++i) {
        chunks[i].compression = plain_ascii(text[i].value) ? PNG_TEXT_COMPRESSION_NONE : PNG_ITXT_COMPRESSION_NONE;
        chunks[i].key = const_cast<png_charp>(text[i].key.c_str());
        chunks[i].text = const_cast<png_charp>(text[i].value.c_str());
        chunks[i].text_length = text[i].value.size();
        chunks[i].itxt_length = 0;
        chunks[i].lang = nullptr;
        chunks[i].lang_key = nullptr;
    }
    png_structp png = ctx.png;
    png_infop info = ctx.info;
    png_textp chunk_data = chunks.data();
    const int chunk_count = int(chunks.size());
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_write_fn(png, &ctx, png_write_fn, png_flush_fn);
    png_set_compression_level(png, level);
    png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), depth, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (chunk_count > 0) png_set_text(png, info, chunk_data, chunk_count);
    png_write_info(png, info);
    const size_t stride = size_t(width) * 4 * size_t(depth / 8);
    for (int y = 0; y < height; ++y) // top row first, as PNG stores it
        png_write_row(png, rows + size_t(y) * stride);
    png_write_end(png, nullptr);
    return true;
}

// ---- PFM -------------------------------------------------------------------------------------

bool is_space(uint8_t c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// A strict PFM header parser: "PF" or "Pf", whitespace, width, whitespace, height, whitespace,
// scale, then exactly one whitespace character before the payload. Anything else is rejected.
struct PfmHeader {
    int channels = 0;
    uint64_t width = 0;
    uint64_t height = 0;
    bool little_endian = true;
    size_t payload_offset = 0;
};

Result<PfmHeader> parse_pfm_header(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
    const std::string name = path.string();
    auto bad = [&](const std::string& what) { return input_error(name + ": invalid PFM header: " + what); };
    const size_t n = bytes.size();
    size_t pos = 0;
    PfmHeader h;
    if (n < 2 || bytes[0] != 'P' || (bytes[1] != 'F' && bytes[1] != 'f')) return bad("expected 'PF' or 'Pf'");
    h.channels = bytes[1] == 'F' ? 3 : 1;
    pos = 2;

    auto skip_space = [&]() {
        const size_t start = pos;
        while (pos < n && is_space(bytes[pos])) ++pos;
        return pos > start;
    };
    // A positive decimal integer of at most 9 digits (no sign), so it cannot overflow.
    auto read_uint = [&](uint64_t& out) {
        const size_t start = pos;
        out = 0;
        while (pos < n && bytes[pos] >= '0' && bytes[pos] <= '9' && pos - start < 10)
            out = out * 10 + (bytes[pos++] - '0');
        return pos > start && pos - start <= 9;
    };

    if (!skip_space()) return bad("expected whitespace after the identifier");
    if (!read_uint(h.width)) return bad("expected a decimal width");
    if (!skip_space()) return bad("expected whitespace after the width");
    if (!read_uint(h.height)) return bad("expected a decimal height");
    if (!skip_space()) return bad("expected whitespace after the height");
    const size_t scale_start = pos;
    while (pos < n && !is_space(bytes[pos]) && pos - scale_start < 64) ++pos;
    if (pos == scale_start || pos >= n || !is_space(bytes[pos])) return bad("expected a scale followed by whitespace");
    double scale = 0.0;
    const char* first = reinterpret_cast<const char*>(bytes.data() + scale_start);
    const char* last = reinterpret_cast<const char*>(bytes.data() + pos);
    const auto [end, ec] = std::from_chars(first, last, scale);
    if (ec != std::errc() || end != last || !std::isfinite(scale) || scale == 0.0)
        return bad("scale must be a finite non-zero number");
    // The sign of the scale gives the byte order; its magnitude (a unit for the values) is not
    // applied, as with most readers: values come back as stored.
    h.little_endian = scale < 0.0;
    h.payload_offset = pos + 1; // exactly one whitespace character ends the header
    // read_image_header sees only the first max_header_bytes: a longer header (only padding can
    // make one) is refused by both, so they agree.
    if (h.payload_offset > max_header_bytes) return bad("longer than " + std::to_string(max_header_bytes) + " bytes");

    if (Status s = check_dimensions(path, h.width, h.height); !s) return s.error();
    return h;
}

float load_float(const uint8_t* p, bool little_endian) {
    uint32_t bits = little_endian ? uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24
                                  : uint32_t(p[3]) | uint32_t(p[2]) << 8 | uint32_t(p[1]) << 16 | uint32_t(p[0]) << 24;
    return std::bit_cast<float>(bits);
}

void store_float_le(uint8_t* p, float v) {
    const uint32_t bits = std::bit_cast<uint32_t>(v);
    p[0] = uint8_t(bits);
    p[1] = uint8_t(bits >> 8);
    p[2] = uint8_t(bits >> 16);
    p[3] = uint8_t(bits >> 24);
}

Result<ImageF> read_pfm(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
    Result<PfmHeader> header = parse_pfm_header(path, bytes);
    if (!header) return header.error();
    const PfmHeader& h = *header;
    // Dimensions are at most 32768 each, so this cannot overflow.
    const uint64_t expected = h.width * h.height * uint64_t(h.channels) * 4;
    const uint64_t actual = bytes.size() - h.payload_offset;
    if (actual != expected)
        return input_error(path.string() + ": PFM pixel data is " + std::to_string(actual) + " bytes, expected " +
                           std::to_string(expected) + " for " + std::to_string(h.width) + "x" +
                           std::to_string(h.height) + (h.channels == 3 ? " RGB" : " grayscale"));
    ImageF image(int(h.width), int(h.height));
    const uint8_t* src = bytes.data() + h.payload_offset;
    // PFM stores the bottom row first; ImageF is top row first.
    for (int y = int(h.height) - 1; y >= 0; --y) {
        for (int x = 0; x < image.width; ++x) {
            float* px = image.at(x, y);
            if (h.channels == 3) {
                for (int c = 0; c < 3; ++c, src += 4) px[c] = load_float(src, h.little_endian);
            } else {
                px[0] = px[1] = px[2] = load_float(src, h.little_endian);
                src += 4;
            }
            px[3] = 1.0f; // PFM has no alpha
        }
    }
    return image;
}

// The pixel buffer's shape; the message is completed by the caller ("cannot write <path>: ...").
Status check_image_buffer(int width, int height, size_t size) {
    if (width <= 0 || height <= 0)
        return input_error("image is empty (" + std::to_string(width) + "x" + std::to_string(height) + ")");
    if (size != size_t(width) * size_t(height) * 4)
        return input_error("pixel buffer holds " + std::to_string(size) + " values, expected width*height*4");
    return Ok{};
}

} // namespace

Status check_image_dimensions(const std::filesystem::path& path, uint64_t width, uint64_t height) {
    return check_dimensions(path, width, height);
}

namespace {

Status check_text(const std::vector<ImageText>& text) {
    for (const ImageText& t : text)
        if (!valid_png_keyword(t.key))
            return input_error("image text key '" + t.key +
                               "' is not 1-79 printable ASCII characters without "
                               "leading, trailing or double spaces");
    return Ok{};
}

Result<std::vector<uint8_t>> encode_png_pixels(int width, int height, int depth, const uint8_t* rows,
                                               int compression_level, const std::vector<ImageText>& text) {
    if (compression_level < 0 || compression_level > 9)
        return input_error("PNG compression level must be in [0, 9], got " + std::to_string(compression_level));
    if (Status s = check_text(text); !s) return s.error();
    PngContext ctx;
    bool ok = false;
    try {
        ok = encode_png_into(ctx, width, height, depth, rows, text, compression_level);
    } catch (const std::bad_alloc&) {
        png_destroy_write_struct(&ctx.png, &ctx.info);
        return runtime_error("out of memory while encoding PNG");
    }
    png_destroy_write_struct(&ctx.png, &ctx.info);
    if (!ok) return runtime_error(std::string("PNG encoder failed (") + ctx.message + ")");
    return std::move(ctx.encoded);
}

// 16-bit RGBA, big-endian: round(clamp(v, 0, 1) * 65535), sRGB-encoded first when asked (alpha
// stays linear). NaN stores 0.
std::vector<uint8_t> to_rgba16_be(const ImageF& image, bool srgb) {
    std::vector<uint8_t> out(image.rgba.size() * 2);
    for (size_t i = 0; i < image.rgba.size(); ++i) {
        float v = image.rgba[i];
        if (srgb && i % 4 != 3) v = srgb_encode(std::clamp(v, 0.0f, 1.0f));
        v = v > 0.0f ? std::min(v, 1.0f) : 0.0f; // also maps NaN to 0
        const auto q = uint16_t(std::lround(double(v) * 65535.0));
        out[2 * i] = uint8_t(q >> 8);
        out[2 * i + 1] = uint8_t(q);
    }
    return out;
}

// tEXt and uncompressed iTXt chunks, in file order (zTXt and compressed iTXt are skipped: glint
// does not write them and need not inflate untrusted text to print provenance).
std::vector<ImageText> png_text_chunks(const std::vector<uint8_t>& b) {
    std::vector<ImageText> text;
    for (size_t pos = 8; pos + 12 <= b.size();) {
        const size_t length = size_t(b[pos]) << 24 | size_t(b[pos + 1]) << 16 | size_t(b[pos + 2]) << 8 | b[pos + 3];
        const std::string type(reinterpret_cast<const char*>(&b[pos + 4]), 4);
        if (type == "IEND" || length > b.size() - pos - 12) break;
        const std::string data(reinterpret_cast<const char*>(&b[pos + 8]), length);
        const size_t nul = data.find('\0');
        if (type == "tEXt" && nul != std::string::npos) {
            text.push_back({data.substr(0, nul), data.substr(nul + 1)});
        } else if (type == "iTXt" && nul != std::string::npos && nul + 2 < data.size() && data[nul + 1] == 0) {
            // keyword NUL, compression flag 0, method, language NUL, translated keyword NUL, text
            const size_t lang_end = data.find('\0', nul + 3);
            const size_t key_end = lang_end == std::string::npos ? lang_end : data.find('\0', lang_end + 1);
            if (key_end != std::string::npos) text.push_back({data.substr(0, nul), data.substr(key_end + 1)});
        }
        pos += 12 + length;
    }
    return text;
}

} // namespace

Result<std::vector<uint8_t>> encode_png(const Image8& image, int compression_level,
                                        const std::vector<ImageText>& text) {
    if (Status s = check_image_buffer(image.width, image.height, image.rgba.size()); !s) return s.error();
    return encode_png_pixels(image.width, image.height, 8, image.rgba.data(), compression_level, text);
}

Status write_png(const std::filesystem::path& path, const Image8& image, int compression_level,
                 const std::vector<ImageText>& text) {
    Result<std::vector<uint8_t>> encoded = encode_png(image, compression_level, text);
    if (!encoded) return Error{encoded.error().kind, "cannot write " + path.string() + ": " + encoded.error().message};
    return write_file_atomic(path, encoded->data(), encoded->size());
}

Status write_pfm(const std::filesystem::path& path, const ImageF& image) {
    if (Status s = check_image_buffer(image.width, image.height, image.rgba.size()); !s)
        return input_error("cannot write " + path.string() + ": " + s.error().message);
    // Scale -1.0: little-endian, unit scale. The header is fixed text so the bytes are
    // reproducible.
    const std::string header = "PF\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n-1.0\n";
    std::vector<uint8_t> bytes(header.size() + size_t(image.width) * size_t(image.height) * 12);
    std::memcpy(bytes.data(), header.data(), header.size());
    uint8_t* dst = bytes.data() + header.size();
    for (int y = image.height - 1; y >= 0; --y) { // bottom row first, as PFM requires
        for (int x = 0; x < image.width; ++x) {
            const float* px = image.at(x, y);
            for (int c = 0; c < 3; ++c, dst += 4) store_float_le(dst, px[c]);
        }
    }
    return write_file_atomic(path, bytes.data(), bytes.size());
}

Result<ImageFormat> image_format_for(const std::filesystem::path& path) {
    const std::string ext = lower_extension(path);
    if (ext == ".png") return ImageFormat::png;
    if (ext == ".exr") return ImageFormat::exr;
    if (ext == ".pfm") return ImageFormat::pfm;
    return input_error(path.string() + ": unsupported image extension '" + path.extension().string() +
                       "' (supported: .png, .exr, .pfm)");
}

ImageF unpremultiply(const ImageF& image) {
    ImageF out = image;
    for (size_t i = 0; i + 3 < out.rgba.size(); i += 4) {
        const float a = out.rgba[i + 3];
        if (a == 1.0f) continue;
        for (size_t c = 0; c < 3; ++c) out.rgba[i + c] = a > 0.0f ? out.rgba[i + c] / a : 0.0f;
    }
    return out;
}

Result<std::vector<uint8_t>> encode_image(ImageFormat format, const ImageF& input, const ImageWriteOptions& options) {
    if (Status s = check_image_buffer(input.width, input.height, input.rgba.size()); !s) return s.error();
    std::optional<ImageF> straight;
    if (options.premultiplied && format == ImageFormat::png) straight = unpremultiply(input);
    const ImageF& image = straight ? *straight : input;
    switch (format) {
    case ImageFormat::png: {
        if (options.png_depth == 8) {
            const Image8 image8 = to_image8(image, options.srgb);
            return encode_png_pixels(image.width, image.height, 8, image8.rgba.data(), options.png_compression,
                                     options.text);
        }
        if (options.png_depth != 16)
            return input_error("PNG depth must be 8 or 16, got " + std::to_string(options.png_depth));
        const std::vector<uint8_t> rows = to_rgba16_be(image, options.srgb);
        return encode_png_pixels(image.width, image.height, 16, rows.data(), options.png_compression, options.text);
    }
    case ImageFormat::exr:
        if (Status s = check_text(options.text); !s) return s.error();
        return encode_exr(image, options.exr_type, options.text);
    case ImageFormat::pfm:
        break;
    }
    return input_error("PFM is written by write_pfm");
}

Status write_image(const std::filesystem::path& path, const ImageF& image, const ImageWriteOptions& options) {
    Result<ImageFormat> format = image_format_for(path);
    if (!format) return input_error("cannot write " + format.error().message);
    if (*format == ImageFormat::pfm)
        return write_pfm(path, image); // PFM holds linear floats: `srgb` and text do not apply
    Result<std::vector<uint8_t>> encoded = encode_image(*format, image, options);
    if (!encoded) return Error{encoded.error().kind, "cannot write " + path.string() + ": " + encoded.error().message};
    return write_file_atomic(path, encoded->data(), encoded->size());
}

Status write_image(const std::filesystem::path& path, const ImageF& image, bool srgb) {
    ImageWriteOptions options;
    options.srgb = srgb;
    return write_image(path, image, options);
}

Result<ImageHeader> read_image_header(const std::filesystem::path& path) {
    Result<std::vector<uint8_t>> read = read_file_limited(path, max_header_bytes);
    if (!read) return read.error();
    const std::vector<uint8_t>& b = *read;
    if (b.size() >= 8 && png_sig_cmp(b.data(), 0, 8) == 0) {
        // IHDR must be the first chunk: length 13, then width and height, big-endian.
        if (b.size() < 24 || std::memcmp(b.data() + 12, "IHDR", 4) != 0)
            return input_error(path.string() + ": invalid PNG file (the first chunk is not IHDR)");
        auto be32 = [&](size_t at) {
            return uint64_t(b[at]) << 24 | uint64_t(b[at + 1]) << 16 | uint64_t(b[at + 2]) << 8 | uint64_t(b[at + 3]);
        };
        if (Status s = check_dimensions(path, be32(16), be32(20)); !s) return s.error();
        return ImageHeader{int(be32(16)), int(be32(20))};
    }
    if (b.size() >= 2 && b[0] == 'P' && (b[1] == 'F' || b[1] == 'f')) {
        Result<PfmHeader> h = parse_pfm_header(path, b);
        if (!h) return h.error();
        return ImageHeader{int(h->width), int(h->height)};
    }
    if (is_exr(b.data(), b.size())) {
        if (b.size() < max_header_bytes) return parse_exr_header(path, b); // the whole file
        Result<std::vector<uint8_t>> longer = read_file_limited(path, max_exr_header_bytes);
        if (!longer) return longer.error();
        return parse_exr_header(path, *longer);
    }
    return input_error(path.string() + ": unsupported image format (expected a PNG, EXR or PFM file)");
}

Result<ImageF> read_image(const std::filesystem::path& path) {
    // The header first, from the first few KiB: a file that declares a size beyond the limits is
    // refused before the rest of it is read or any of it decoded.
    if (Result<ImageHeader> h = read_image_header(path); !h) return h.error();
    Result<std::vector<uint8_t>> bytes = read_file_limited(path);
    if (!bytes) return bytes.error();
    const std::vector<uint8_t>& b = *bytes;
    // The format is decided by the file's signature, not its name.
    if (b.size() >= 8 && png_sig_cmp(b.data(), 0, 8) == 0) {
        // png_read_info reads every chunk up to the image data before reporting the size, so
        // check the IHDR (which must come first) here, before libpng does any work.
        if (b.size() >= 24 && std::memcmp(b.data() + 12, "IHDR", 4) == 0) {
            auto be32 = [&](size_t at) {
                return uint64_t(b[at]) << 24 | uint64_t(b[at + 1]) << 16 | uint64_t(b[at + 2]) << 8 |
                       uint64_t(b[at + 3]);
            };
            if (Status s = check_dimensions(path, be32(16), be32(20)); !s) return s.error();
        }
        return read_png(path, b);
    }
    if (b.size() >= 2 && b[0] == 'P' && (b[1] == 'F' || b[1] == 'f')) return read_pfm(path, b);
    if (is_exr(b.data(), b.size())) return decode_exr(path, b);
    return input_error(path.string() + ": unsupported image format (expected a PNG, EXR or PFM file)");
}

Result<ImageF> read_png_bytes(const std::filesystem::path& name, const std::vector<uint8_t>& b) {
    if (b.size() < 8 || png_sig_cmp(b.data(), 0, 8) != 0)
        return input_error(name.string() + ": not a PNG file (no PNG signature)");
    // The IHDR (which must come first) before libpng does any work, as read_image does.
    if (b.size() >= 24 && std::memcmp(b.data() + 12, "IHDR", 4) == 0) {
        auto be32 = [&](size_t at) {
            return uint64_t(b[at]) << 24 | uint64_t(b[at + 1]) << 16 | uint64_t(b[at + 2]) << 8 | uint64_t(b[at + 3]);
        };
        if (Status s = check_dimensions(name, be32(16), be32(20)); !s) return s.error();
    }
    return read_png(name, b);
}

Result<std::vector<ImageText>> read_image_text(const std::filesystem::path& path) {
    if (Result<ImageHeader> h = read_image_header(path); !h) return h.error();
    Result<std::vector<uint8_t>> bytes = read_file_limited(path);
    if (!bytes) return bytes.error();
    const std::vector<uint8_t>& b = *bytes;
    if (b.size() >= 8 && png_sig_cmp(b.data(), 0, 8) == 0) {
        if (Status s = check_png_chunks(path, b); !s) return s.error();
        return png_text_chunks(b);
    }
    if (is_exr(b.data(), b.size())) return read_exr_text(path, b);
    return std::vector<ImageText>{}; // PFM
}

} // namespace glint
