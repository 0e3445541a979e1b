// OpenEXR: the C++ library writes (its OutputFile is the reference writer), OpenEXRCore reads
// (built and fuzzed for hostile files: every failure is an error code, allocation sizes are
// bounded by the context's limits). glint's own header parse runs first, so a file that declares
// more than image_io's limits is refused before OpenEXR sees it.

#include "io/exr_io.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <half.h>
#include <openexr.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <string>

namespace glint {

namespace {

constexpr uint8_t kMagic[4] = {0x76, 0x2f, 0x31, 0x01};
// Version field flags (OpenEXR file layout): tiled single part, long names, deep, multi-part.
constexpr uint32_t kFlagTiled = 0x200, kFlagLongNames = 0x400, kFlagDeep = 0x800, kFlagMultipart = 0x1000;

// ---- writing ----------------------------------------------------------------------------------

// An in-memory Imf::OStream; OutputFile seeks back to fill in the line offset table.
class MemoryStream : public Imf::OStream {
public:
    MemoryStream() : Imf::OStream("memory") {}
    void write(const char c[], int n) override {
        if (n <= 0) return;
        if (pos_ + uint64_t(n) > bytes.size()) bytes.resize(size_t(pos_) + size_t(n));
        std::memcpy(bytes.data() + pos_, c, size_t(n));
        pos_ += uint64_t(n);
    }
    uint64_t tellp() override { return pos_; }
    void seekp(uint64_t pos) override { pos_ = pos; }
    std::vector<uint8_t> bytes;

private:
    uint64_t pos_ = 0;
};

// ---- reading ----------------------------------------------------------------------------------

struct Memory {
    const std::vector<uint8_t>* bytes = nullptr;
    std::string message; // the first error OpenEXRCore reported
};

int64_t read_memory(exr_const_context_t, void* user, void* buffer, uint64_t size, uint64_t offset,
                    exr_stream_error_func_ptr_t) {
    const auto& b = *static_cast<Memory*>(user)->bytes;
    if (offset >= b.size()) return 0;
    const uint64_t n = std::min<uint64_t>(size, b.size() - offset);
    std::memcpy(buffer, b.data() + offset, size_t(n));
    return int64_t(n);
}

int64_t size_memory(exr_const_context_t, void* user) { return int64_t(static_cast<Memory*>(user)->bytes->size()); }

void on_error(exr_const_context_t ctx, exr_result_t code, const char* msg) {
    void* user = nullptr;
    if (exr_get_user_data(ctx, &user) != EXR_ERR_SUCCESS || !user) return;
    auto* m = static_cast<Memory*>(user);
    if (m->message.empty()) m->message = msg ? msg : exr_get_default_error_message(code);
}

// An OpenEXRCore read context over bytes in memory, finished on every path.
struct ReadContext {
    Memory memory;
    exr_context_t ctx = nullptr;
    ~ReadContext() {
        if (ctx) exr_finish(&ctx);
    }
};

// "<file>: invalid EXR file (<what>)", with OpenEXR's own message when it gave one.
Error invalid(const std::filesystem::path& path, const ReadContext& r, exr_result_t code, const std::string& what) {
    std::string detail = what;
    if (!r.memory.message.empty())
        detail += ": " + r.memory.message;
    else if (code != EXR_ERR_SUCCESS)
        detail += ": " + std::string(exr_get_default_error_message(code));
    return input_error(path.string() + ": invalid EXR file (" + detail + ")");
}

Status start_read(const std::filesystem::path& path, const std::vector<uint8_t>& bytes, ReadContext& r) {
    r.memory.bytes = &bytes;
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.user_data = &r.memory;
    init.read_fn = read_memory;
    init.size_fn = size_memory;
    init.error_handler_fn = on_error;
    // OpenEXRCore's own limits as a second line behind check_image_dimensions.
    init.max_image_width = 32768;
    init.max_image_height = 32768;
    init.max_tile_width = 8192;
    init.max_tile_height = 8192;
    // A missing or damaged chunk is an error, not a guess.
    init.flags = EXR_CONTEXT_FLAG_DISABLE_CHUNK_RECONSTRUCTION;
    const exr_result_t rv = exr_start_read(&r.ctx, path.c_str(), &init);
    if (rv != EXR_ERR_SUCCESS) return invalid(path, r, rv, "header");
    return Ok{};
}

constexpr int kMaxChannels = 64;

// Which RGBA slot (0-3) an EXR channel fills, or -1 when glint does not read it.
int slot_of(const char* name, bool grey) {
    if (!std::strcmp(name, "R")) return 0;
    if (!std::strcmp(name, "G")) return 1;
    if (!std::strcmp(name, "B")) return 2;
    if (!std::strcmp(name, "A")) return 3;
    if (grey && !std::strcmp(name, "Y")) return 0; // copied to G and B after decoding
    return -1;
}

// Decodes one chunk (a block of scanlines or one tile) into `image` at (x, y) within the data
// window. Each channel is decoded into its own plane of `scratch`, then interleaved here:
// OpenEXRCore 3.1's fast paths for four interleaved channels write them in the file's channel
// order (A, B, G, R) whatever the pointers say, which reversed RGBA.
Status decode_chunk(const std::filesystem::path& path, ReadContext& r, const exr_chunk_info_t& cinfo, int x, int y,
                    bool grey, ImageF& image, exr_decode_pipeline_t& decoder, bool& initialised,
                    std::vector<float>& scratch) {
    if (x < 0 || y < 0 || cinfo.width <= 0 || cinfo.height <= 0 || int64_t(x) + cinfo.width > image.width ||
        int64_t(y) + cinfo.height > image.height)
        return invalid(path, r, EXR_ERR_SUCCESS, "a chunk lies outside the data window");
    exr_result_t rv = initialised ? exr_decoding_update(r.ctx, 0, &cinfo, &decoder)
                                  : exr_decoding_initialize(r.ctx, 0, &cinfo, &decoder);
    if (rv != EXR_ERR_SUCCESS) return invalid(path, r, rv, "chunk at line " + std::to_string(cinfo.start_y));
    initialised = true;
    // Every channel is decoded, each into its own plane: OpenEXRCore 3.1 picks a fast path for
    // four half channels that writes through every channel's pointer, so a channel glint skips
    // (decode_to_ptr = nullptr, as the API allows) was a write to address 0 (found by the fuzzer:
    // fuzz/regressions/exr/). The channel count is bounded by the caller.
    // A channel glint does not read may be subsampled: its plane is its own size.
    std::vector<size_t> offset(size_t(decoder.channel_count) + 1, 0);
    for (int16_t c = 0; c < decoder.channel_count; ++c) {
        const exr_coding_channel_info_t& ch = decoder.channels[c];
        if (ch.width < 0 || ch.height < 0 || ch.width > cinfo.width || ch.height > cinfo.height)
            return invalid(path, r, EXR_ERR_SUCCESS, "a channel is larger than its chunk");
        offset[size_t(c) + 1] = offset[size_t(c)] + size_t(ch.width) * size_t(ch.height);
    }
    scratch.assign(std::max<size_t>(offset.back(), 1), 0.0f);
    int source[4] = {-1, -1, -1, -1}; // the channel each RGBA slot comes from
    for (int16_t c = 0; c < decoder.channel_count; ++c) {
        exr_coding_channel_info_t& ch = decoder.channels[c];
        const int slot = slot_of(ch.channel_name, grey);
        if (slot >= 0 && source[slot] < 0 && ch.width == cinfo.width && ch.height == cinfo.height) source[slot] = c;
        ch.decode_to_ptr = reinterpret_cast<uint8_t*>(scratch.data() + offset[size_t(c)]);
        ch.user_pixel_stride = int32_t(sizeof(float));
        ch.user_line_stride = int32_t(size_t(std::max(ch.width, 1)) * sizeof(float));
        ch.user_data_type = EXR_PIXEL_FLOAT;
        ch.user_bytes_per_element = int16_t(sizeof(float));
    }
    rv = exr_decoding_choose_default_routines(r.ctx, 0, &decoder);
    if (rv == EXR_ERR_SUCCESS) rv = exr_decoding_run(r.ctx, 0, &decoder);
    if (rv != EXR_ERR_SUCCESS) return invalid(path, r, rv, "chunk at line " + std::to_string(cinfo.start_y));
    for (int slot = 0; slot < 4; ++slot) {
        if (source[slot] < 0) continue;
        const float* src = scratch.data() + offset[size_t(source[slot])];
        for (int j = 0; j < cinfo.height; ++j)
            for (int i = 0; i < cinfo.width; ++i)
                image.at(x + i, y + j)[slot] = src[size_t(j) * size_t(cinfo.width) + size_t(i)];
    }
    return Ok{};
}

uint32_t le32(const uint8_t* p) {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

} // namespace

bool is_exr(const uint8_t* bytes, size_t size) { return size >= 4 && std::memcmp(bytes, kMagic, 4) == 0; }

Result<std::vector<uint8_t>> encode_exr(const ImageF& image, ExrType type, const std::vector<ImageText>& text) {
    try {
        Imf::Header header(image.width, image.height); // ZIP compression, increasing Y, unit aspect
        const Imf::PixelType pt = type == ExrType::half ? Imf::HALF : Imf::FLOAT;
        for (const char* name : {"R", "G", "B", "A"}) header.channels().insert(name, Imf::Channel(pt));
        for (const ImageText& t : text) header.insert(t.key, Imf::StringAttribute(t.value));
        MemoryStream stream;
        {
            // One thread: the bytes do not depend on it, and a CLI render writes one small file.
            Imf::OutputFile file(stream, header, 0);
            // OpenEXR converts pixel types when reading, not when writing: a half file gets half
            // data, rounded to nearest even by Imath's float-to-half conversion.
            std::vector<Imath::half> halves;
            if (type == ExrType::half) {
                halves.resize(image.rgba.size());
                for (size_t i = 0; i < halves.size(); ++i) halves[i] = Imath::half(image.rgba[i]);
            }
            const size_t bytes = type == ExrType::half ? sizeof(Imath::half) : sizeof(float);
            const char* base = type == ExrType::half ? reinterpret_cast<const char*>(halves.data())
                                                     : reinterpret_cast<const char*>(image.rgba.data());
            const size_t xs = 4 * bytes, ys = size_t(image.width) * xs;
            Imf::FrameBuffer frame;
            int c = 0;
            for (const char* name : {"R", "G", "B", "A"})
                frame.insert(name, Imf::Slice(pt, const_cast<char*>(base + bytes * size_t(c++)), xs, ys));
            file.setFrameBuffer(frame);
            file.writePixels(image.height);
        } // the destructor writes the line offset table
        return std::move(stream.bytes);
    } catch (const std::bad_alloc&) {
        return runtime_error("out of memory while encoding EXR");
    } catch (const std::exception& e) {
        return runtime_error(std::string("EXR encoder failed (") + e.what() + ")");
    }
}

Result<ImageHeader> parse_exr_header(const std::filesystem::path& path, const std::vector<uint8_t>& b) {
    auto bad = [&](const std::string& what) { return input_error(path.string() + ": invalid EXR header: " + what); };
    if (!is_exr(b.data(), b.size()) || b.size() < 8) return bad("too short");
    const uint32_t version = le32(&b[4]);
    if ((version & 0xff) != 2) return bad("version " + std::to_string(version & 0xff) + ", expected 2");
    if (version & ~uint32_t(0xff | kFlagTiled | kFlagLongNames | kFlagDeep | kFlagMultipart))
        return bad("unknown flags in the version field");
    const size_t max_name = (version & kFlagLongNames) ? 255 : 31;
    // Attributes: name NUL, type NUL, int32 size, value; a NUL name ends the (first) header.
    size_t pos = 8;
    auto read_string = [&](std::string& out) {
        const size_t start = pos;
        while (pos < b.size() && b[pos] != 0 && pos - start <= max_name) ++pos;
        if (pos >= b.size() || b[pos] != 0) return false;
        out.assign(reinterpret_cast<const char*>(&b[start]), pos - start);
        ++pos;
        return true;
    };
    bool found = false;
    int64_t width = 0, height = 0;
    for (;;) {
        if (pos >= b.size()) return bad("ends before the end of the header");
        if (b[pos] == 0) break;
        std::string name, type;
        if (!read_string(name) || name.empty())
            return bad("attribute name longer than " + std::to_string(max_name) + " or cut off");
        if (!read_string(type) || type.empty()) return bad("attribute " + name + ": type name too long or cut off");
        if (pos + 4 > b.size()) return bad("attribute " + name + ": size cut off");
        const uint32_t size = le32(&b[pos]);
        pos += 4;
        if (size > b.size() - pos)
            return bad("attribute " + name + " declares " + std::to_string(size) +
                       " bytes, past the end of the header");
        if (name == "dataWindow") {
            if (found) return bad("dataWindow given twice");
            if (type != "box2i" || size != 16) return bad("dataWindow is not a box2i");
            const auto v = [&](size_t i) { return int64_t(int32_t(le32(&b[pos + 4 * i]))); };
            width = v(2) - v(0) + 1;
            height = v(3) - v(1) + 1;
            found = true;
        }
        pos += size;
    }
    if (!found) return bad("no dataWindow");
    if (width <= 0 || height <= 0)
        return input_error(path.string() + ": image has zero width or height (" + std::to_string(width) + "x" +
                           std::to_string(height) + ")");
    if (Status s = check_image_dimensions(path, uint64_t(width), uint64_t(height)); !s) return s.error();
    return ImageHeader{int(width), int(height)};
}

Result<ImageF> decode_exr(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
    Result<ImageHeader> h = parse_exr_header(path, bytes);
    if (!h) return h.error();
    ReadContext r;
    if (Status s = start_read(path, bytes, r); !s) return s.error();
    exr_storage_t storage = EXR_STORAGE_LAST_TYPE;
    exr_result_t rv = exr_get_storage(r.ctx, 0, &storage);
    if (rv != EXR_ERR_SUCCESS) return invalid(path, r, rv, "storage type");
    if (storage != EXR_STORAGE_SCANLINE && storage != EXR_STORAGE_TILED)
        return input_error(path.string() + ": deep EXR is not supported (glint reads scanline and tiled images)");
    exr_attr_box2i_t dw{};
    rv = exr_get_data_window(r.ctx, 0, &dw);
    if (rv != EXR_ERR_SUCCESS) return invalid(path, r, rv, "dataWindow");
    const int64_t w = int64_t(dw.max.x) - dw.min.x + 1, hh = int64_t(dw.max.y) - dw.min.y + 1;
    if (w != h->width || hh != h->height) return invalid(path, r, EXR_ERR_SUCCESS, "inconsistent dataWindow");

    const exr_attr_chlist_t* channels = nullptr;
    rv = exr_get_channels(r.ctx, 0, &channels);
    if (rv != EXR_ERR_SUCCESS || !channels) return invalid(path, r, rv, "channels");
    // Each channel is decoded into its own float plane of a chunk (decode_chunk), so their number
    // bounds the scratch memory.
    if (channels->num_channels > kMaxChannels)
        return input_error(path.string() + ": EXR has " + std::to_string(channels->num_channels) +
                           " channels; glint reads files with at most " + std::to_string(kMaxChannels));
    bool has[4] = {}, has_y = false, has_chroma = false;
    std::string names;
    for (int i = 0; i < channels->num_channels; ++i) {
        const exr_attr_chlist_entry_t& e = channels->entries[i];
        const char* name = e.name.str ? e.name.str : "";
        names += (names.empty() ? "" : ", ") + std::string(name);
        const int slot = slot_of(name, true);
        if (!std::strcmp(name, "RY") || !std::strcmp(name, "BY")) has_chroma = true;
        if (slot < 0) continue;
        if (e.x_sampling != 1 || e.y_sampling != 1)
            return input_error(path.string() + ": EXR channel " + name + " is subsampled, which glint does not read");
        if (e.pixel_type != EXR_PIXEL_HALF && e.pixel_type != EXR_PIXEL_FLOAT)
            return input_error(path.string() + ": EXR channel " + name +
                               " is uint; glint reads half or float channels");
        if (!std::strcmp(name, "Y"))
            has_y = true;
        else
            has[slot] = true;
    }
    const bool grey = !has[0] && !has[1] && !has[2] && has_y;
    if (!has[0] && !has[1] && !has[2] && !grey)
        return input_error(path.string() +
                           ": EXR has no R, G, B or Y channel (channels: " + (names.empty() ? "none" : names) + ")");
    if (grey && has_chroma) return input_error(path.string() + ": luminance/chroma EXR (Y, RY, BY) is not supported");

    // The pixels must be in the file before the image is allocated: a small header may declare
    // 16384 x 8192 (2 GiB of float RGBA) and hold no pixels. So the chunk offset table (8 bytes a
    // chunk) must fit in the file, and every chunk's offset and packed size must lie inside it;
    // OpenEXRCore checks each chunk it is asked about against the file size.
    int32_t chunk_count = 0;
    rv = exr_get_chunk_count(r.ctx, 0, &chunk_count);
    if (rv != EXR_ERR_SUCCESS || chunk_count <= 0) return invalid(path, r, rv, "chunk count");
    if (uint64_t(chunk_count) * 8 > bytes.size())
        return input_error(path.string() + ": invalid EXR file (declares " + std::to_string(w) + "x" +
                           std::to_string(hh) + " pixels in " + std::to_string(chunk_count) +
                           " chunks, but the file's " + std::to_string(bytes.size()) +
                           " bytes cannot hold their offset table)");
    int32_t lines = 0;
    uint32_t tw = 0, th = 0;
    if (storage == EXR_STORAGE_SCANLINE) {
        rv = exr_get_scanlines_per_chunk(r.ctx, 0, &lines);
        if (rv != EXR_ERR_SUCCESS || lines <= 0) return invalid(path, r, rv, "scanlines per chunk");
    } else {
        exr_tile_level_mode_t level = EXR_TILE_ONE_LEVEL;
        exr_tile_round_mode_t round = EXR_TILE_ROUND_DOWN;
        rv = exr_get_tile_descriptor(r.ctx, 0, &tw, &th, &level, &round);
        if (rv != EXR_ERR_SUCCESS || tw == 0 || th == 0) return invalid(path, r, rv, "tile description");
    }
    // Level 0 (full resolution) of any level mode: tiles of tw x th from the window's corner.
    const int64_t nx = tw ? (w + tw - 1) / tw : 0, ny = th ? (hh + th - 1) / th : 0;
    // Calls f(chunk info, x, y) for every chunk of the full-resolution image, in file order.
    const auto for_each_chunk = [&](auto&& f) -> Status {
        if (storage == EXR_STORAGE_SCANLINE) {
            for (int64_t y = dw.min.y; y <= dw.max.y; y += lines) {
                exr_chunk_info_t cinfo{};
                const exr_result_t e = exr_read_scanline_chunk_info(r.ctx, 0, int(y), &cinfo);
                if (e != EXR_ERR_SUCCESS) return invalid(path, r, e, "chunk at line " + std::to_string(y));
                if (Status s = f(cinfo, int(int64_t(cinfo.start_x) - dw.min.x), int(int64_t(cinfo.start_y) - dw.min.y));
                    !s)
                    return s;
            }
        } else {
            for (int64_t ty = 0; ty < ny; ++ty)
                for (int64_t tx = 0; tx < nx; ++tx) {
                    exr_chunk_info_t cinfo{};
                    const exr_result_t e = exr_read_tile_chunk_info(r.ctx, 0, int(tx), int(ty), 0, 0, &cinfo);
                    if (e != EXR_ERR_SUCCESS)
                        return invalid(path, r, e, "tile " + std::to_string(tx) + "," + std::to_string(ty));
                    if (Status s = f(cinfo, int(tx * tw), int(ty * th)); !s) return s;
                }
        }
        return Ok{};
    };
    if (Status s = for_each_chunk([&](const exr_chunk_info_t& cinfo, int, int) -> Status {
            if (cinfo.data_offset > bytes.size() || cinfo.packed_size > bytes.size() - cinfo.data_offset)
                return invalid(path, r, EXR_ERR_SUCCESS,
                               "chunk at line " + std::to_string(cinfo.start_y) + " runs past the end of the file");
            return Ok{};
        });
        !s)
        return s.error();

    ImageF image;
    try {
        image = ImageF(int(w), int(hh));
    } catch (const std::bad_alloc&) {
        return runtime_error(path.string() + ": out of memory while decoding EXR");
    }
    if (!has[3])
        for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 1.0f;

    exr_decode_pipeline_t decoder = EXR_DECODE_PIPELINE_INITIALIZER;
    bool initialised = false;
    std::vector<float> scratch;
    Status status = for_each_chunk([&](const exr_chunk_info_t& cinfo, int x, int y) {
        return decode_chunk(path, r, cinfo, x, y, grey, image, decoder, initialised, scratch);
    });
    if (initialised) exr_decoding_destroy(r.ctx, &decoder);
    if (!status) return status.error();
    if (grey)
        for (size_t i = 0; i < image.rgba.size(); i += 4) image.rgba[i + 1] = image.rgba[i + 2] = image.rgba[i];
    return image;
}

Result<std::vector<ImageText>> read_exr_text(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
    Result<ImageHeader> h = parse_exr_header(path, bytes);
    if (!h) return h.error();
    ReadContext r;
    if (Status s = start_read(path, bytes, r); !s) return s.error();
    int32_t count = 0;
    exr_result_t rv = exr_get_attribute_count(r.ctx, 0, &count);
    if (rv != EXR_ERR_SUCCESS) return invalid(path, r, rv, "attributes");
    std::vector<ImageText> text;
    for (int32_t i = 0; i < count; ++i) {
        const exr_attribute_t* a = nullptr;
        rv = exr_get_attribute_by_index(r.ctx, 0, EXR_ATTR_LIST_FILE_ORDER, i, &a);
        if (rv != EXR_ERR_SUCCESS || !a) return invalid(path, r, rv, "attributes");
        if (a->type != EXR_ATTR_STRING || !a->string || !a->name) continue;
        const exr_attr_string_t& s = *a->string;
        text.push_back({a->name, s.str && s.length > 0 ? std::string(s.str, size_t(s.length)) : std::string()});
    }
    return text;
}

} // namespace glint
