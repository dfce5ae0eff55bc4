#include "formats/io/png_writer.h"

#include "formats/io/atomic_file.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <span>
#include <stdexcept>
#include <thread>
#include <zlib.h>

namespace facet {

namespace {

constexpr int kLevel = 2; // zlib's level: 1-3 are its fast "deflate_fast" family
constexpr std::size_t kBandBytes = 256 * 1024;

// One band's deflate output (no zlib header or trailer) and the Adler-32 of its filtered bytes.
struct Band {
    std::vector<std::uint8_t> deflated;
    uLong adler = 1;
    bool failed = false;
};

// Filter type 2 (Up, ISO/IEC 15948 9.2): each byte minus the byte above it; the top row has zeros
// above it. A plain byte loop the compiler vectorises.
void filterUp(const std::uint8_t* row, const std::uint8_t* above, std::size_t bytes,
              std::uint8_t* out) {
    out[0] = 2;
    if (!above) {
        std::memcpy(out + 1, row, bytes);
        return;
    }
    for (std::size_t i = 0; i < bytes; ++i) out[1 + i] = std::uint8_t(row[i] - above[i]);
}

// Rows [y0, y1) filtered and deflated from a fresh dictionary, ended by a full flush (byte
// aligned, nothing referring back into it) or, for the last band, by the final block. `filtered`
// and `deflated` are the calling thread's scratch buffers, reused from band to band so that the
// pages are touched once.
void deflateBand(const ImageRows& rows, int y0, int y1, bool last,
                 std::vector<std::uint8_t>& filtered, std::vector<std::uint8_t>& deflated,
                 Band& band) {
    const std::size_t rowBytes = std::size_t(rows.width) * 4;
    filtered.resize((rowBytes + 1) * std::size_t(y1 - y0));
    for (int y = y0; y < y1; ++y) {
        const std::uint8_t* row = rows.top + std::ptrdiff_t(y) * rows.rowStride;
        filterUp(row, y > 0 ? row - rows.rowStride : nullptr, rowBytes,
                 filtered.data() + (rowBytes + 1) * std::size_t(y - y0));
    }
    band.adler = adler32_z(1, filtered.data(), filtered.size());

    z_stream zs{};
    // windowBits -15: raw deflate; the zlib header and the Adler-32 are written once, around all
    // the bands.
    if (deflateInit2(&zs, kLevel, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
        band.failed = true;
        return;
    }
    deflated.resize(
        std::max<std::size_t>(deflated.size(), deflateBound(&zs, uLong(filtered.size())) + 16));
    zs.next_in = filtered.data();
    zs.avail_in = uInt(filtered.size());
    zs.next_out = deflated.data();
    zs.avail_out = uInt(deflated.size());
    const int flush = last ? Z_FINISH : Z_FULL_FLUSH;
    int status;
    while (true) {
        status = deflate(&zs, flush);
        if (last ? status == Z_STREAM_END : (status == Z_OK && zs.avail_out > 0)) break;
        if (status != Z_OK && status != Z_BUF_ERROR) break;
        // Out of room (deflateBound is for a finished stream; a flush can need a few bytes more).
        const std::size_t used = deflated.size() - zs.avail_out;
        deflated.resize(deflated.size() * 2);
        zs.next_out = deflated.data() + used;
        zs.avail_out = uInt(deflated.size() - used);
    }
    band.failed = last ? status != Z_STREAM_END : status != Z_OK;
    band.deflated.assign(deflated.begin(), deflated.end() - zs.avail_out);
    deflateEnd(&zs);
}

void putBigEndian32(std::uint8_t* out, std::uint32_t v) {
    out[0] = std::uint8_t(v >> 24);
    out[1] = std::uint8_t(v >> 16);
    out[2] = std::uint8_t(v >> 8);
    out[3] = std::uint8_t(v);
}

// A PNG chunk (5.3) written at `out`: length, type, data (the concatenation of the given pieces),
// CRC-32 of type and data. Returns the end of what it wrote.
std::uint8_t* putChunk(std::uint8_t* out, const char type[4],
                       std::initializer_list<std::span<const std::uint8_t>> pieces) {
    std::size_t length = 0;
    for (auto piece : pieces) length += piece.size();
    putBigEndian32(out, std::uint32_t(length));
    std::uint8_t* const start = out + 4;
    std::memcpy(start, type, 4);
    out = start + 4;
    for (auto piece : pieces) {
        if (!piece.empty()) std::memcpy(out, piece.data(), piece.size());
        out += piece.size();
    }
    putBigEndian32(out, std::uint32_t(crc32_z(0, start, std::size_t(out - start))));
    return out + 4;
}

} // namespace

std::vector<std::uint8_t> encodePng(const ImageRows& rows, const std::string& name, int threads) {
    if (rows.width <= 0 || rows.height <= 0 || !rows.top)
        throw std::runtime_error(name + ": cannot write an empty image");
    const std::size_t rowBytes = std::size_t(rows.width) * 4;
    // The band height depends only on the width, never on the thread count.
    const int bandRows =
        int(std::clamp<std::size_t>(kBandBytes / (rowBytes + 1), 1, std::size_t(rows.height)));
    const int bandCount = (rows.height + bandRows - 1) / bandRows;
    std::vector<Band> bands(static_cast<std::size_t>(bandCount));

    std::atomic<int> next{0};
    auto work = [&] {
        std::vector<std::uint8_t> filtered, deflated;
        for (int b = next++; b < bandCount; b = next++) {
            const int y0 = b * bandRows, y1 = std::min(rows.height, y0 + bandRows);
            deflateBand(rows, y0, y1, b == bandCount - 1, filtered, deflated,
                        bands[std::size_t(b)]);
        }
    };
    if (threads <= 0) threads = int(std::thread::hardware_concurrency());
    threads = std::clamp(threads, 1, std::min(bandCount, 8));
    std::vector<std::thread> helpers;
    for (int t = 1; t < threads; ++t) helpers.emplace_back(work);
    work();
    for (std::thread& helper : helpers) helper.join();

    // Signature, IHDR, the IDATs (zlib header in the first, Adler-32 in the last), IEND.
    std::size_t total = 8 + (12 + 13) + 2 + 4 + 12;
    for (const Band& band : bands) {
        if (band.failed) throw std::runtime_error(name + ": PNG encoding failed (zlib)");
        total += 12 + band.deflated.size();
    }
    std::vector<std::uint8_t> png(total);
    std::uint8_t* out = png.data();
    static constexpr std::uint8_t kSignature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
    std::memcpy(out, kSignature, 8);
    out += 8;
    // IHDR (11.2.2): width, height, bit depth 8, colour type 6 (RGBA), deflate, filter method 0,
    // no interlace.
    std::uint8_t header[13] = {0, 0, 0, 0, 0, 0, 0, 0, 8, 6, 0, 0, 0};
    putBigEndian32(header, std::uint32_t(rows.width));
    putBigEndian32(header + 4, std::uint32_t(rows.height));
    out = putChunk(out, "IHDR", {header});

    // The zlib stream (RFC 1950): CMF 0x78 (deflate, 32 KiB window), FLG with FLEVEL 1 (what zlib
    // writes for levels 2-5) and the check bits, the bands' deflate data, the Adler-32 of all the
    // filtered bytes (combined band by band).
    std::uint8_t zlibHeader[2] = {0x78, 1 << 6};
    zlibHeader[1] =
        std::uint8_t(zlibHeader[1] + (31 - (zlibHeader[0] * 256 + zlibHeader[1]) % 31) % 31);
    uLong adler = 1;
    for (int b = 0; b < bandCount; ++b) {
        const int y0 = b * bandRows, y1 = std::min(rows.height, y0 + bandRows);
        adler = adler32_combine(adler, bands[std::size_t(b)].adler,
                                z_off_t((rowBytes + 1) * std::size_t(y1 - y0)));
    }
    std::uint8_t trailer[4];
    putBigEndian32(trailer, std::uint32_t(adler));
    for (int b = 0; b < bandCount; ++b) {
        const bool first = b == 0, last = b == bandCount - 1;
        out = putChunk(out, "IDAT",
                       {std::span<const std::uint8_t>(zlibHeader, first ? 2 : 0),
                        bands[std::size_t(b)].deflated,
                        std::span<const std::uint8_t>(trailer, last ? 4 : 0)});
    }
    out = putChunk(out, "IEND", {});
    return png;
}

void writePng(const std::string& path, const ImageRows& rows) {
    const std::vector<std::uint8_t> png = encodePng(rows, path);
    writeFileAtomically(path, std::as_bytes(std::span(png)));
}

} // namespace facet
