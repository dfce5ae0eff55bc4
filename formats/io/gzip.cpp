#include "formats/io/gzip.h"

#include "formats/load_error.h"

#include <algorithm>
#include <zlib.h>

namespace facet {

bool isGzip(std::span<const std::byte> data) {
    return data.size() >= 2 && data[0] == std::byte{0x1f} && data[1] == std::byte{0x8b};
}

std::vector<std::byte> gunzip(std::span<const std::byte> data, const std::string& name,
                              std::uint64_t maxBytes) {
    z_stream zs{};
    // 15 + 16: zlib window 2^15, gzip wrapper only (zlib manual, inflateInit2).
    if (inflateInit2(&zs, 15 + 16) != Z_OK)
        throw LoadError(name, SourcePlace{}, "gzip: zlib could not start");
    std::vector<std::byte> out;
    out.resize(
        std::min<std::uint64_t>(std::max<std::uint64_t>(data.size() * 4, 4096), maxBytes + 1));
    std::size_t inPos = 0, outPos = 0;
    auto fail = [&](const std::string& message) {
        inflateEnd(&zs);
        throw LoadError(name, SourcePlace{std::nullopt, std::nullopt, inPos}, "gzip: " + message);
    };
    for (;;) {
        if (outPos == out.size()) {
            if (out.size() > maxBytes)
                fail("inflated data is larger than " + std::to_string(maxBytes) + " bytes");
            out.resize(std::min<std::uint64_t>(out.size() * 2, maxBytes + 1));
        }
        std::size_t inChunk = std::min<std::size_t>(data.size() - inPos, 1u << 30);
        std::size_t outChunk = std::min<std::size_t>(out.size() - outPos, 1u << 30);
        zs.next_in = reinterpret_cast<Bytef*>(const_cast<std::byte*>(data.data() + inPos));
        zs.avail_in = static_cast<uInt>(inChunk);
        zs.next_out = reinterpret_cast<Bytef*>(out.data() + outPos);
        zs.avail_out = static_cast<uInt>(outChunk);
        int rc = inflate(&zs, Z_NO_FLUSH);
        inPos += inChunk - zs.avail_in;
        outPos += outChunk - zs.avail_out;
        if (outPos > maxBytes)
            fail("inflated data is larger than " + std::to_string(maxBytes) + " bytes");
        if (rc == Z_STREAM_END) {
            // Another member may follow (RFC 1952 2.2); anything else after the end is ignored.
            if (inPos + 2 <= data.size() && isGzip(data.subspan(inPos))) {
                inflateReset(&zs);
                continue;
            }
            break;
        }
        if (rc == Z_BUF_ERROR && zs.avail_in == 0 && inPos == data.size())
            fail("truncated data (the compressed stream ends early)");
        if (rc != Z_OK && rc != Z_BUF_ERROR)
            fail(std::string("corrupt data (") + (zs.msg ? zs.msg : "zlib error") + ")");
    }
    inflateEnd(&zs);
    out.resize(outPos);
    return out;
}

} // namespace facet
