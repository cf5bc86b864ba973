// hdr_io.cpp — Radiance RGBE (.hdr) reader, written here rather than taken from stb_image because
// stb pads a truncated file with black instead of failing. Format: Ward, "Real Pixels", Graphics
// Gems II (1991); the run-length scheme and conversion follow Walter's reference rgbe.c.
#include <cmath>
#include <cstdio>
#include <string>

#include "image/io_detail.h"

namespace pbr::detail {

namespace fs = std::filesystem;

namespace {

struct Reader {
    const fs::path& path;
    const std::vector<unsigned char>& bytes;
    size_t pos = 0;

    [[noreturn]] void fail(const std::string& what) const {
        throw Error(quoted(path) + ": corrupt Radiance HDR (" + what + ")");
    }
    // One header line without its newline; fails at end of file.
    std::string line() {
        std::string text;
        while (true) {
            if (pos >= bytes.size()) fail("header ends before the resolution line");
            char c = static_cast<char>(bytes[pos++]);
            if (c == '\n') return text;
            if (text.size() > 4096) fail("header line too long");
            text.push_back(c);
        }
    }
    unsigned char next(int row) {
        if (pos >= bytes.size()) fail("truncated at scanline " + std::to_string(row));
        return bytes[pos++];
    }
};

// Walter's rgbe2float: a shared exponent e scales the 8-bit mantissas by 2^(e - 128 - 8).
glm::vec4 rgbeToLinear(const unsigned char* rgbe) {
    if (rgbe[3] == 0) return glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    float scale = std::ldexp(1.0f, int(rgbe[3]) - (128 + 8));
    return glm::vec4(float(rgbe[0]) * scale, float(rgbe[1]) * scale, float(rgbe[2]) * scale, 1.0f);
}

// One scanline of `width` RGBE pixels into `out` (4 bytes each), new-style RLE or flat.
void readScanline(Reader& in, int row, int width, unsigned char* out) {
    bool rle = width >= 8 && width < 32768 && in.pos + 4 <= in.bytes.size() &&
               in.bytes[in.pos] == 2 && in.bytes[in.pos + 1] == 2 &&
               (in.bytes[in.pos + 2] & 0x80) == 0;
    if (rle) {
        in.pos += 2;
        int encodedWidth = in.next(row) << 8;
        encodedWidth |= in.next(row);
        if (encodedWidth != width) in.fail("scanline width mismatch at row " + std::to_string(row));
        // Each of the four components is stored separately: runs (count > 128) or literals.
        for (int channel = 0; channel < 4; ++channel) {
            int x = 0;
            while (x < width) {
                int count = in.next(row);
                bool run = count > 128;
                if (run) count -= 128;
                if (count == 0 || x + count > width)
                    in.fail("bad run at row " + std::to_string(row));
                unsigned char value = run ? in.next(row) : 0;
                for (int i = 0; i < count; ++i, ++x)
                    out[4 * x + channel] = run ? value : in.next(row);
            }
        }
        return;
    }
    // Flat pixels, with the old-style run (1,1,1,n) repeating the previous pixel n << shift times.
    int shift = 0;
    for (int x = 0; x < width;) {
        unsigned char p[4] = {in.next(row), in.next(row), in.next(row), in.next(row)};
        if (p[0] == 1 && p[1] == 1 && p[2] == 1) {
            if (x == 0) in.fail("old-style run at the start of row " + std::to_string(row));
            int count = p[3] << shift;
            if (x + count > width) in.fail("bad run at row " + std::to_string(row));
            for (int i = 0; i < count; ++i, ++x)
                for (int c = 0; c < 4; ++c) out[4 * x + c] = out[4 * (x - 1) + c];
            shift += 8;
            continue;
        }
        shift = 0;
        for (int c = 0; c < 4; ++c) out[4 * x + c] = p[c];
        ++x;
    }
}

}  // namespace

Image decodeHdr(const fs::path& path, const std::vector<unsigned char>& bytes) {
    Reader in{path, bytes};
    std::string magic = in.line();
    if (magic.rfind("#?RADIANCE", 0) != 0 && magic.rfind("#?RGBE", 0) != 0) {
        in.fail("missing #?RADIANCE signature");
    }
    // Header variables until the blank line; only the pixel format matters to us.
    for (std::string text = in.line(); !text.empty(); text = in.line()) {
        if (text.rfind("FORMAT=", 0) == 0 && text != "FORMAT=32-bit_rle_rgbe") {
            in.fail("unsupported " + text + " (only 32-bit_rle_rgbe)");
        }
    }
    std::string resolution = in.line();
    long long height = 0, width = 0;
    char tail = 0;
    // Standard orientation only: top row first (-Y), left to right (+X).
    if (std::sscanf(resolution.c_str(), "-Y %lld +X %lld%c", &height, &width, &tail) != 2) {
        in.fail("unsupported resolution line '" + resolution + "' (expected -Y H +X W)");
    }
    checkImageSize(path, width, height);

    Image image(static_cast<int>(width), static_cast<int>(height));
    std::vector<unsigned char> scanline(static_cast<size_t>(width) * 4);
    for (int y = 0; y < image.height; ++y) {
        readScanline(in, y, image.width, scanline.data());
        for (int x = 0; x < image.width; ++x) image.at(x, y) = rgbeToLinear(&scanline[4 * x]);
    }
    return image;
}

}  // namespace pbr::detail
